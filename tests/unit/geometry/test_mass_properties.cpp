// Exact mass properties of dilated cores against closed forms: sphere, capsule, rounded box,
// rounded plate, rounded regular tetrahedron (Steiner), and single normal cones. Each closed form
// below is derived independently of the decomposition in src/geometry (slabs, cylinder pieces
// and ball pieces about the body's axes).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

#include "expect_math.hpp"
#include "polydem/core/error.hpp"
#include "polydem/geometry/factories.hpp"
#include "polydem/geometry/hull.hpp"
#include "polydem/geometry/mass_properties.hpp"

namespace polydem::geometry {
namespace {

constexpr Real pi = std::numbers::pi_v<Real>;
constexpr Real kRel = 1e-12;

Mat3 diag(Real a, Real b, Real c) { return {{{a, 0, 0}, {0, b, 0}, {0, 0, c}}}; }

using test::expect_mat_near;
using test::expect_vec_near;
using test::max_abs;

void expect_props(const MassProperties &p, Real volume, Real area, const Mat3 &inertia, Real size) {
  EXPECT_NEAR(p.volume, volume, kRel * volume);
  EXPECT_NEAR(p.surface_area, area, kRel * area);
  expect_vec_near(p.centroid, {0, 0, 0}, kRel * size);
  expect_mat_near(p.inertia, inertia, kRel * max_abs(inertia));
}

TEST(MassPropertiesVerificationTest, SphereFromPointCore) {
  const Real r = 0.7;
  const MassProperties p = dilated_mass_properties(point_core(), r);
  const Real i = 8 * pi / 15 * std::pow(r, 5); // 2/5 m r²
  expect_props(p, 4 * pi / 3 * r * r * r, 4 * pi * r * r, diag(i, i, i), r);
}

TEST(MassPropertiesVerificationTest, CapsuleFromSegmentCore) {
  const Real len = 1.3, r = 0.4;
  const Real mc = pi * r * r * len, ms = 4 * pi / 3 * r * r * r; // cylinder, two hemispheres
  const Real axial = mc * r * r / 2 + ms * 2 * r * r / 5;
  const Real transverse = mc * (len * len / 12 + r * r / 4) + ms * (2 * r * r / 5 + len * len / 4 + 3 * len * r / 8);
  const MassProperties p = dilated_mass_properties(segment_core(len), r);
  expect_props(p, mc + ms, 2 * pi * r * len + 4 * pi * r * r, diag(axial, transverse, transverse), len);
}

// ∫x² dV of the rounded box a × b × c ⊕ r (x along a): the box, 6 slabs, 12 quarter cylinders
// (quarter disk: area πr²/4, ∫η = r³/3, ∫η² = πr⁴/16) and 8 ball octants (∫ξ = πr⁴/16, ∫ξ² = πr⁵/30).
Real rounded_box_x2(Real a, Real b, Real c, Real r) {
  const Real h = a / 2;
  Real s = a * b * c * a * a / 12;                               // box
  s += 2 * r * b * c * (r * r / 12 + (h + r / 2) * (h + r / 2)); // slabs ⊥ x
  s += 2 * (a * r * c + a * b * r) * a * a / 12;                 // slabs ⊥ y, ⊥ z
  s += 4 * (pi * r * r / 4) * a * a * a / 12;                    // quarter cylinders ∥ x
  const Real across = h * h * pi * r * r / 4 + a * r * r * r / 3 + pi * std::pow(r, 4) / 16;
  s += 4 * (b + c) * across; // quarter cylinders ∥ y, ∥ z
  s += 8 * (h * h * pi * r * r * r / 6 + a * pi * std::pow(r, 4) / 16 + pi * std::pow(r, 5) / 30); // octants
  return s;
}

TEST(MassPropertiesVerificationTest, RoundedBoxMatchesSlabCylinderOctantSum) {
  const Real a = 1.0, b = 0.6, c = 0.35, r = 0.2;
  const Real sx = rounded_box_x2(a, b, c, r), sy = rounded_box_x2(b, c, a, r), sz = rounded_box_x2(c, a, b, r);
  const Real volume = a * b * c + 2 * (a * b + b * c + c * a) * r + pi * (a + b + c) * r * r + 4 * pi / 3 * r * r * r;
  const Real area = 2 * (a * b + b * c + c * a) + 2 * pi * r * (a + b + c) + 4 * pi * r * r;
  const MassProperties p = dilated_mass_properties(box_core(a, b, c), r);
  expect_props(p, volume, area, diag(sy + sz, sz + sx, sx + sy), a);
}

// ∫x² dV of the rounded rectangle a × b (x along a, normal z) ⊕ r: the slab 2r thick, 4 half
// cylinders (half disk: area πr²/2, ∫η = 2r³/3, ∫η² = ∫ζ² = πr⁴/8) and 4 quarter balls
// (volume πr³/3, ∫ξ = πr⁴/8, ∫ξ² = πr⁵/15).
Real rounded_plate_x2(Real a, Real b, Real r) {
  const Real h = a / 2;
  Real s = 2 * a * b * r * a * a / 12;
  s += 2 * (pi * r * r / 2) * a * a * a / 12;
  s += 2 * b * (h * h * pi * r * r / 2 + a * 2 * r * r * r / 3 + pi * std::pow(r, 4) / 8);
  s += 4 * (h * h * pi * r * r * r / 3 + a * pi * std::pow(r, 4) / 8 + pi * std::pow(r, 5) / 15);
  return s;
}

Real rounded_plate_z2(Real a, Real b, Real r) {
  return 2 * a * b * r * r * r / 3 + 2 * (a + b) * pi * std::pow(r, 4) / 8 + 4 * pi * std::pow(r, 5) / 15;
}

TEST(MassPropertiesVerificationTest, RoundedPlateFromPolygonCore) {
  for (const auto &[a, b] : {std::pair<Real, Real>{0.8, 0.8}, {1.1, 0.45}}) {
    SCOPED_TRACE(a / b);
    const Real r = 0.15;
    const ConvexCore core =
        convex_hull({{-a / 2, -b / 2, 0}, {a / 2, -b / 2, 0}, {a / 2, b / 2, 0}, {-a / 2, b / 2, 0}});
    ASSERT_EQ(core.kind, CoreKind::Polygon);
    const Real sx = rounded_plate_x2(a, b, r), sy = rounded_plate_x2(b, a, r), sz = rounded_plate_z2(a, b, r);
    const Real volume = 2 * a * b * r + pi * (a + b) * r * r + 4 * pi / 3 * r * r * r;
    const Real area = 2 * a * b + 2 * pi * (a + b) * r + 4 * pi * r * r;
    expect_props(dilated_mass_properties(core, r), volume, area, diag(sy + sz, sz + sx, sx + sy), a);
    EXPECT_NEAR(mean_curvature_integral(core), pi * (a + b), kRel * a);
  }
}

// Regular tetrahedron, edge L: V = L³/(6√2), S = √3 L², interior dihedral angle θ = acos(1/3),
// M = ½ · 6 L (π − θ). Its second-moment tensor is isotropic (cubic symmetry).
TEST(MassPropertiesVerificationTest, RoundedTetrahedronFollowsSteiner) {
  const Real len = 1.2, r = 0.25, theta = std::acos(Real(1) / 3);
  const Real vc = len * len * len / (6 * std::sqrt(Real(2))), sc = std::sqrt(Real(3)) * len * len;
  const Real mc = 3 * len * (pi - theta);
  const ConvexCore core = tetrahedron_core(len);
  EXPECT_NEAR(mean_curvature_integral(core), mc, kRel * mc);
  const MassProperties p = dilated_mass_properties(core, r);
  const Real volume = vc + sc * r + mc * r * r + 4 * pi / 3 * r * r * r;
  EXPECT_NEAR(p.volume, volume, kRel * volume);
  EXPECT_NEAR(p.surface_area, sc + 2 * mc * r + 4 * pi * r * r, kRel * sc);
  expect_vec_near(p.centroid, {0, 0, 0}, kRel * len);
  const Real i = p.inertia(0, 0);
  expect_mat_near(p.inertia, diag(i, i, i), kRel * i);
  const MassProperties bare = dilated_mass_properties(core, 0);
  EXPECT_NEAR(bare.inertia(0, 0), vc * len * len / 20, kRel * i); // solid tetrahedron: m L²/20
}

// A cube's vertex cone is an octant: |Ω| = π/2, ∫ω = π/4 s, ∫ω_i² = π/6, ∫ω_i ω_j = s_i s_j / 3.
TEST(MassPropertiesVerificationTest, CubeVertexConeIsAnOctant) {
  const ConvexCore core = box_core(2, 2, 2);
  for (int v = 0; v < core.num_vertices(); ++v) {
    const Vec3 s = core.vertices[v];
    const NormalCone cone = vertex_normal_cone(core, v);
    EXPECT_NEAR(cone.solid_angle, pi / 2, 1e-14);
    expect_vec_near(cone.first, (pi / 4) * s, 1e-14);
    Mat3 want = (pi / 6) * Mat3::identity();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (i != j) want(i, j) = s[i] * s[j] / 3;
    expect_mat_near(cone.second, want, 1e-14);
  }
}

// Segment end: a hemisphere (∫ω = π u, ∫ωωᵀ = 2π/3 I); point: the sphere.
TEST(MassPropertiesVerificationTest, SegmentAndPointCones) {
  const ConvexCore seg = segment_core(2);
  for (int v = 0; v < 2; ++v) {
    const NormalCone cone = vertex_normal_cone(seg, v);
    EXPECT_NEAR(cone.solid_angle, 2 * pi, 1e-14);
    expect_vec_near(cone.first, Vec3{pi * seg.vertices[v].x, 0, 0}, 1e-14);
    expect_mat_near(cone.second, (2 * pi / 3) * Mat3::identity(), 1e-14);
  }
  const NormalCone ball = vertex_normal_cone(point_core(), 0);
  EXPECT_NEAR(ball.solid_angle, 4 * pi, 1e-14);
  expect_mat_near(ball.second, (4 * pi / 3) * Mat3::identity(), 1e-14);
}

TEST(MassPropertiesVerificationTest, ZeroRadiusGivesTheCoreAndZeroVolumeIsHandled) {
  const MassProperties box = dilated_mass_properties(box_core(1, 2, 3), 0);
  EXPECT_NEAR(box.volume, 6, 6 * kRel);
  EXPECT_NEAR(box.surface_area, 22, 22 * kRel);
  expect_mat_near(box.inertia, diag(6 * 13 / 12.0, 6 * 10 / 12.0, 6 * 5 / 12.0), 10 * kRel);
  const MassProperties seg = dilated_mass_properties(segment_core(1), 0);
  EXPECT_EQ(seg.volume, 0);
  expect_mat_near(seg.inertia, Mat3::zero(), 0);
  EXPECT_NEAR(mean_curvature_integral(segment_core(1.5)), 1.5 * pi, 1e-14);
  EXPECT_EQ(mean_curvature_integral(point_core()), 0);
}

TEST(MassPropertiesVerificationTest, RejectsBadRadius) {
  for (const Real r : {Real(-0.5), std::nan(""), std::numeric_limits<Real>::infinity()}) {
    try {
      dilated_mass_properties(box_core(1, 1, 1), r);
      ADD_FAILURE() << "no error for radius " << r;
    } catch (const Error &e) {
      EXPECT_NE(std::string(e.what()).find("radius"), std::string::npos) << e.what();
    }
  }
}

} // namespace
} // namespace polydem::geometry
