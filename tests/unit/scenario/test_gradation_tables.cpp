// The shipped ballast gradation tables: each is a valid gradation; its shipped curve is the
// midpoint of the published band at every sieve except the first, where the documented end
// adjustment sets it to 0 (still inside the band); names are unique and looked up exactly; an
// unknown name is refused with the list of shipped names; sampling 20 000 sizes reproduces each
// table within 0.03 at every sieve.

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "polydem/core/error.hpp"
#include "polydem/scenario/gradation.hpp"
#include "polydem/scenario/gradation_tables.hpp"

using namespace polydem;
using polydem::scenario::NamedGradation;

TEST(GradationTables, EveryTableIsValidWithOneBandPerSieve) {
  ASSERT_FALSE(scenario::standard_gradations().empty());
  for (const NamedGradation &g : scenario::standard_gradations()) {
    SCOPED_TRACE(std::string(g.name));
    EXPECT_NO_THROW(scenario::validate(g.table));
    EXPECT_EQ(g.lower.size(), g.table.sieve.size());
    EXPECT_EQ(g.upper.size(), g.table.sieve.size());
    EXPECT_FALSE(g.title.empty());
    EXPECT_FALSE(g.source.empty());
    // Sieves in metres: ballast sizes lie between 10 mm and 100 mm.
    EXPECT_GT(g.table.sieve.front(), 0.010);
    EXPECT_LT(g.table.sieve.back(), 0.100);
  }
}

TEST(GradationTables, ShippedCurveIsTheMidBandInsideThePublishedBand) {
  for (const NamedGradation &g : scenario::standard_gradations()) {
    SCOPED_TRACE(std::string(g.name));
    for (size_t k = 0; k < g.table.sieve.size(); ++k) {
      SCOPED_TRACE(k);
      EXPECT_LE(g.lower[k], g.upper[k]);
      EXPECT_GE(g.table.passing[k], g.lower[k]);
      EXPECT_LE(g.table.passing[k], g.upper[k]);
      if (k == 0) {
        // The documented end adjustment: 0 at the first sieve, allowed by the band.
        EXPECT_EQ(g.table.passing[k], 0);
        EXPECT_EQ(g.lower[k], 0);
      } else {
        EXPECT_NEAR(g.table.passing[k], (g.lower[k] + g.upper[k]) / 2, 1e-12);
      }
    }
    EXPECT_EQ(g.table.passing.back(), 1);
    EXPECT_EQ(g.lower.back(), 1);
  }
}

TEST(GradationTables, BandCurvesAreThePublishedLimitsCoarseBelowMidBelowFine) {
  for (const NamedGradation &g : scenario::standard_gradations()) {
    SCOPED_TRACE(std::string(g.name));
    const scenario::Gradation mid = scenario::band_curve(g, scenario::Band::Mid),
                              coarse = scenario::band_curve(g, scenario::Band::Coarse),
                              fine = scenario::band_curve(g, scenario::Band::Fine);
    EXPECT_EQ(mid.passing, g.table.passing);
    for (const scenario::Gradation *c : {&mid, &coarse, &fine}) {
      EXPECT_EQ(c->sieve, g.table.sieve);
      EXPECT_NO_THROW(scenario::validate(*c));
    }
    EXPECT_EQ(coarse.passing, g.lower); // the lower limit of passing: the coarsest curve allowed
    EXPECT_EQ(fine.passing.front(), 0); // the fine limit with the mid-band's end adjustment
    for (size_t k = 1; k < g.table.sieve.size(); ++k) {
      SCOPED_TRACE(k);
      EXPECT_EQ(fine.passing[k], g.upper[k]);
      EXPECT_LE(coarse.passing[k], mid.passing[k]);
      EXPECT_LE(mid.passing[k], fine.passing[k]);
    }
  }
  // The special grade's band is wide: its limits differ from the mid-band curve inside.
  const NamedGradation &special = scenario::standard_gradation("TBT2140-special");
  EXPECT_LT(scenario::band_curve(special, scenario::Band::Coarse).passing[2], special.table.passing[2]);
  EXPECT_GT(scenario::band_curve(special, scenario::Band::Fine).passing[2], special.table.passing[2]);
}

