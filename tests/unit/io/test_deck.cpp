// Strict deck reading: values, defaults, overrides; every kind of bad input gets file:line:col,
// the dotted key and what was expected.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "polydem/core/error.hpp"
#include "polydem/io/deck.hpp"

using namespace polydem;
using namespace polydem::io;

namespace {

class DeckTest : public ::testing::Test {
protected:
  std::string write(const std::string &text) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("polydem_deck_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                       ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".toml");
    std::ofstream(path) << text;
    files_.push_back(path);
    return path.string();
  }
  void TearDown() override {
    for (const auto &f : files_) std::filesystem::remove(f);
  }
  /// The message of the Error thrown by f, or "" if none.
  template <class F> static std::string error_of(F f) {
    try {
      f();
    } catch (const Error &e) {
      return e.what();
    }
    return "";
  }
  std::vector<std::filesystem::path> files_;
};

constexpr const char *kDeck = R"(dt = 1e-6
steps = 100
[material.ballast]
density = 2600
G = 20e9
name = "granite"
[gravity]
vector = [0, 0, -9.81]
)";

TEST_F(DeckTest, ReadsValuesDefaultsAndNestedTables) {
  Deck deck(write(kDeck));
  DeckTable root = deck.root();
  EXPECT_EQ(root.real("dt", positive("s")), 1e-6);
  EXPECT_EQ(root.integer("steps", 1, 1000000), 100);
  EXPECT_EQ(root.real_or("end_time", 2.5, positive("s")), 2.5);
  DeckTable materials = root.table("material");
  ASSERT_EQ(materials.table_keys(), std::vector<std::string>{"ballast"});
  DeckTable ballast = materials.table("ballast");
  EXPECT_EQ(ballast.real("density", positive("kg/m^3")), 2600); // an integer is a number
  EXPECT_EQ(ballast.real("G", positive("Pa")), 20e9);
  EXPECT_EQ(ballast.string("name"), "granite");
  ballast.finish();
  materials.finish();
  EXPECT_EQ(root.table("gravity").vec3("vector").z, -9.81);
  root.finish();
}

TEST_F(DeckTest, ErrorsNameFileLineKeyAndExpectation) {
  const std::string file = write(kDeck);
  Deck deck(file);
  DeckTable ballast = deck.root().table("material").table("ballast");
  const std::string high = error_of([&] { ballast.real("G", Range{0, 1e9, true, false, "Pa"}); });
  EXPECT_NE(high.find(file + ":5:5: material.ballast.G: expected a number in (0, 1e+09] (Pa), got 2e+10"),
            std::string::npos)
      << high;
  const std::string type = error_of([&] { ballast.real("name", positive()); });
  EXPECT_NE(type.find("expected a number > 0, got a string"), std::string::npos) << type;
  const std::string range = error_of([&] { ballast.real("density", Range{0, 1000, false, false, "kg/m^3"}); });
  EXPECT_NE(range.find("expected a number in [0, 1000] (kg/m^3), got 2600"), std::string::npos) << range;
  const std::string missing = error_of([&] { ballast.real("nu", Range{-1, 0.5, true, true, ""}); });
  EXPECT_NE(missing.find("material.ballast.nu: missing key"), std::string::npos) << missing;
  const std::string choice = error_of([&] { ballast.string("name", {"basalt", "limestone"}); });
  EXPECT_NE(choice.find("one of \"basalt\", \"limestone\", got \"granite\""), std::string::npos) << choice;
}

TEST_F(DeckTest, UnknownKeysAreRejectedWithTheValidOnes) {
  const std::string file = write(kDeck);
  Deck deck(file);
  DeckTable ballast = deck.root().table("material").table("ballast");
  ballast.real("density", positive());
  ballast.real("G", positive());
  const std::string msg = error_of([&] { ballast.finish(); });
  EXPECT_NE(msg.find(file + ":6:1: material.ballast.name: unknown key; valid keys here: G, density"), std::string::npos)
      << msg;
}

