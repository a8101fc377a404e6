// A block on an incline of angle θ with Coulomb friction μ (any statics/dynamics text, e.g.
// Meriam & Kraige, Engineering Mechanics: Dynamics §3/4): the block is held by static friction
// when tan θ ≤ μ, else it slides with
//   a = g (sin θ − μ cos θ)
// down the slope. The block is a sphero-cube (core edge 20 mm, dilation r = 2 mm, granite,
// e = 0.3, μ = 0.5) resting face-down, one face–face contact (four corners, the pressure patch of
// pair_forces.hpp), placed at the static overlap of its normal load. The incline is either the
// floor z = 0 under gravity tilted by θ (equivalent: only the angle between g and the wall normal
// matters) or a wall tilted by θ under vertical g with the block rotated to match.
//  - Below the threshold (tan θ = 0.8 μ), 1e5 steps of 2e-6 s. The tangential spring starts
//    unloaded, so the block first slips elastically (the spring's deflection under the load,
//    m g sin θ / K_t ≈ 0.1 μm with K_t ≈ 1.7e6 N/m) while the normal, rocking and tangential
//    oscillations (periods ~1 ms) die out; creep is measured after 1e4 settling steps. Bounds:
//    the displacement along the slope after settling < 1e-3 r = 2 μm (20× that elastic scale: a
//    creeping block passes it at any creep rate above 1e-5 m/s), and the mean position over the
//    last 1e4 steps equals that over the first 1e4 after settling to 1e-12 m (any drift rate above
//    ~1e-11 m/s fails). Measured: 1.2e-14 m and 9e-17 m.
//  - Above it (tan θ = 1.5 μ), the velocity along the slope is fitted (least squares) over
//    0.01 s ≤ t ≤ 0.06 s: its slope must match a within 1 %. Once the normal force has settled
//    (the block starts at its static overlap, e = 0.3) the friction is exactly μ m g cos θ and the
//    integrator is exact for a constant force, so the engine should match to rounding; 1 % fails
//    on any error in the Coulomb cap or the normal load. Measured: 1.962 m/s² both ways (theory
//    1.962).
//  - On a fixed block of the same size (edges over edges, tilted gravity) instead of the wall: the
//    overlap polygon's corners are corners of both faces, and which features name each corner
//    changes between steps with the rounding of the block's tiny motions. The same two checks
//    (holding: the displacement bound; sliding: a over 0.01–0.03 s) show that a contact's spring
//    survives its features being renamed (pair_forces.hpp): when a new key started its spring
//    from zero, the block crept 10 μm (5e-3 r) in 0.18 s well below the friction angle.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <fmt/format.h>

#include "polydem/laws/normal.hpp"
#include "world_builders.hpp"

using namespace polydem;
using namespace polydem::verification;

