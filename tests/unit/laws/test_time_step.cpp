// Critical time steps against hand values for the seed's ballast (ρ 2600, G 20 GPa, ν 0.3).

#include <gtest/gtest.h>

#include <cmath>

#include "polydem/laws/normal.hpp"
#include "polydem/laws/time_step.hpp"

using namespace polydem;
using namespace polydem::laws;

namespace {

TEST(TimeStep, RayleighStepOfBallast) {
  // π · 0.01 m · √(2600 / 20e9) / (0.1631·0.3 + 0.8766) = 1.22386e-5 s for a 20 mm stone.
  const Real dt = rayleigh_time_step(0.01, 2600, 20e9, 0.3);
  EXPECT_NEAR(dt, M_PI * 0.01 * std::sqrt(1.3e-7) / 0.92553, 1e-18);
  EXPECT_NEAR(dt, 1.22386e-5, 1e-10);
  // Scales with the radius and as √(ρ/G).
  EXPECT_NEAR(rayleigh_time_step(0.02, 2600, 20e9, 0.3), 2 * dt, 1e-18);
  EXPECT_NEAR(rayleigh_time_step(0.01, 4 * 2600, 20e9, 0.3), 2 * dt, 1e-18);
}

TEST(TimeStep, HertzPeriodMatchesTheLinearisedOscillator) {
  const Real k = hertz_modulus(20e9, 0.3), m = 0.05, rc = 0.01, delta = 1e-5;
  const Real stiffness = hertz_stiffness(k, rc, delta);
  EXPECT_NEAR(hertz_oscillation_period(m, k, rc, delta), 2 * M_PI * std::sqrt(m / stiffness), 1e-15);
  EXPECT_GT(hertz_oscillation_period(m, k, rc, 1e-6), hertz_oscillation_period(m, k, rc, 1e-5)); // stiffer deeper
}

} // namespace
