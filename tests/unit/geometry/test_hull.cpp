// convex_hull: polyhedra (with redundant points), random clouds, degenerate and near-degenerate
// sets, and input errors.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "polydem/core/error.hpp"
#include "polydem/geometry/hull.hpp"
#include "random_pose.hpp"

namespace polydem::geometry {
namespace {

// Largest height of p above any face plane (<= 0 inside a polyhedron).
Real height_above(const ConvexCore &c, const Vec3 &p) {
  Real h = -std::numeric_limits<Real>::infinity();
  for (int f = 0; f < c.num_faces(); ++f)
    h = std::max(h, dot(c.face_normals[f], p - c.vertices[c.face_vertices[c.face_offsets[f]]]));
  return h;
}

// Largest distance of p outside the polygon's edges, in the polygon's plane.
Real outside_polygon(const ConvexCore &c, const Vec3 &p) {
  const Vec3 n = c.face_normals[0];
  Real h = -std::numeric_limits<Real>::infinity();
  for (int k = 0; k < c.face_size(0); ++k) {
    const Vec3 a = c.vertices[c.face_vertices[k]], b = c.vertices[c.face_vertices[(k + 1) % c.face_size(0)]];
    h = std::max(h, dot(normalized(cross(b - a, n)), p - a));
  }
  return h;
}

bool contains_vertex(const ConvexCore &c, const Vec3 &p) {
  for (const Vec3 &v : c.vertices)
    if (v == p) return true;
  return false;
}

std::vector<Vec3> cube_with_redundant_points(Real noise, test::Rng &rng) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i) pts.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
  const auto jitter = [&] { return test::uniform(rng, -noise, noise); };
  for (int axis = 0; axis < 3; ++axis)
    for (const Real side : {-1.0, 1.0})
      for (int k = 0; k < 5; ++k) {
        Real q[3] = {test::uniform(rng, -0.9, 0.9), test::uniform(rng, -0.9, 0.9), test::uniform(rng, -0.9, 0.9)};
        q[axis] = side + jitter(); // inside a face
        pts.push_back({q[0], q[1], q[2]});
        q[(axis + 1) % 3] = side + jitter(); // on an edge
        pts.push_back({q[0], q[1], q[2]});
      }
  for (int k = 0; k < 10; ++k) pts.push_back(test::random_in_ball(rng, 0.9)); // interior
  return pts;
}

void expect_cube(const ConvexCore &c) {
  EXPECT_EQ(c.kind, CoreKind::Polyhedron);
  EXPECT_EQ(check_core(c), "");
  EXPECT_EQ(c.num_vertices(), 8);
  EXPECT_EQ(c.num_edges(), 12);
  EXPECT_EQ(c.num_faces(), 6);
  for (int f = 0; f < c.num_faces(); ++f) EXPECT_EQ(c.face_size(f), 4);
}

TEST(HullSelfTest, CubeWithFaceEdgeAndInteriorPointsKeepsOnlyCorners) {
  test::Rng rng(1);
  const auto pts = cube_with_redundant_points(0, rng);
  const ConvexCore c = convex_hull(pts);
  expect_cube(c);
  for (const Vec3 &v : c.vertices) EXPECT_EQ(std::abs(v.x) + std::abs(v.y) + std::abs(v.z), 3.0);
  for (const Vec3 &p : pts) EXPECT_LE(height_above(c, p), 1e-12);
}

TEST(HullSelfTest, RotatedCubeWithNoisyRedundantPointsIsStillACube) {
  for (const Real noise : {1e-15, 1e-13, 1e-12, 1e-11}) {
    test::Rng rng(2);
    auto pts = cube_with_redundant_points(noise, rng);
    const Mat3 r = rotation_matrix(test::random_rotation(rng));
    for (Vec3 &p : pts) p = r * p + Vec3{3, -2, 5};
    SCOPED_TRACE(noise);
    expect_cube(convex_hull(pts));
  }
}

