// Face–face contacts against the pressure patch's closed form (pair_forces.hpp). Two parallel
// faces with a uniform overlap δ whose overlap polygon has area A carry one contact of total force
//   F = C ∫δ^{3/2} dA = k_H √R_c δ^{3/2},   C = k_H √R_c / A,   R_c = max(2 ρ_min, √(A/π)),
// whatever the number N of the polygon's corners. The areas, in closed form:
//   • square (core edge a) on a square shifted by (dx, dy), parallel: A = (a − dx)(a − dy), N = 4;
//   • square on a concentric square turned by ψ ∈ (0, π/2) about the normal: each side of the
//     turned square cuts one corner of the other off as a right triangle with legs
//     u = h (1 − tan(ψ/2)) and v = h (cos ψ + sin ψ − 1)/cos ψ (h = a/2), so A = a² − 2 u v, N = 8
//     (ψ = π/4: the regular octagon, A = 2(√2 − 1) a²);
//   • a cube on a larger face (a box's or a wall's): A = a², N = 4.
// (a) Static: the bodies are placed at δ and World::start() evaluates the forces once. Tolerance
//     1e-9 relative: δ = 1e-5 m is the difference of coordinates ~2e-2 m (round-off ~1e-17 m, so
//     1e-12 in δ), the area a sum of a few cross products (~1e-15).
// (b) Dynamic: a cube released at rest just touching a floor (a wall, and a fixed sphero-box body)
//     under gravity, with restitution damping (e = 0.5) and friction, settles where the contact
//     carries its weight, F = m g, so
//     δ = (m g / (k_H √R_c))^{2/3} with R_c from A = a², whatever the cube's yaw. Tolerance 1e-6
//     relative on δ and F: after 20 ms (~26 periods of the contact oscillation) the damped
//     oscillation about the rest state has decayed to |v| ~ 1e-13 m/s (δ within 1e-10 of its
//     rest value), and δ's round-off is ~1e-11 of it. Measured: δ within 6e-11, F within 1e-15.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "polydem/contact/detector.hpp"
#include "polydem/contact/packed_core.hpp"
#include "world_builders.hpp"

using namespace polydem;
using namespace polydem::verification;

