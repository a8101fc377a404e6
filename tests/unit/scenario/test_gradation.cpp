// Sizes sampled from a sieve gradation: the achieved mass gradation of many particles (mass ∝ d³)
// matches the target at every sieve (statistical: 20 000 particles, the largest-stone class
// holding ~100 of them, so the sampling error of a passing fraction is ~1e-2; tolerance 0.02);
// reproducible from the seed; bad tables named.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "polydem/core/error.hpp"
#include "polydem/scenario/gradation.hpp"

using namespace polydem;
using polydem::scenario::Gradation;

namespace {

/// A ballast-like grading curve 22.4–63 mm (sizes in m).
Gradation ballast() { return {{0.0224, 0.0315, 0.040, 0.050, 0.063}, {0.0, 0.03, 0.25, 0.70, 1.0}}; }

} // namespace

TEST(Gradation, PassingIsLinearInLogSizeBetweenSieves) {
  const Gradation g = ballast();
  EXPECT_EQ(scenario::passing_at(g, 0.01), 0);
  EXPECT_EQ(scenario::passing_at(g, 0.1), 1);
  EXPECT_DOUBLE_EQ(scenario::passing_at(g, 0.040), 0.25);
  EXPECT_NEAR(scenario::passing_at(g, std::sqrt(0.040 * 0.050)), 0.475, 1e-12);
}

TEST(Gradation, SampledSizesReproduceTheMassGradation) {
  const Gradation g = ballast();
  const std::vector<Real> d = scenario::sample_sizes(g, 20000, 7);
  std::vector<Real> mass;
  for (const Real x : d) {
    EXPECT_GE(x, g.sieve.front());
    EXPECT_LE(x, g.sieve.back());
    mass.push_back(2600 * x * x * x);
  }
  const std::vector<Real> got = scenario::achieved_passing(g, d, mass);
  for (size_t k = 0; k < g.sieve.size(); ++k) EXPECT_NEAR(got[k], g.passing[k], 0.02) << "sieve " << g.sieve[k];
}

TEST(Gradation, SizesAreReproducibleAndPrefixStable) {
  const Gradation g = ballast();
  const std::vector<Real> a = scenario::sample_sizes(g, 100, 3), b = scenario::sample_sizes(g, 50, 3),
                          c = scenario::sample_sizes(g, 100, 4);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(a[i], b[i]);
  EXPECT_NE(a, c);
}

TEST(Gradation, BadTablesAreNamed) {
  const auto message = [](const Gradation &g) {
    try {
      scenario::validate(g);
    } catch (const Error &e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({{0.02}, {1.0}}).find("at least 2 sieves"), std::string::npos);
  EXPECT_NE(message({{0.04, 0.03}, {0, 1}}).find("sieve sizes must increase"), std::string::npos);
  EXPECT_NE(message({{0.02, 0.03, 0.04}, {0, 0.6, 0.5}}).find("must rise"), std::string::npos);
  EXPECT_NE(message({{0.02, 0.04}, {0.1, 1}}).find("the first sieve must pass 0"), std::string::npos);
  EXPECT_NE(message({{-0.02, 0.04}, {0, 1}}).find("must be > 0"), std::string::npos);
}