TEST(HullSelfTest, RandomCloudsInABallGiveValidHullsContainingEveryPoint) {
  for (int seed = 0; seed < 20; ++seed) {
    SCOPED_TRACE(seed);
    test::Rng rng(100 + seed);
    std::vector<Vec3> pts;
    for (int i = 0; i < 50; ++i) pts.push_back(test::random_in_ball(rng, 1.0));
    const ConvexCore c = convex_hull(pts);
    ASSERT_EQ(c.kind, CoreKind::Polyhedron);
    ASSERT_EQ(check_core(c), "");
    EXPECT_LE(c.num_vertices(), 50);
    for (const Vec3 &p : pts) EXPECT_LE(height_above(c, p), 1e-12);
    for (const Vec3 &v : c.vertices) {
      bool is_input = false;
      for (const Vec3 &p : pts) is_input = is_input || p == v;
      EXPECT_TRUE(is_input);
    }
  }
}

TEST(HullSelfTest, PointsOnASphereAreAllVertices) {
  test::Rng rng(3);
  std::vector<Vec3> pts;
  for (int i = 0; i < 200; ++i) pts.push_back(test::random_unit(rng));
  const ConvexCore c = convex_hull(pts);
  ASSERT_EQ(check_core(c), "");
  EXPECT_EQ(c.num_vertices(), 200);
}

TEST(HullSelfTest, OnePointOrARepeatedPointIsAPointCore) {
  for (const auto &pts : {std::vector<Vec3>{{1, 2, 3}}, std::vector<Vec3>(7, Vec3{1, 2, 3})}) {
    const ConvexCore c = convex_hull(pts);
    EXPECT_EQ(c.kind, CoreKind::Point);
    ASSERT_EQ(c.num_vertices(), 1);
    EXPECT_EQ(c.vertices[0], (Vec3{1, 2, 3}));
    EXPECT_EQ(c.vertex_edge_offsets, (std::vector<int>{0, 0}));
    EXPECT_EQ(check_core(c), "");
  }
}

TEST(HullSelfTest, TwoOrCollinearPointsAreASegmentBetweenTheExtremes) {
  const Vec3 a{1, 1, 1}, d{0.6, -0.8, 0};
  std::vector<Vec3> pts{a + 0.3 * d, a - 2.0 * d, a + 5.0 * d, a, a + 5.0 * d, a + 1.0 * d};
  const ConvexCore c = convex_hull(pts);
  EXPECT_EQ(c.kind, CoreKind::Segment);
  ASSERT_EQ(c.num_vertices(), 2);
  EXPECT_TRUE(contains_vertex(c, a - 2.0 * d));
  EXPECT_TRUE(contains_vertex(c, a + 5.0 * d));
  EXPECT_EQ(c.num_edges(), 1);
  EXPECT_EQ(c.num_faces(), 0);
  EXPECT_EQ(check_core(c), "");

  const ConvexCore two = convex_hull({{0, 0, 0}, {0, 0, 2}});
  EXPECT_EQ(two.kind, CoreKind::Segment);
  EXPECT_EQ(check_core(two), "");
  EXPECT_DOUBLE_EQ(diameter(two), 2);
}

void expect_polygon(const ConvexCore &c, int n) {
  ASSERT_EQ(c.kind, CoreKind::Polygon);
  ASSERT_EQ(check_core(c), "");
  EXPECT_EQ(c.num_vertices(), n);
  EXPECT_EQ(c.num_edges(), n);
  ASSERT_EQ(c.num_faces(), 2);
  EXPECT_EQ(c.num_vertices() - c.num_edges() + c.num_faces(), 2);
  EXPECT_NEAR(dot(c.face_normals[0], c.face_normals[1]), -1, 1e-15);
  for (const auto &ef : c.edge_faces) {
    EXPECT_TRUE((ef == std::array<int, 2>{0, 1}) || (ef == std::array<int, 2>{1, 0}));
  }
}