namespace {

constexpr Real kEdge = 0.02;   ///< cube core edge a (m)
constexpr Real kRadius = 1e-3; ///< dilation radius ρ (m)
constexpr Real kPi = std::numbers::pi_v<Real>;

Real k_hertz() { return laws::mix(granite(), granite()).k_hertz; }

Real degrees(Real d) { return d * kPi / 180; }

Quat yaw(Real angle) { return quat_from_axis_angle({0, 0, 1}, angle); }

/// Area of a square of side a intersected with the same square turned by ψ about its centre.
Real turned_square_overlap(Real a, Real psi) {
  const Real h = a / 2, u = h * (1 - std::tan(psi / 2)), v = h * (std::cos(psi) + std::sin(psi) - 1) / std::cos(psi);
  return a * a - 2 * u * v;
}

/// The pressure patch's total force for a uniform overlap δ over the overlap area A.
Real area_rule_force(Real k_hertz, Real overlap, Real area) {
  const Real r_c = std::max(2 * kRadius, std::sqrt(area / kPi));
  return k_hertz * std::sqrt(r_c) * overlap * std::sqrt(overlap);
}

/// Corners of the face–face contact between bodies 0 and 1 (the reference detector's output).
int face_face_corners(const sim::World &w) {
  const auto &s = w.store();
  const contact::PackedCore ca(w.shape(s.shape[0]).core, w.shape(s.shape[0]).radius);
  const contact::PackedCore cb(w.shape(s.shape[1]).core, w.shape(s.shape[1]).radius);
  contact::FeatureContact buf[contact::kMaxPairContacts];
  contact::ContactBuffer out{buf, contact::kMaxPairContacts, 0, contact::DetectStatus::Ok};
  contact::detect_reference(ca.view(), {s.x[0], s.q[0], s.scale[0]}, cb.view(), {s.x[1], s.q[1], s.scale[1]},
                            contact::DetectorOptions(w.options().parallel_tol), out);
  EXPECT_EQ(out.status, contact::DetectStatus::Ok);
  return static_cast<int>(std::count_if(buf, buf + out.count, [](const auto &c) { return c.face_face; }));
}

struct Static {
  Real force;  ///< normal force on the upper body (N)
  int corners; ///< corners of its face–face contact
};

/// Cube 1 above cube 0 (both core edge a, at rest), shifted by (dx, dy), turned by ψ, overlap δ.
Static cube_on_cube(Real dx, Real dy, Real psi, Real overlap) {
  sim::World w;
  w.add_material(granite());
  w.add_shape(cube(kEdge, kRadius));
  w.add_body({0, 0, 1, {0, 0, 0}});
  w.add_body({0, 0, 1, {dx, dy, kEdge + 2 * kRadius - overlap}, yaw(psi)});
  w.set_options(options(1e-6, 1e-3));
  w.start();
  EXPECT_EQ(w.contacts(), 1) << "one face–face contact";
  const Vec3 f = w.store().force[1];
  EXPECT_NEAR(f.x, 0, 1e-12 * f.z);
  EXPECT_NEAR(f.y, 0, 1e-12 * f.z);
  return {f.z, face_face_corners(w)};
}

struct Settled {
  Real overlap, force, speed; ///< δ (m), contact force on the floor (N, downwards > 0), |v| (m/s)
};

/// A cube (yaw ψ) released touching the floor — a wall at z = 0, or the top of a fixed slab —
/// under gravity with restitution 0.5, settled for `steps` steps of 5 µs.
Settled settle_cube(Real psi, bool on_wall, int steps) {
  const Real slab = 0.02, g = 9.81;
  sim::World w;
  w.add_material(granite(0.5, 0.5));
  w.add_shape(cube(kEdge, kRadius));
  w.add_shape(geometry::make_template("slab", geometry::box_core(0.1, 0.1, slab), kRadius));
  // The floor's surface: z = 0 for the wall, the slab's dilated top face otherwise.
  const Real top = on_wall ? 0 : slab / 2 + kRadius;
  if (on_wall)
    w.add_wall({"floor", {{0, 0, 0}, {0, 0, 1}, 0}, {0, 0, 0}, 0});
  else
    w.add_body({1, 0, 1, {0, 0, 0}, Quat::identity(), {0, 0, 0}, {0, 0, 0}, integration::Motion::Fixed});
  const int cube_index = on_wall ? 0 : 1;
  w.add_body({0, 0, 1, {0, 0, top + kRadius + kEdge / 2}, yaw(psi)});
  w.set_options(options(5e-6, 1e-3, {0, 0, -g}));
  w.start();
  for (int s = 0; s < steps; ++s) w.step();
  const auto &st = w.store();
  const Real overlap = top + kRadius - (st.x[cube_index].z - kEdge / 2);
  const Real force = on_wall ? -w.wall_force(0).z : -st.force[0].z;
  return {overlap, force, norm(st.v[cube_index])};
}

} // namespace

TEST(FaceFaceVerification, ShiftedSquaresFollowAreaRule) {
  const Real overlap = 1e-5, dx = 3e-3, dy = 5e-3;
  const Static s = cube_on_cube(dx, dy, 0, overlap);
  const Real want = area_rule_force(k_hertz(), overlap, (kEdge - dx) * (kEdge - dy));
  EXPECT_EQ(s.corners, 4);
  EXPECT_NEAR(s.force, want, 1e-9 * want);
}

TEST(FaceFaceVerification, TurnedSquaresFollowAreaRule) {
  const Real overlap = 1e-5;
  for (Real psi : {degrees(17), degrees(30), degrees(45)}) {
    const Static s = cube_on_cube(0, 0, psi, overlap);
    const Real want = area_rule_force(k_hertz(), overlap, turned_square_overlap(kEdge, psi));
    EXPECT_EQ(s.corners, 8) << "yaw " << psi;
    EXPECT_NEAR(s.force, want, 1e-9 * want) << "yaw " << psi;
  }
}