namespace {

constexpr Real kEdge = 0.02, kRadius = 0.002, kG = 9.81, kMu = 0.5, kDt = 2e-6;

struct Incline {
  Real theta;
  bool tilted_wall; ///< false: floor z = 0 and gravity tilted by θ
  Vec3 normal, downhill;
};

Incline make_incline(Real tan_theta, bool tilted_wall) {
  const Real th = std::atan(tan_theta), c = std::cos(th), s = std::sin(th);
  // Tilted wall: n = (−sin θ, 0, cos θ) under g = −g ẑ, downhill −(cos θ, 0, sin θ).
  if (tilted_wall) return {th, true, {-s, 0, c}, {-c, 0, -s}};
  return {th, false, {0, 0, 1}, {1, 0, 0}}; // g = g (sin θ, 0, −cos θ)
}

/// The dilated cube's exact mass (core, face slabs, edge quarter-cylinders, corner ball pieces),
/// needed before add_body to place the block; checked against the engine's.
Real block_mass() {
  const Real a = kEdge, r = kRadius, pi = std::numbers::pi_v<Real>;
  return granite().density * (a * a * a + 6 * a * a * r + 3 * pi * a * r * r + 4 * pi * r * r * r / 3);
}

/// The static overlap of the block face-down under the normal load m g cos θ (uniform over the
/// face: F = k_H √R_c δ^{3/2} with the patch's R_c = max(2r, √(A/π)), A = edge²).
Real static_overlap(Real cos_theta) {
  const Real r_c = std::max(2 * kRadius, kEdge / std::sqrt(std::numbers::pi_v<Real>));
  const Real k = laws::hertz_modulus(granite().shear_modulus, granite().poisson) * std::sqrt(r_c);
  return std::pow(block_mass() * kG * cos_theta / k, Real(2) / 3);
}

/// The block placed face-down at its static overlap.
void build(sim::World &w, const Incline &in) {
  w.add_material(granite(kMu, 0.3));
  w.add_shape(cube(kEdge, kRadius));
  const Real c = std::cos(in.theta), s = std::sin(in.theta);
  const Vec3 g = in.tilted_wall ? Vec3{0, 0, -kG} : Vec3{kG * s, 0, -kG * c};
  const Quat q = in.tilted_wall ? quat_from_axis_angle({0, 1, 0}, -in.theta) : Quat::identity();
  w.add_wall({"incline", {{0, 0, 0}, in.normal, 0}, {0, 0, 0}, 0});
  w.set_options(options(kDt, 1e-3, g, {{-2, -2, -2}, {2, 2, 2}, {}}));
  w.add_body({0, 0, 1, (kEdge / 2 + kRadius - static_overlap(c)) * in.normal, q});
  w.start();
  EXPECT_NEAR(w.store().mass[0], block_mass(), 1e-9 * block_mass());
}

Real along(const sim::World &w, const Incline &in) { return dot(w.store().x[0], in.downhill); }

/// Least-squares slope of y(t).
Real fit_slope(const std::vector<Real> &t, const std::vector<Real> &y) {
  const auto n = static_cast<Real>(t.size());
  Real st = 0, sy = 0, stt = 0, sty = 0;
  for (size_t k = 0; k < t.size(); ++k) st += t[k], sy += y[k], stt += t[k] * t[k], sty += t[k] * y[k];
  return (n * sty - st * sy) / (n * stt - st * st);
}

void check_holds(bool tilted_wall) {
  const Incline in = make_incline(0.8 * kMu, tilted_wall);
  sim::World w;
  build(w, in);
  constexpr int kSettle = 10000, kSteps = 100000, kWindow = 10000;
  Real s0 = 0, max_dev = 0, first_mean = 0, last_mean = 0;
  for (int step = 1; step <= kSteps; ++step) {
    w.step();
    ASSERT_EQ(w.contacts(), 1) << "step " << step; // one face–face contact throughout
    const Real s = along(w, in);
    if (step == kSettle) s0 = s;
    if (step > kSettle) max_dev = std::max(max_dev, std::abs(s - s0));
    if (step > kSettle && step <= kSettle + kWindow) first_mean += s / kWindow;
    if (step > kSteps - kWindow) last_mean += s / kWindow;
  }
  ::testing::Test::RecordProperty("max_displacement_after_settling_m", fmt::format("{:.4g}", max_dev));
  ::testing::Test::RecordProperty("mean_drift_m", fmt::format("{:.4g}", last_mean - first_mean));
  EXPECT_LT(max_dev, 1e-3 * kRadius);
  EXPECT_NEAR(last_mean, first_mean, 1e-12);
}

void check_slides(bool tilted_wall) {
  const Incline in = make_incline(1.5 * kMu, tilted_wall);
  sim::World w;
  build(w, in);
  std::vector<Real> t, v;
  while (w.time() < 0.06) {
    w.step();
    ASSERT_EQ(w.contacts(), 1) << "t = " << w.time();
    if (w.time() >= 0.01) t.push_back(w.time()), v.push_back(dot(w.store().v[0], in.downhill));
  }
  const Real measured = fit_slope(t, v), theory = kG * (std::sin(in.theta) - kMu * std::cos(in.theta));
  ::testing::Test::RecordProperty("acceleration", fmt::format("{:.8g} (theory {:.8g})", measured, theory));
  EXPECT_NEAR(measured, theory, 0.01 * theory);
  EXPECT_LT(norm(w.store().omega[0]), 1e-3); // slides, does not tumble
}

/// The block on a fixed block of the same size instead, edges over edges, under tilted gravity:
/// the overlap polygon's corners are corners of both faces, so which features describe each one
/// changes from step to step with the rounding of the block's small motions.
void build_on_block(sim::World &w, const Incline &in) {
  w.add_material(granite(kMu, 0.3));
  w.add_shape(cube(kEdge, kRadius));
  const Real c = std::cos(in.theta), s = std::sin(in.theta);
  w.set_options(options(kDt, 1e-3, {kG * s, 0, -kG * c}, {{-2, -2, -2}, {2, 2, 2}, {}}));
  sim::BodyInit base{0, 0, 1, {0, 0, 0}};
  base.motion = integration::Motion::Fixed;
  w.add_body(base);
  w.add_body({0, 0, 1, {0, 0, kEdge + 2 * kRadius - static_overlap(c)}});
  w.start();
}

void check_holds_on_block() {
  const Incline in = make_incline(0.8 * kMu, false);
  sim::World w;
  build_on_block(w, in);
  constexpr int kSettle = 10000, kSteps = 100000;
  Real s0 = 0, max_dev = 0;
  for (int step = 1; step <= kSteps; ++step) {
    w.step();
    ASSERT_EQ(w.contacts(), 1) << "step " << step;
    const Real s = w.store().x[1].x;
    if (step == kSettle) s0 = s;
    if (step > kSettle) max_dev = std::max(max_dev, std::abs(s - s0));
  }
  ::testing::Test::RecordProperty("max_displacement_after_settling_m", fmt::format("{:.4g}", max_dev));
  EXPECT_LT(max_dev, 1e-3 * kRadius);
}

void check_slides_on_block() {
  const Incline in = make_incline(1.5 * kMu, false);
  sim::World w;
  build_on_block(w, in);
  std::vector<Real> t, v;
  while (w.time() < 0.03) { // 0.5 mm of slip at most: the faces stay overlapping
    w.step();
    ASSERT_EQ(w.contacts(), 1) << "t = " << w.time();
    if (w.time() >= 0.01) t.push_back(w.time()), v.push_back(w.store().v[1].x);
  }
  const Real measured = fit_slope(t, v), theory = kG * (std::sin(in.theta) - kMu * std::cos(in.theta));
  ::testing::Test::RecordProperty("acceleration", fmt::format("{:.8g} (theory {:.8g})", measured, theory));
  EXPECT_NEAR(measured, theory, 0.01 * theory);
}

} // namespace

TEST(InclineVerification, BlockHoldsBelowFrictionAngleTiltedGravity) { check_holds(false); }
TEST(InclineVerification, BlockHoldsBelowFrictionAngleTiltedWall) { check_holds(true); }
TEST(InclineVerification, BlockSlidesAboveFrictionAngleTiltedGravity) { check_slides(false); }
TEST(InclineVerification, BlockSlidesAboveFrictionAngleTiltedWall) { check_slides(true); }
TEST(InclineVerification, BlockHoldsBelowFrictionAngleOnAnEqualBlock) { check_holds_on_block(); }
TEST(InclineVerification, BlockSlidesAboveFrictionAngleOnAnEqualBlock) { check_slides_on_block(); }
