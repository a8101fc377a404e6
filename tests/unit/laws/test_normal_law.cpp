// Hertz normal law and restitution damping against closed forms: the classical Hertz law, the
// undamped impact's maximum overlap and duration, and the measured restitution of dimensional
// impacts at several speeds.

#include <gtest/gtest.h>

#include <cmath>

#include "polydem/core/error.hpp"
#include "polydem/laws/damping.hpp"
#include "polydem/laws/normal.hpp"

using namespace polydem;
using namespace polydem::laws;

namespace {

constexpr Real kG = 20e9, kNu = 0.3, kRho = 2600, kR = 0.02; // ballast rock, a 40 mm sphere

TEST(HertzLaw, MatchesTheClassicalLawForEqualSpheres) {
  const Real e_modulus = 2 * kG * (1 + kNu), e_star = e_modulus / (2 * (1 - kNu * kNu)), r_star = kR / 2;
  for (const Real delta : {1e-7, 1e-5, 1e-4}) {
    const Real classical = 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(delta, 1.5);
    EXPECT_NEAR(hertz_force(hertz_modulus(kG, kNu), kR, delta), classical, 1e-12 * classical);
  }
  EXPECT_EQ(hertz_force(hertz_modulus(kG, kNu), kR, -1e-6), 0);
  const Real k = hertz_modulus(kG, kNu), d = 3e-5, h = 1e-9;
  EXPECT_NEAR(hertz_stiffness(k, kR, d), (hertz_force(k, kR, d + h) - hertz_force(k, kR, d - h)) / (2 * h),
              1e-6 * hertz_stiffness(k, kR, d));
}

struct Impact {
  Real restitution, max_overlap, duration;
};

/// Head-on impact of two equal spheres at relative speed v0 (RK4 on the dimensional equation).
Impact simulate(Real beta, Real v0) {
  const Real mass = kRho * 4.0 / 3.0 * M_PI * kR * kR * kR, m_eff = mass / 2, k = hertz_modulus(kG, kNu);
  const Real t_scale = std::pow(m_eff * m_eff / (k * k * kR * v0), 0.2);
  const Real dt = t_scale / 20000;
  Real x = 0, v = v0, t = 0, x_max = 0;
  const auto acc = [&](Real xx, Real vv) { return -damped_hertz_force(k, kR, beta, m_eff, xx, vv) / m_eff; };
  for (int step = 0; step < 10000000; ++step) {
    const Real k1x = v, k1v = acc(x, v);
    const Real k2x = v + 0.5 * dt * k1v, k2v = acc(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v);
    const Real k3x = v + 0.5 * dt * k2v, k3v = acc(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v);
    const Real k4x = v + dt * k3v, k4v = acc(x + dt * k3x, v + dt * k3v);
    x += dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    t += dt;
    x_max = std::max(x_max, x);
    if (x <= 0 || (v < 0 && damped_hertz_force(k, kR, beta, m_eff, x, v) == 0)) break;
  }
  return {-v / v0, x_max, t};
}

TEST(HertzLaw, UndampedImpactMatchesHertzTheory) {
  const Real mass = kRho * 4.0 / 3.0 * M_PI * kR * kR * kR, m_eff = mass / 2, k = hertz_modulus(kG, kNu);
  for (const Real v0 : {0.05, 0.5, 2.0}) {
    const Impact got = simulate(0, v0);
    const Real k_eff = k * std::sqrt(kR);
    const Real delta_max = std::pow(5 * m_eff * v0 * v0 / (4 * k_eff), 0.4);
    // Duration 2 δ_max/v0 ∫₀¹ du / √(1 − u^{5/2}), the integral = (2/5) B(2/5, 1/2).
    const Real integral = 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
    EXPECT_NEAR(got.max_overlap, delta_max, 1e-6 * delta_max) << v0;
    EXPECT_NEAR(got.duration, 2 * delta_max / v0 * integral, 2e-4 * got.duration) << v0;
    EXPECT_NEAR(got.restitution, 1.0, 1e-6) << v0;
  }
}

TEST(RestitutionDamping, MeasuredRestitutionEqualsTheTargetAtEverySpeed) {
  for (const Real e : {0.05, 0.2, 0.5, 0.8, 0.95}) {
    const Real beta = restitution_damping(e);
    EXPECT_NEAR(impact_restitution(beta), e, 1e-9) << e;
    for (const Real v0 : {0.01, 0.3, 3.0}) EXPECT_NEAR(simulate(beta, v0).restitution, e, 1e-4) << e << " " << v0;
  }
}

TEST(RestitutionDamping, AskedAgainOrInTurnGivesTheSameBits) {
  // The last answer is kept: the same e again, and e's in turn, give what a first call gave.
  const Real b5 = restitution_damping(0.5), b3 = restitution_damping(0.3);
  EXPECT_NE(b5, b3);
  EXPECT_EQ(restitution_damping(0.3), b3);
  EXPECT_EQ(restitution_damping(0.5), b5);
  EXPECT_EQ(restitution_damping(0.5), b5);
  EXPECT_NEAR(impact_restitution(b5), 0.5, 1e-9);
}

TEST(RestitutionDamping, RestitutionFallsWithDampingAndNeverPulls) {
  Real previous = impact_restitution(0);
  EXPECT_NEAR(previous, 1.0, 1e-9);
  for (const Real beta : {0.1, 0.5, 1.0, 2.0, 5.0}) {
    const Real e = impact_restitution(beta);
    EXPECT_LT(e, previous);
    previous = e;
  }
  const Real k = hertz_modulus(kG, kNu);
  EXPECT_EQ(damped_hertz_force(k, kR, 1.0, 1.0, 1e-6, -1e3), 0); // fast separation: no tension
  EXPECT_EQ(restitution_damping(1.0), 0);
  EXPECT_THROW(restitution_damping(0.0), Error);
  EXPECT_THROW(restitution_damping(1.2), Error);
}

} // namespace
