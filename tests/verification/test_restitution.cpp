// The coefficient of restitution of normal impacts against its input (laws/damping.hpp). The
// damped Hertz law F = max(0, K δ^{3/2} + β √(m K) δ^{1/4} δ̇) is, in the variables δ = δ* x,
// t = (δ*/v₀) s with δ* = (m v₀²/K)^{2/5}, the impact x'' = −max(0, x^{3/2} + β x^{1/4} x'),
// x(0) = 0, x'(0) = 1, free of v₀, m and K. So β(e) gives
//   e_measured = (relative normal speed after) / (relative normal speed before) = e
// at every impact speed, for a sphere on a wall (m = M, R_c = 2R) and two spheres (m = M/2,
// R_c = R). Checked for e = 0.1, 0.2, …, 1.0 at v₀ = 0.2 and 2 m/s (a factor 10 in speed, so a
// factor 10^{1/5} in contact time and 10^{4/5} in overlap) within 1 % of e. β(e) itself is found to
// ~3e-7 (restitution.cpp); the time step (~3000 steps per contact) leaves errors ≲ 1e-3 of e, so
// 1 % fails on any wrong mass, radius or damping exponent (each changes e by far more).

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "world_builders.hpp"

using namespace polydem;
using namespace polydem::verification;

namespace {

constexpr Real kRadius = 0.01;
constexpr Real kDt = 2e-8; // contact time 6e-5 … 1.6e-4 s at these speeds: ≥ 3000 steps per contact
constexpr std::array<Real, 2> kSpeeds{0.2, 2.0};

/// Steps until the bodies have touched and separated; returns false if they never separate.
bool run_to_separation(sim::World &w) {
  bool touched = false;
  for (int s = 0; s < 100000; ++s) {
    w.step();
    if (w.contacts() > 0)
      touched = true;
    else if (touched)
      return true;
  }
  return false;
}

/// Sphere dropped normally on the floor z = 0 at speed v0; returns the rebound speed / v0.
Real wall_restitution(Real e, Real v0) {
  sim::World w;
  w.add_material(granite(0, e));
  w.add_shape(sphere(kRadius));
  w.add_body({0, 0, 1, {0, 0, kRadius + 1e-6}, Quat::identity(), {0, 0, -v0}});
  w.add_wall({"floor", {{0, 0, 0}, {0, 0, 1}, 0}, {0, 0, 0}, 0});
  w.set_options(options(kDt, 1e-3));
  w.start();
  EXPECT_TRUE(run_to_separation(w));
  const Vec3 v = w.store().v[0];
  EXPECT_NEAR(v.x, 0, 1e-12);
  EXPECT_NEAR(v.y, 0, 1e-12);
  return v.z / v0;
}

/// Two spheres approaching head-on along x at relative speed v0; returns the separation speed / v0.
Real pair_restitution(Real e, Real v0) {
  sim::World w;
  w.add_material(granite(0, e));
  w.add_shape(sphere(kRadius));
  w.add_body({0, 0, 1, {-kRadius - 1e-6, 0, 0}, Quat::identity(), {v0 / 2, 0, 0}});
  w.add_body({0, 0, 1, {kRadius + 1e-6, 0, 0}, Quat::identity(), {-v0 / 2, 0, 0}});
  w.set_options(options(kDt, 1e-3));
  w.start();
  EXPECT_TRUE(run_to_separation(w));
  const Vec3 v0_after = w.store().v[0], v1_after = w.store().v[1];
  EXPECT_NEAR(v0_after.x + v1_after.x, 0, 1e-12 * v0); // momentum
  return (v1_after.x - v0_after.x) / v0;
}

void check_all(const char *what, Real (*measure)(Real, Real)) {
  std::string table;
  Real worst = 0;
  for (int k = 1; k <= 10; ++k) {
    const Real e = 0.1 * k;
    for (const Real v0 : kSpeeds) {
      const Real measured = measure(e, v0);
      EXPECT_NEAR(measured, e, 0.01 * e) << what << ": e = " << e << ", v0 = " << v0 << " m/s";
      worst = std::max(worst, std::abs(measured - e) / e);
      table += fmt::format("{:.1f}@{:g}:{:.6f} ", e, v0, measured);
    }
  }
  ::testing::Test::RecordProperty("measured", table);
  ::testing::Test::RecordProperty("worst_relative_error", fmt::format("{:.3g}", worst));
}

} // namespace

TEST(RestitutionVerification, SphereWallMatchesInputAtTwoSpeeds) { check_all("sphere-wall", wall_restitution); }

TEST(RestitutionVerification, SphereSphereMatchesInputAtTwoSpeeds) { check_all("sphere-sphere", pair_restitution); }

TEST(RestitutionVerification, SpeedIndependent) {
  // The same e at both speeds to far better than the 1 % each meets: the scaling is exact, only the
  // time-discretisation error (which differs between the speeds) separates them.
  for (const Real e : {0.1, 0.5, 0.9}) {
    const Real slow = wall_restitution(e, kSpeeds[0]), fast = wall_restitution(e, kSpeeds[1]);
    EXPECT_NEAR(slow, fast, 2e-3 * e) << "e = " << e;
  }
}
