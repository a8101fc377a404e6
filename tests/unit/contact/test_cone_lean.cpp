// The normal-cone leans of feature_tests.hpp against their definitions, computed here from the
// core's geometry alone: a vertex's lean is the largest n·u over the unit directions u of its
// edges, away from it; an edge's the largest n·t over the unit normals t that lie in each of its
// faces' planes, perpendicular to the edge, pointing into the face.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "polydem/contact/feature_tests.hpp"
#include "polydem/geometry/factories.hpp"
#include "test_body.hpp"

using namespace polydem;

namespace {

constexpr Real kInf = std::numeric_limits<Real>::infinity();

Vec3 random_unit(std::mt19937 &rng) {
  std::normal_distribution<Real> g;
  return normalized(Vec3{g(rng), g(rng), g(rng)});
}

Real vertex_lean_by_definition(const contact::CoreView &c, int i, const Vec3 &n) {
  Real lean = -kInf;
  for (int e = 0; e < c.num_edges; ++e) {
    const int a = c.edges[2 * e], b = c.edges[2 * e + 1];
    if (a == i || b == i) lean = std::max(lean, dot(n, normalized(c.vertices[a == i ? b : a] - c.vertices[i])));
  }
  return lean;
}

Real edge_lean_by_definition(const contact::CoreView &c, int e, const Vec3 &n) {
  const Vec3 p = c.vertices[c.edges[2 * e]], u = normalized(c.vertices[c.edges[2 * e + 1]] - p);
  Real lean = -kInf;
  for (int s = 0; s < 2; ++s) {
    const int f = c.edge_faces[2 * e + s];
    if (f < 0) continue;
    Vec3 centroid{0, 0, 0};
    for (int k = c.face_offsets[f]; k < c.face_offsets[f + 1]; ++k) centroid += c.vertices[c.face_vertices[k]];
    centroid = centroid / Real(c.face_offsets[f + 1] - c.face_offsets[f]);
    Vec3 t = normalized(cross(c.face_normals[f], u));
    if (dot(t, centroid - p) < 0) t = -t;
    lean = std::max(lean, dot(n, t));
  }
  return lean;
}

TEST(ConeLean, EqualsItsDefinitionOnRandomDirections) {
  std::mt19937 rng(5);
  for (const geometry::ConvexCore &core :
       {geometry::box_core(1, 2, 3), geometry::icosahedron_core(1), geometry::tetrahedron_core(1)}) {
    const test::Body body(core, 0.1);
    const contact::CoreView c = body.view();
    for (int trial = 0; trial < 100; ++trial) {
      const Vec3 n = random_unit(rng);
      for (int i = 0; i < c.num_vertices; ++i)
        EXPECT_NEAR(contact::vertex_cone_lean(c, i, n), vertex_lean_by_definition(c, i, n), 1e-12);
      for (int e = 0; e < c.num_edges; ++e)
        EXPECT_NEAR(contact::edge_cone_lean(c, e, n), edge_lean_by_definition(c, e, n), 1e-12);
    }
  }
}

TEST(ConeLean, BoxCornerAndEdgeValues) {
  // A box's corner: its edges run along −s_x x̂, −s_y ŷ, −s_z ẑ (s its octant's signs).
  const test::Body box(geometry::box_core(1, 2, 3), 0.1);
  const contact::CoreView c = box.view();
  for (int i = 0; i < c.num_vertices; ++i) {
    const Vec3 v = c.vertices[i], s{v.x > 0 ? 1. : -1., v.y > 0 ? 1. : -1., v.z > 0 ? 1. : -1.};
    EXPECT_NEAR(contact::vertex_cone_lean(c, i, normalized(s)), -1 / std::sqrt(Real(3)), 1e-12); // inside
    EXPECT_NEAR(contact::vertex_cone_lean(c, i, {s.x, 0, 0}), 0, 1e-12); // on the cone's boundary
    // Tipped past the boundary by 0.1 rad towards −s_y: leans out by sin 0.1.
    EXPECT_NEAR(contact::vertex_cone_lean(c, i, {s.x * std::cos(0.1), -s.y * std::sin(0.1), 0}), std::sin(0.1), 1e-12);
  }
  for (int e = 0; e < c.num_edges; ++e) // a face normal lies on its edges' wedge boundary
    EXPECT_NEAR(contact::edge_cone_lean(c, e, c.face_normals[c.edge_faces[2 * e]]), 0, 1e-12);
}

} // namespace
