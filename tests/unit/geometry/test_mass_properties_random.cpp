// Mass properties of random dilated hulls: the Steiner formula, the tiling of the sphere by the
// vertex normal cones, covariance under rigid motions, and an independent Monte Carlo check of
// volume, centroid and inertia (within 4 standard errors).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "dilated_monte_carlo.hpp"
#include "expect_math.hpp"
#include "polydem/geometry/factories.hpp"
#include "polydem/geometry/hull.hpp"
#include "polydem/geometry/mass_properties.hpp"
#include "random_pose.hpp"

namespace polydem::geometry {
namespace {

using test::Rng;
constexpr Real pi = std::numbers::pi_v<Real>;

using test::expect_mat_near;
using test::max_abs;

/// A random polyhedron: the hull of n points in an ellipsoid with semi-axes 1, 0.7, 0.5.
ConvexCore random_hull(Rng &rng, int n) {
  std::vector<Vec3> p;
  for (int i = 0; i < n; ++i) {
    const Vec3 x = test::random_in_ball(rng, 1);
    p.push_back({x.x, 0.7 * x.y, 0.5 * x.z});
  }
  return convex_hull(p);
}

/// A random convex polygon in a random plane through (0.2, −0.1, 0.3).
ConvexCore random_polygon(Rng &rng, int n) {
  const Quat q = test::random_rotation(rng);
  std::vector<Vec3> p;
  for (int i = 0; i < n; ++i) {
    const Real phi = test::uniform(rng, 0, 2 * pi), rho = test::uniform(rng, 0.5, 1);
    p.push_back(rotate(q, Vec3{rho * std::cos(phi), 0.6 * rho * std::sin(phi), 0}) + Vec3{0.2, -0.1, 0.3});
  }
  return convex_hull(p);
}

RigidTransform random_motion(Rng &rng) {
  return {rotation_matrix(test::random_rotation(rng)), test::random_in_ball(rng, 3)};
}

std::vector<ConvexCore> sample_cores(Rng &rng) {
  std::vector<ConvexCore> cores{point_core(),        segment_core(1.2),    box_core(1, 0.5, 0.3),
                                tetrahedron_core(1), octahedron_core(0.8), icosahedron_core(0.6)};
  for (int i = 0; i < 6; ++i) cores.push_back(random_hull(rng, 8 + 3 * i));
  for (int i = 0; i < 3; ++i) cores.push_back(random_polygon(rng, 5 + 4 * i));
  return cores;
}

// V_c by the divergence theorem: ⅓ Σ_f A_f (n_f · x_f), A_f from the face's cross products.
Real divergence_volume(const ConvexCore &c) {
  Real v = 0;
  for (int f = 0; f < c.num_faces(); ++f) {
    const int b = c.face_offsets[f], n = c.face_size(f);
    Vec3 twice_area{0, 0, 0};
    for (int k = 0; k < n; ++k)
      twice_area += cross(c.vertices[c.face_vertices[b + k]], c.vertices[c.face_vertices[b + (k + 1) % n]]);
    v += dot(twice_area, c.vertices[c.face_vertices[b]]) / 6;
  }
  return v;
}

TEST(MassPropertiesPropertyTest, SteinerFormulaOnRandomHulls) {
  Rng rng(20240611);
  for (int i = 0; i < 12; ++i) {
    const ConvexCore core = random_hull(rng, 6 + 2 * i);
    ASSERT_EQ(core.kind, CoreKind::Polyhedron);
    const MassProperties bare = dilated_mass_properties(core, 0);
    EXPECT_NEAR(bare.volume, divergence_volume(core), 1e-13);
    const Real m = mean_curvature_integral(core), r = test::uniform(rng, 0.05, 1.5);
    const MassProperties p = dilated_mass_properties(core, r);
    const Real volume = bare.volume + bare.surface_area * r + m * r * r + 4 * pi / 3 * r * r * r;
    EXPECT_NEAR(p.volume, volume, 1e-12 * volume) << "hull " << i;
    const Real area = bare.surface_area + 2 * m * r + 4 * pi * r * r;
    EXPECT_NEAR(p.surface_area, area, 1e-12 * area) << "hull " << i;
  }
}

TEST(MassPropertiesPropertyTest, VertexNormalConesTileTheSphere) {
  Rng rng(77);
  for (const ConvexCore &core : sample_cores(rng)) {
    SCOPED_TRACE(std::string(to_string(core.kind)) + " with " + std::to_string(core.num_vertices()) + " vertices");
    NormalCone sum;
    for (int v = 0; v < core.num_vertices(); ++v) {
      const NormalCone c = vertex_normal_cone(core, v);
      EXPECT_GT(c.solid_angle, 0);
      EXPECT_NEAR(c.second(0, 0) + c.second(1, 1) + c.second(2, 2), c.solid_angle, 1e-13);
      sum.solid_angle += c.solid_angle;
      sum.first += c.first;
      sum.second = sum.second + c.second;
    }
    EXPECT_NEAR(sum.solid_angle, 4 * pi, 1e-12);
    EXPECT_NEAR(norm(sum.first), 0, 1e-12);
    expect_mat_near(sum.second, (4 * pi / 3) * Mat3::identity(), 1e-12);
  }
}

TEST(MassPropertiesPropertyTest, CovariantUnderRigidMotions) {
  Rng rng(5);
  for (const ConvexCore &core : sample_cores(rng)) {
    SCOPED_TRACE(to_string(core.kind));
    const Real r = test::uniform(rng, 0.1, 0.8);
    const RigidTransform xf = random_motion(rng);
    ConvexCore moved = core;
    transform_core(moved, xf);
    const MassProperties p = dilated_mass_properties(core, r), q = dilated_mass_properties(moved, r);
    EXPECT_NEAR(q.volume, p.volume, 1e-12 * p.volume);
    EXPECT_NEAR(q.surface_area, p.surface_area, 1e-12 * p.surface_area);
    EXPECT_NEAR(norm(q.centroid - xf.apply(p.centroid)), 0, 1e-12 * (1 + norm(xf.translation)));
    const Mat3 &rot = xf.rotation;
    expect_mat_near(q.inertia, rot * p.inertia * transpose(rot), 1e-12 * max_abs(p.inertia));
  }
}

// Regular polyhedra have isotropic second moments, in any orientation: an exact check of the
// off-diagonal terms of the wedges and sectors at non-right angles.
TEST(MassPropertiesPropertyTest, RotatedRegularPolyhedraHaveIsotropicInertia) {
  Rng rng(99);
  for (const ConvexCore &core : {tetrahedron_core(1), box_core(1, 1, 1), octahedron_core(0.8), icosahedron_core(0.6)}) {
    ConvexCore moved = core;
    transform_core(moved, random_motion(rng));
    const MassProperties p = dilated_mass_properties(moved, 0.3);
    const Real i = p.inertia(0, 0);
    expect_mat_near(p.inertia, i * Mat3::identity(), 1e-12 * i);
  }
}

void expect_monte_carlo_agrees(const ConvexCore &core, Real r, std::uint64_t seed) {
  const MassProperties p = dilated_mass_properties(core, r);
  const test::MonteCarloMoments mc = test::monte_carlo_moments(core, r, p.centroid, 200000, seed);
  const Mat3 &i = p.inertia;
  const Real want[10] = {p.volume, 0, 0, 0, i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2), i(1, 2)};
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(mc.value[k], want[k], 4 * mc.sigma[k]) << "component " << k;
  EXPECT_LT(mc.sigma[0], 0.01 * p.volume); // the check has teeth
}

TEST(MassPropertiesMonteCarloTest, RandomHullsAgreeWithSampling) {
  Rng rng(314159);
  for (int i = 0; i < 3; ++i) {
    const ConvexCore core = random_hull(rng, 7 + 5 * i);
    SCOPED_TRACE(i);
    expect_monte_carlo_agrees(core, 0.15 + 0.15 * i, 1000 + i);
  }
}

TEST(MassPropertiesMonteCarloTest, TetrahedronAndPolygonAgreeWithSampling) {
  Rng rng(2718);
  expect_monte_carlo_agrees(tetrahedron_core(1.1), 0.3, 11);
  expect_monte_carlo_agrees(random_polygon(rng, 7), 0.25, 12);
}

} // namespace
} // namespace polydem::geometry
