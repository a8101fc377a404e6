// Tangential law: Mindlin's stiffness ratio, the rotation into the tangent plane, the incremental
// (not total-displacement) update, and the Coulomb threshold.

#include <gtest/gtest.h>

#include <cmath>

#include "polydem/laws/normal.hpp"
#include "polydem/laws/tangential.hpp"

using namespace polydem;
using namespace polydem::laws;

namespace {

constexpr Real kG = 20e9, kNu = 0.3, kR = 0.02;

TEST(TangentialLaw, MindlinStiffnessRatioHoldsAtEveryOverlap) {
  const Real k = hertz_modulus(kG, kNu);
  for (const Real delta : {1e-7, 1e-6, 1e-5, 1e-4}) {
    const Real kt = mindlin_stiffness(kG, kNu, hertz_force(k, kR, delta), kR);
    EXPECT_NEAR(kt / hertz_stiffness(k, kR, delta), 2 * (1 - kNu) / (2 - kNu), 1e-12) << delta;
  }
  EXPECT_EQ(mindlin_stiffness(kG, kNu, 0, kR), 0);
}

TEST(TangentialLaw, StoredForceTurnsIntoTheNewTangentPlaneKeepingItsMagnitude) {
  const Vec3 f{3, 0, 0}, n = normalized(Vec3{0.1, 0, 1});
  const auto r = update_tangential(f, n, {0, 0, 0}, 1e6, 1e-6, 0.5, 100);
  EXPECT_NEAR(norm(r.force), 3, 1e-12);
  EXPECT_NEAR(dot(r.force, n), 0, 1e-12);
  EXPECT_GT(r.force.x, 0);
  EXPECT_FALSE(r.sliding);
}

TEST(TangentialLaw, StickingForceGrowsLinearlyWithTheSlidingDistance) {
  const Vec3 n{0, 0, 1}, v{0.01, 0, 0.5}; // the normal part of v is ignored
  Vec3 f{0, 0, 0};
  const Real kt = 2e6, dt = 1e-6;
  for (int step = 0; step < 100; ++step) f = update_tangential(f, n, v, kt, dt, 0.5, 1e3).force;
  EXPECT_NEAR(f.x, -kt * 0.01 * 100 * dt, 1e-12);
  EXPECT_EQ(f.z, 0);
}

TEST(TangentialLaw, CoulombThresholdCapsTheForceAndKeepsItsDirection) {
  const Vec3 n{0, 0, 1}, v{0.3, -0.4, 0};
  const Real fn = 200, mu = 0.5, kt = 1e7, dt = 1e-5;
  Vec3 f{0, 0, 0};
  bool slid = false;
  for (int step = 0; step < 1000; ++step) {
    const auto r = update_tangential(f, n, v, kt, dt, mu, fn);
    f = r.force;
    slid = slid || r.sliding;
    EXPECT_LE(norm(f), mu * fn * (1 + 1e-12));
  }
  EXPECT_TRUE(slid);
  EXPECT_NEAR(norm(f), mu * fn, 1e-9);
  EXPECT_NEAR(f.x / norm(f), -0.6, 1e-12); // opposes the sliding velocity
  EXPECT_NEAR(f.y / norm(f), 0.8, 1e-12);
  // Below the threshold it sticks: one small step from zero is not capped.
  EXPECT_FALSE(update_tangential({0, 0, 0}, n, v, kt, 1e-9, mu, fn).sliding);
}

} // namespace
