// check_core must fail on corrupted cores: every invariant it claims to check is broken once.

#include <gtest/gtest.h>

#include <algorithm>

#include "polydem/geometry/factories.hpp"
#include "polydem/geometry/hull.hpp"

namespace polydem::geometry {
namespace {

void expect_failure(const ConvexCore &c, const std::string &fragment) {
  const std::string msg = check_core(c);
  EXPECT_NE(msg, "");
  EXPECT_NE(msg.find(fragment), std::string::npos) << "message: " << msg;
}

TEST(CoreCheckSelfTest, ValidCoresPass) {
  EXPECT_EQ(check_core(box_core(1, 2, 3)), "");
  EXPECT_EQ(check_core(convex_hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}})), "");
}

TEST(CoreCheckSelfTest, FlippedNormalFails) {
  ConvexCore c = box_core(1, 1, 1);
  c.face_normals[2] = -c.face_normals[2];
  EXPECT_NE(check_core(c), "");
}

TEST(CoreCheckSelfTest, NonUnitNormalFails) {
  ConvexCore c = tetrahedron_core(1);
  c.face_normals[0] = 1.01 * c.face_normals[0];
  expect_failure(c, "unit");
}

TEST(CoreCheckSelfTest, NonPlanarFaceFails) {
  ConvexCore c = box_core(1, 1, 1);
  c.vertices[0] += 1e-3 * Vec3{1, 1, 1};
  expect_failure(c, "planar");
}

TEST(CoreCheckSelfTest, NonConvexCoreFails) {
  // Push one face's plane inwards: the opposite corners now stick out above it.
  ConvexCore c = octahedron_core(1);
  c.vertices[0] = 0.2 * c.vertices[0];
  EXPECT_NE(check_core(c), "");
}

TEST(CoreCheckSelfTest, ReversedFaceOrientationFails) {
  ConvexCore c = box_core(1, 1, 1);
  std::reverse(c.face_vertices.begin() + c.face_offsets[1], c.face_vertices.begin() + c.face_offsets[2]);
  build_adjacency(c);
  EXPECT_NE(check_core(c), "");
}

TEST(CoreCheckSelfTest, MissingFaceBreaksEuler) {
  ConvexCore c = box_core(1, 1, 1);
  c.face_normals.pop_back();
  c.face_offsets.pop_back();
  c.face_vertices.resize(c.face_offsets.back());
  build_adjacency(c);
  expect_failure(c, "V - E + F");
}

TEST(CoreCheckSelfTest, StaleAdjacencyFails) {
  ConvexCore c = icosahedron_core(1);
  std::swap(c.edge_faces[3][0], c.edge_faces[3][1]);
  expect_failure(c, "edge_faces");
  c = icosahedron_core(1);
  c.face_edges[5] = (c.face_edges[5] + 1) % c.num_edges();
  expect_failure(c, "face_edges");
  c = icosahedron_core(1);
  std::swap(c.vertex_edges[0], c.vertex_edges[7]);
  expect_failure(c, "vertex_edges");
}

TEST(CoreCheckSelfTest, DegenerateKindsAreChecked) {
  ConvexCore seg = segment_core(1);
  seg.vertices[1] = seg.vertices[0];
  expect_failure(seg, "zero length");
  ConvexCore pt = point_core();
  pt.kind = CoreKind::Segment;
  EXPECT_NE(check_core(pt), "");
  ConvexCore poly = convex_hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  poly.face_normals[1] = poly.face_normals[0];
  EXPECT_NE(check_core(poly), "");
}

TEST(CoreCheckSelfTest, ShortFaceFails) {
  ConvexCore c = box_core(1, 1, 1);
  c.face_offsets[1] = 2;
  expect_failure(c, "vertices (< 3)");
}

} // namespace
} // namespace polydem::geometry