TEST(HullSelfTest, CoplanarRandomPointsAreATwoFacedPolygon) {
  for (int seed = 0; seed < 10; ++seed) {
    SCOPED_TRACE(seed);
    test::Rng rng(200 + seed);
    const Mat3 r = rotation_matrix(test::random_rotation(rng));
    std::vector<Vec3> pts;
    for (int i = 0; i < 40; ++i) {
      const Vec3 q = test::random_in_ball(rng, 1.0);
      pts.push_back(r * Vec3{q.x, q.y, 0} + Vec3{1, 2, 3});
    }
    const ConvexCore c = convex_hull(pts);
    expect_polygon(c, c.num_vertices());
    EXPECT_GE(c.num_vertices(), 3);
    EXPECT_NEAR(std::abs(dot(c.face_normals[0], r * Vec3{0, 0, 1})), 1, 1e-12);
    for (const Vec3 &p : pts) EXPECT_LE(outside_polygon(c, p), 1e-12);
  }
}

TEST(HullSelfTest, PlanarSquareWithInnerAndEdgePointsKeepsFourCorners) {
  std::vector<Vec3> pts{{0, 0, 1},     {2, 0, 1}, {2, 2, 1},     {0, 2, 1},   {1, 0, 1},   {2, 1.5, 1},
                        {0.5, 0.5, 1}, {1, 1, 1}, {1.9, 0.1, 1}, {0, 0.3, 1}, {1.2, 2, 1}, {0.3, 1.7, 1}};
  const ConvexCore c = convex_hull(pts);
  expect_polygon(c, 4);
  EXPECT_NEAR(std::abs(c.face_normals[0].z), 1, 1e-15);
  for (const Vec3 &v : c.vertices) EXPECT_TRUE((v.x == 0 || v.x == 2) && (v.y == 0 || v.y == 2));
  // The front face is counter-clockwise about its normal.
  const Vec3 a = c.vertices[c.face_vertices[0]], b = c.vertices[c.face_vertices[1]], d = c.vertices[c.face_vertices[2]];
  EXPECT_GT(dot(cross(b - a, d - a), c.face_normals[0]), 0);
}

TEST(HullSelfTest, PointsWithTinyNoiseOffAPlaneAreAPolygon) {
  test::Rng rng(4);
  std::vector<Vec3> pts;
  for (int i = 0; i < 30; ++i)
    pts.push_back({test::uniform(rng, -1, 1), test::uniform(rng, -1, 1), 0.5 + test::uniform(rng, -1e-14, 1e-14)});
  const ConvexCore c = convex_hull(pts);
  expect_polygon(c, c.num_vertices());
}

TEST(HullSelfTest, ThinButGenuinelyThreeDimensionalSetIsAPolyhedron) {
  const ConvexCore c = convex_hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1e-6}});
  EXPECT_EQ(c.kind, CoreKind::Polyhedron);
  EXPECT_EQ(check_core(c), "");
  EXPECT_EQ(c.num_faces(), 4);
}

TEST(HullSelfTest, RejectsEmptyAndNonFiniteInput) {
  try {
    convex_hull({});
    ADD_FAILURE() << "expected an error";
  } catch (const Error &e) {
    EXPECT_NE(std::string(e.what()).find("no points"), std::string::npos) << e.what();
  }
  const Real nan = std::numeric_limits<Real>::quiet_NaN(), inf = std::numeric_limits<Real>::infinity();
  for (const Vec3 bad : {Vec3{nan, 0, 0}, Vec3{0, inf, 0}}) {
    try {
      convex_hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, bad});
      ADD_FAILURE() << "expected an error";
    } catch (const Error &e) {
      EXPECT_NE(std::string(e.what()).find("point 3"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
    }
  }
}

} // namespace
} // namespace polydem::geometry