TEST_F(DeckTest, SyntaxErrorsAndOverrides) {
  const std::string bad = write("dt = 1e-6\nsteps = = 3\n");
  const std::string msg = error_of([&] { Deck d(bad); });
  EXPECT_NE(msg.find(bad + ":2:"), std::string::npos) << msg;
  const std::string file = write(kDeck);
  Deck deck(file, {"material.ballast.G=30e9", "steps=7"});
  EXPECT_EQ(deck.root().table("material").table("ballast").real("G", positive()), 30e9);
  EXPECT_EQ(deck.root().integer("steps", 1, 100), 7);
  EXPECT_NE(error_of([&] { Deck d(file, {"steps.x=1"}); }).find("'steps' in " + file + " is not a table"),
            std::string::npos);
  EXPECT_NE(error_of([&] { Deck d(file, {"material.ballast=1"}); }).find("is a table"), std::string::npos);
  EXPECT_NE(error_of([&] { Deck d(file, {"material.=1"}); }).find("expected a key after the last dot"),
            std::string::npos);
  EXPECT_NE(error_of([&] { Deck d(file, {"steps"}); }).find("expected key=value"), std::string::npos);
  EXPECT_NE(error_of([&] { Deck d(file, {"steps=[1,"}); }).find("not valid TOML"), std::string::npos);
  EXPECT_NE(error_of([&] { Deck d("/nonexistent/deck.toml"); }).find("/nonexistent/deck.toml"), std::string::npos);
}

TEST_F(DeckTest, OverridesAddKeysAndTablesTheDeckLeavesToTheirDefaults) {
  const std::string file = write(kDeck);
  Deck deck(file, {"material.ballast.poisson=0.25", "parallel.rebalance_every=100", "end_time=2.0"});
  DeckTable root = deck.root();
  EXPECT_EQ(root.real_or("end_time", 1.0, positive("s")), 2.0);
  EXPECT_EQ(root.table("parallel").integer_or("rebalance_every", 1000, 1, 1000000), 100);
  DeckTable ballast = root.table("material").table("ballast");
  EXPECT_EQ(ballast.real_or("poisson", 0.3, positive()), 0.25);
  // A misspelt key is added too, and the table's check names the --set that brought it.
  Deck typo(file, {"material.ballast.densty=2700"});
  DeckTable b = typo.root().table("material").table("ballast");
  for (const char *k : {"density", "G"}) b.real(k, positive());
  b.string("name", {"granite"});
  const std::string msg = error_of([&] { b.finish(); });
  EXPECT_NE(msg.find("--set material.ballast.densty=2700: material.ballast.densty: unknown key; valid keys here: G, "
                     "density, name"),
            std::string::npos)
      << msg;
  // A key missing from a table only a --set made names that.
  Deck made(file, {"extra.x=1"});
  DeckTable extra = made.root().table("extra");
  EXPECT_NE(
      error_of([&] { extra.real("y", positive()); }).find(file + " (a table only a --set names): extra.y: missing key"),
      std::string::npos);
  // The resolved text holds the added keys and reads back to itself.
  const std::string text = deck.resolved();
  EXPECT_NE(text.find("[parallel]\nrebalance_every = 100"), std::string::npos) << text;
  EXPECT_EQ(Deck(DeckText{"ckpt.h5 (deck)", text}).resolved(), text);
}

} // namespace

// The resolved deck keeps the deck's order of tables (their ids follow it), so a checkpoint's
// deck text read back gives the same set-up; reading it again gives the same text.
TEST_F(DeckTest, ResolvedTextKeepsTheTableOrderAndReadsBackTheSame) {
  const std::string path = write("[shapes.zeta]\nkind = 1\n[shapes.alpha]\nkind = 2\n[[walls]]\nn = 1\n"
                                 "[materials.m2]\nx = 1\n[materials.m1]\nx = 2.5\n");
  Deck deck(path, {"materials.m1.x=3.25"});
  const std::string text = deck.resolved();
  EXPECT_LT(text.find("[shapes.zeta]"), text.find("[shapes.alpha]")) << text;
  EXPECT_LT(text.find("[[walls]]"), text.find("[materials.m2]")) << text;
  EXPECT_LT(text.find("[materials.m2]"), text.find("[materials.m1]")) << text;
  EXPECT_NE(text.find("x = 3.25"), std::string::npos) << text;
  Deck again(DeckText{"ckpt.h5 (deck)", text});
  EXPECT_EQ(again.resolved(), text);
  DeckTable shapes = again.root().table("shapes");
  EXPECT_EQ(shapes.table_keys(), (std::vector<std::string>{"zeta", "alpha"}));
  EXPECT_NE(error_of([] {
              Deck bad(DeckText{"ckpt.h5 (deck)", "[a\n"});
            }).find("ckpt.h5 (deck):1:"),
            std::string::npos);
}