TEST(FaceFaceVerification, ForceIndependentOfCornerCount) {
  // The 45° octagon (8 corners) and a shifted square of the same area (4 corners).
  const Real overlap = 1e-5, area = 2 * (std::numbers::sqrt2_v<Real> - 1) * kEdge * kEdge;
  const Real shift = kEdge - std::sqrt(area);
  const Static octagon = cube_on_cube(0, 0, degrees(45), overlap), square = cube_on_cube(shift, shift, 0, overlap);
  EXPECT_EQ(octagon.corners, 8);
  EXPECT_EQ(square.corners, 4);
  EXPECT_NEAR(octagon.force, square.force, 1e-9 * square.force);
  const Real want = area_rule_force(k_hertz(), overlap, area);
  EXPECT_NEAR(octagon.force, want, 1e-9 * want);
}

TEST(FaceFaceVerification, CubeOnBoxEqualsCubeOnWall) {
  // The cube's whole face lies on the larger face below: A = a², 4 corners, at any yaw.
  const Real overlap = 1e-5, psi = degrees(30), slab = 0.02;
  const Real want = area_rule_force(k_hertz(), overlap, kEdge * kEdge);
  sim::World on_box;
  on_box.add_material(granite());
  on_box.add_shape(cube(kEdge, kRadius));
  on_box.add_shape(geometry::make_template("slab", geometry::box_core(0.1, 0.1, slab), kRadius));
  on_box.add_body({1, 0, 1, {0, 0, 0}});
  on_box.add_body({0, 0, 1, {0, 0, slab / 2 + kEdge / 2 + 2 * kRadius - overlap}, yaw(psi)});
  on_box.set_options(options(1e-6, 1e-3));
  on_box.start();
  EXPECT_EQ(on_box.contacts(), 1);
  EXPECT_EQ(face_face_corners(on_box), 4);
  const Real f_box = on_box.store().force[1].z;

  sim::World on_wall;
  on_wall.add_material(granite());
  on_wall.add_shape(cube(kEdge, kRadius));
  on_wall.add_body({0, 0, 1, {0, 0, kEdge / 2 + kRadius - overlap}, yaw(psi)});
  on_wall.add_wall({"floor", {{0, 0, 0}, {0, 0, 1}, 0}, {0, 0, 0}, 0});
  on_wall.set_options(options(1e-6, 1e-3));
  on_wall.start();
  EXPECT_EQ(on_wall.contacts(), 1);
  const Real f_wall = on_wall.store().force[0].z;

  EXPECT_NEAR(f_box, want, 1e-9 * want);
  EXPECT_NEAR(f_wall, want, 1e-9 * want);
  EXPECT_NEAR(on_wall.wall_force(0).z, -want, 1e-9 * want) << "the wall feels the reaction";
}

TEST(FaceFaceVerification, SettledCubeOverlapIndependentOfYaw) {
  sim::World probe;
  probe.add_material(granite(0.5, 0.5));
  probe.add_shape(cube(kEdge, kRadius));
  probe.add_body({});
  const Real weight = probe.store().mass[0] * 9.81;
  const Real r_c = std::max(2 * kRadius, kEdge / std::sqrt(kPi));
  const Real overlap = std::pow(weight / (k_hertz() * std::sqrt(r_c)), Real(2) / 3);
  for (bool on_wall : {true, false})
    for (Real psi : {degrees(0), degrees(17), degrees(45)}) {
      const Settled s = settle_cube(psi, on_wall, 4000);
      const std::string where = fmt::format("{} at yaw {:.0f}°", on_wall ? "wall" : "slab", psi * 180 / kPi);
      ::testing::Test::RecordProperty(
          where, fmt::format("delta {:.12g} m (theory {:.12g}), F {:.12g} N (mg {:.12g}), |v| {:.3g}", s.overlap,
                             overlap, s.force, weight, s.speed));
      EXPECT_NEAR(s.overlap, overlap, 1e-6 * overlap) << where;
      EXPECT_NEAR(s.force, weight, 1e-6 * weight) << where;
    }
}
