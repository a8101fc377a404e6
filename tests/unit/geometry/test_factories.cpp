// Core factories and ConvexCore basics (adjacency, diameter, transform): closed-form counts,
// edge lengths and outward normals.

#include <gtest/gtest.h>

#include <cmath>

#include "polydem/core/error.hpp"
#include "polydem/geometry/factories.hpp"
#include "random_pose.hpp"

namespace polydem::geometry {
namespace {

Vec3 face_centroid(const ConvexCore &c, int f) {
  Vec3 s{0, 0, 0};
  for (int k = c.face_offsets[f]; k < c.face_offsets[f + 1]; ++k) s += c.vertices[c.face_vertices[k]];
  return s / static_cast<Real>(c.face_size(f));
}

void expect_outward_normals(const ConvexCore &c) {
  for (int f = 0; f < c.num_faces(); ++f) EXPECT_GT(dot(c.face_normals[f], face_centroid(c, f)), 0) << "face " << f;
}

void expect_all_edges(const ConvexCore &c, Real length) {
  for (const auto &e : c.edges) EXPECT_NEAR(norm(c.vertices[e[0]] - c.vertices[e[1]]), length, 1e-12 * length);
}

void expect_centred(const ConvexCore &c) {
  Vec3 s{0, 0, 0};
  for (const Vec3 &v : c.vertices) s += v;
  EXPECT_NEAR(norm(s), 0, 1e-12);
}

struct Expected {
  const char *name;
  ConvexCore core;
  int v, e, f, face_size, degree;
  Real edge;
};

TEST(FactoriesSelfTest, RegularPolyhedraHaveClosedFormCountsAndEdges) {
  const Expected cases[] = {{"tetrahedron", tetrahedron_core(1.5), 4, 6, 4, 3, 3, 1.5},
                            {"octahedron", octahedron_core(0.7), 6, 12, 8, 3, 4, 0.7},
                            {"icosahedron", icosahedron_core(2.0), 12, 30, 20, 3, 5, 2.0},
                            {"cube", box_core(1, 1, 1), 8, 12, 6, 4, 3, 1.0}};
  for (const auto &x : cases) {
    SCOPED_TRACE(x.name);
    const ConvexCore &c = x.core;
    EXPECT_EQ(c.kind, CoreKind::Polyhedron);
    EXPECT_EQ(c.num_vertices(), x.v);
    EXPECT_EQ(c.num_edges(), x.e);
    EXPECT_EQ(c.num_faces(), x.f);
    EXPECT_EQ(check_core(c), "");
    for (int f = 0; f < c.num_faces(); ++f) EXPECT_EQ(c.face_size(f), x.face_size);
    for (int v = 0; v < c.num_vertices(); ++v)
      EXPECT_EQ(c.vertex_edge_offsets[v + 1] - c.vertex_edge_offsets[v], x.degree);
    expect_all_edges(c, x.edge);
    expect_centred(c);
    expect_outward_normals(c);
  }
}

TEST(FactoriesSelfTest, BoxHasItsExtentsAndAxisNormals) {
  const ConvexCore c = box_core(2, 3, 5);
  ASSERT_EQ(check_core(c), "");
  EXPECT_EQ(c.num_vertices(), 8);
  EXPECT_EQ(c.num_edges(), 12);
  EXPECT_EQ(c.num_faces(), 6);
  for (const Vec3 &v : c.vertices) {
    EXPECT_DOUBLE_EQ(std::abs(v.x), 1.0);
    EXPECT_DOUBLE_EQ(std::abs(v.y), 1.5);
    EXPECT_DOUBLE_EQ(std::abs(v.z), 2.5);
  }
  for (const Vec3 &n : c.face_normals) EXPECT_NEAR(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0, 1e-15);
  expect_outward_normals(c);
  EXPECT_NEAR(diameter(c), std::sqrt(4.0 + 9.0 + 25.0), 1e-14);
}

TEST(FactoriesSelfTest, PointCoreIsOneVertexWithEmptyAdjacency) {
  const ConvexCore c = point_core();
  EXPECT_EQ(c.kind, CoreKind::Point);
  ASSERT_EQ(c.num_vertices(), 1);
  EXPECT_EQ(c.vertices[0], (Vec3{0, 0, 0}));
  EXPECT_EQ(c.num_edges(), 0);
  EXPECT_EQ(c.num_faces(), 0);
  EXPECT_EQ(c.vertex_edge_offsets, (std::vector<int>{0, 0}));
  EXPECT_TRUE(c.vertex_edges.empty());
  EXPECT_EQ(check_core(c), "");
  EXPECT_EQ(diameter(c), 0);
}

TEST(FactoriesSelfTest, SegmentCoreLiesAlongXCentred) {
  const ConvexCore c = segment_core(3);
  EXPECT_EQ(c.kind, CoreKind::Segment);
  ASSERT_EQ(c.num_vertices(), 2);
  EXPECT_EQ(c.vertices[0], (Vec3{-1.5, 0, 0}));
  EXPECT_EQ(c.vertices[1], (Vec3{1.5, 0, 0}));
  ASSERT_EQ(c.num_edges(), 1);
  EXPECT_EQ(c.edges[0], (std::array<int, 2>{0, 1}));
  EXPECT_EQ(c.edge_faces[0], (std::array<int, 2>{-1, -1}));
  EXPECT_EQ(c.vertex_edge_offsets, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(c.vertex_edges, (std::vector<int>{0, 0}));
  EXPECT_EQ(check_core(c), "");
  EXPECT_DOUBLE_EQ(diameter(c), 3);
}

TEST(FactoriesSelfTest, AdjacencyIsConsistentWithFaces) {
  const ConvexCore c = icosahedron_core(1);
  for (int e = 0; e < c.num_edges(); ++e) {
    EXPECT_LT(c.edges[e][0], c.edges[e][1]);
    if (e > 0) {
      EXPECT_LT(c.edges[e - 1], c.edges[e]);
    }
    const auto [f0, f1] = c.edge_faces[e];
    ASSERT_GE(f0, 0);
    ASSERT_GE(f1, 0);
    EXPECT_NE(f0, f1);
  }
  // Half-edge k of face f runs from face_vertices[k] to the next vertex of f.
  for (int f = 0; f < c.num_faces(); ++f)
    for (int k = 0; k < c.face_size(f); ++k) {
      const int a = c.face_vertices[c.face_offsets[f] + k];
      const int b = c.face_vertices[c.face_offsets[f] + (k + 1) % c.face_size(f)];
      const int e = c.face_edges[c.face_offsets[f] + k];
      EXPECT_EQ(c.edges[e], (std::array<int, 2>{std::min(a, b), std::max(a, b)}));
      EXPECT_EQ(c.edge_faces[e][a < b ? 0 : 1], f);
    }
}

TEST(FactoriesSelfTest, TransformKeepsTheCoreValid) {
  test::Rng rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    ConvexCore c = box_core(1, 2, 3);
    const RigidTransform xf{rotation_matrix(test::random_rotation(rng)), test::random_in_ball(rng, 10)};
    const ConvexCore before = c;
    transform_core(c, xf);
    EXPECT_EQ(check_core(c), "");
    EXPECT_NEAR(diameter(c), diameter(before), 1e-12);
    for (int v = 0; v < c.num_vertices(); ++v) EXPECT_NEAR(norm(c.vertices[v] - xf.apply(before.vertices[v])), 0, 0);
    for (int f = 0; f < c.num_faces(); ++f)
      EXPECT_NEAR(norm(c.face_normals[f] - xf.apply_direction(before.face_normals[f])), 0, 0);
  }
}

TEST(FactoriesSelfTest, RejectsNonPositiveSizes) {
  EXPECT_THROW(segment_core(0), Error);
  EXPECT_THROW(box_core(1, -1, 1), Error);
  EXPECT_THROW(tetrahedron_core(std::nan("")), Error);
  EXPECT_THROW(octahedron_core(-2), Error);
  EXPECT_THROW(icosahedron_core(0), Error);
}

} // namespace
} // namespace polydem::geometry
