// read_run_config on ballast decks: [ballast], [packing], [sleeper], [load] — the shipped decks'
// values and every rule between the tables, each error naming file:line and the key.

#include <gtest/gtest.h>

#include "run_config_fixture.hpp"

using namespace polydem;
using namespace polydem::io;
using namespace polydem::io::test;

namespace {

const Sections kBallast = {
    {"[shapes.cube]", ""},
    {"[[particles]]", ""},
    {"[time]", "dt = 1.0e-6\n"},
    {"[ballast]", "material = \"granite\"\ngradation = \"TBT2140-special\"\ncount = 100\n"},
    {"[packing]", "thickness = 0.1\n"},
    {"[sleeper]", "size = [0.1, 0.2, 0.1]\nmass = 10.0\nmaterial = \"granite\"\n"},
    {"[load]", "min = 100.0\nmax = 1000.0\nfrequency = 5.0\ncycles = 2\n"},
};

Sections with(Sections edits) {
  Sections all = kBallast;
  all.insert(all.end(), edits.begin(), edits.end());
  return all;
}

class BallastDeckTest : public RunConfigTest {};

TEST_F(BallastDeckTest, ShippedDecksRead) {
  const RunConfig full = read_run_config(std::string(POLYDEM_SOURCE_DIR) + "/run/ballast_box/ballast_box.toml");
  ASSERT_TRUE(full.ballast && full.packing && full.sleeper && full.load);
  EXPECT_EQ(full.time.dt, 6.48e-6);
  EXPECT_EQ(full.sleeper->mass, 34);
  EXPECT_EQ(full.load->min, 3e3);
  EXPECT_EQ(full.load->max, 4e4);
  EXPECT_EQ(full.load->duration, 30);
  EXPECT_EQ(full.packing->thickness, 0.37);
  EXPECT_EQ(full.materials[0].friction, 0.5);
  const RunConfig demo = read_run_config(std::string(POLYDEM_SOURCE_DIR) + "/run/ballast_box/demo.toml");
  ASSERT_TRUE(demo.load);
  EXPECT_GE(demo.load->cycles, 2);
  // The friction sweep's override reaches the ballast material.
  const RunConfig mu = read_run_config(std::string(POLYDEM_SOURCE_DIR) + "/run/ballast_box/demo.toml",
                                       {"materials.ballast.friction=0.3"});
  EXPECT_EQ(mu.materials[0].friction, 0.3);
}

TEST_F(BallastDeckTest, MinimalBallastDeckAndDefaults) {
  const RunConfig c = read_run_config(write(make_deck(kBallast)));
  ASSERT_TRUE(c.ballast);
  EXPECT_TRUE(c.particles.empty());
  EXPECT_TRUE(c.shapes.empty());
  EXPECT_EQ(c.ballast->gradation, "TBT2140-special");
  EXPECT_EQ(c.ballast->band, "mid");
  EXPECT_EQ(c.ballast->shapes, 50);
  EXPECT_EQ(c.ballast->radius_fraction, 0.05);
  EXPECT_EQ(c.ballast->radius, 0);
  EXPECT_EQ(c.ballast->stretch, (Vec3{1, 1, 1}));
  EXPECT_EQ(c.packing->stiffness_factor, 0.01);
  EXPECT_EQ(c.load->cycles, 2);
  EXPECT_EQ(c.load->ramp, 0.05);
  EXPECT_EQ(c.sleeper->radius, 0.005);
}

TEST_F(BallastDeckTest, OwnGradationTableAndAbsoluteRadius) {
  const RunConfig c = read_run_config(write(
      make_deck(with({{"[ballast]", "material = \"granite\"\nsieve = [0.02, 0.04]\npassing = [0.0, 1.0]\ncount = 10\n"
                                    "radius = 0.002\nstretch = [1.5, 1.0, 0.7]\n"}}))));
  EXPECT_TRUE(c.ballast->gradation.empty());
  EXPECT_EQ(c.ballast->sieve, (std::vector<Real>{0.02, 0.04}));
  EXPECT_EQ(c.ballast->radius, 0.002);
  EXPECT_EQ(c.ballast->stretch, (Vec3{1.5, 1.0, 0.7}));
}

struct Bad {
  const char *name;
  Sections edits;
  std::string what;
};

TEST_F(BallastDeckTest, RulesBetweenTablesAreErrorsNamingTheKey) {
  const std::vector<Bad> cases = {
      {"UnknownKey", {{"+[ballast]", "colour = 1"}}, "ballast.colour: unknown key"},
      {"BothGradations",
       {{"+[ballast]", "sieve = [0.02, 0.04]\npassing = [0.0, 1.0]"}},
       "give exactly one of gradation"},
      {"BothRadii", {{"+[ballast]", "radius = 0.002\nradius_fraction = 0.05"}}, "at most one of radius"},
      {"UnknownBand", {{"+[ballast]", "band = \"medium\""}}, "ballast.band: expected one of"},
      {"StretchNotPositive",
       {{"+[ballast]", "stretch = [1.0, 0.0, 1.0]"}},
       "ballast.stretch: expected three factors > 0"},
      {"StretchTooUneven",
       {{"+[ballast]", "stretch = [5.0, 1.0, 1.0]"}},
       "at most 4 times the smallest, got [5, 1, 1]"},
      {"StretchNotThree", {{"+[ballast]", "stretch = [1.5, 1.0]"}}, "ballast.stretch"},
      {"BandOfOwnTable",
       {{"[ballast]",
         "material = \"granite\"\nsieve = [0.02, 0.04]\npassing = [0.0, 1.0]\ncount = 10\nband = \"coarse\"\n"}},
       "ballast.band: band picks a curve of a shipped gradation's band"},
      {"NoMaterial",
       {{"[ballast]", "material = \"basalt\"\ngradation = \"x\"\ncount = 1\n"}},
       "no material \"basalt\""},
      {"SleeperWithoutLoad", {{"[load]", ""}}, "[sleeper] and [load] come together"},
      {"NoPacking", {{"[packing]", ""}}, "needs a [packing] table"},
      {"ParticlesInBallastDeck",
       {{"[shapes.cube]", "kind = \"box\"\nsize = [0.02, 0.02, 0.02]\nradius = 0.001\n"},
        {"[[particles]]", "shape = \"cube\"\nmaterial = \"granite\"\nposition = [0.1, 0.1, 0.1]\n"}},
       "remove [[particles]]"},
      {"EndWithLoad", {{"[time]", "dt = 1.0e-6\nend = 0.5\n"}}, "time.end: a [ballast] deck's run lasts"},
      {"CyclesAndDuration", {{"+[load]", "duration = 1.0"}}, "exactly one of cycles"},
      {"MaxBelowMin", {{"[load]", "min = 100.0\nmax = 50.0\nfrequency = 5.0\ncycles = 2\n"}}, "expected max > min"},
      {"BadSize", {{"[sleeper]", "size = [0.1, 0.0, 0.1]\nmass = 10.0\nmaterial = \"granite\"\n"}}, "sleeper.size"},
      {"ZeroFrequency", {{"[load]", "min = 1.0\nmax = 50.0\nfrequency = 0.0\ncycles = 2\n"}}, "load.frequency"},
      {"PackingWithoutBallast",
       {{"[ballast]", ""},
        {"[shapes.cube]", "kind = \"box\"\nsize = [0.02, 0.02, 0.02]\nradius = 0.001\n"},
        {"[[particles]]", "shape = \"cube\"\nmaterial = \"granite\"\nposition = [0.1, 0.1, 0.1]\n"}},
       "need a [ballast] table"},
  };
  for (const Bad &b : cases) {
    const std::string msg = error_of(write(make_deck(with(b.edits))));
    EXPECT_NE(msg.find(b.what), std::string::npos) << b.name << ": " << msg;
    EXPECT_NE(msg.find(".toml:"), std::string::npos) << b.name << ": " << msg;
  }
}

} // namespace