TEST(GradationTables, BandNamesAreMidCoarseFine) {
  EXPECT_EQ(scenario::band_from_string("mid"), scenario::Band::Mid);
  EXPECT_EQ(scenario::band_from_string("coarse"), scenario::Band::Coarse);
  EXPECT_EQ(scenario::band_from_string("fine"), scenario::Band::Fine);
  try {
    scenario::band_from_string("medium");
    ADD_FAILURE() << "no throw";
  } catch (const Error &e) {
    EXPECT_NE(std::string(e.what()).find("\"medium\": expected mid, coarse or fine"), std::string::npos) << e.what();
  }
}

TEST(GradationTables, NamesAreUniqueAndLookedUpExactly) {
  std::set<std::string> names;
  for (const NamedGradation &g : scenario::standard_gradations()) {
    EXPECT_TRUE(names.insert(std::string(g.name)).second) << "duplicate " << g.name;
    EXPECT_EQ(&scenario::standard_gradation(g.name), &g);
  }
  for (const char *expected : {"EN13450-31.5/63-A", "TBT2140-special", "TBT2140-first", "TBT2140-first-existing"})
    EXPECT_EQ(names.count(expected), 1u) << expected;
}

TEST(GradationTables, KnownBandValues) {
  // Spot checks against the band as quoted in the sources (see gradation_tables.cpp).
  const NamedGradation &s = scenario::standard_gradation("TBT2140-special");
  ASSERT_EQ(s.table.sieve.size(), 5u);
  EXPECT_DOUBLE_EQ(s.table.sieve[2], 0.040);
  EXPECT_DOUBLE_EQ(s.lower[2], 0.30);
  EXPECT_DOUBLE_EQ(s.upper[2], 0.65);
  EXPECT_DOUBLE_EQ(s.table.passing[2], 0.475);
  const NamedGradation &f = scenario::standard_gradation("TBT2140-first");
  ASSERT_EQ(f.table.sieve.size(), 6u);
  EXPECT_DOUBLE_EQ(f.table.sieve.front(), 0.016);
  EXPECT_DOUBLE_EQ(f.table.passing[4], 0.945);
}

TEST(GradationTables, UnknownNameIsRefusedWithTheShippedNames) {
  std::string what;
  try {
    scenario::standard_gradation("EN13450");
  } catch (const Error &e) {
    what = e.what();
  }
  ASSERT_FALSE(what.empty()) << "expected polydem::Error";
  EXPECT_NE(what.find("no gradation \"EN13450\""), std::string::npos) << what;
  for (const NamedGradation &g : scenario::standard_gradations())
    EXPECT_NE(what.find(std::string(g.name)), std::string::npos) << what;
  // Lookup is exact: case and spacing matter.
  EXPECT_THROW(scenario::standard_gradation("tbt2140-special"), Error);
  EXPECT_THROW(scenario::standard_gradation(""), Error);
}

TEST(GradationTables, SampledSizesReproduceEachTable) {
  for (const NamedGradation &g : scenario::standard_gradations()) {
    SCOPED_TRACE(std::string(g.name));
    const std::vector<Real> d = scenario::sample_sizes(g.table, 20000, 11);
    std::vector<Real> mass;
    for (const Real x : d) mass.push_back(2600 * x * x * x);
    const std::vector<Real> got = scenario::achieved_passing(g.table, d, mass);
    for (size_t k = 0; k < g.table.sieve.size(); ++k)
      EXPECT_NEAR(got[k], g.table.passing[k], 0.03) << "sieve " << g.table.sieve[k] << " m";
  }
}
