// The ballast bed's private pieces (src/sim/ballast_bed.hpp): the round trip of stone templates
// through the packing file's form (packed_templates → io::Packing → unpack_templates), the
// deposition drag of sim::World (Options::drag), gradation_of's errors naming the deck key, and
// the packing's stiffening steps from the deposition's softened G to the deck's.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <unistd.h>

#include <fmt/format.h>

#include "ballast_bed.hpp"
#include "ballast_internal.hpp"
#include "polydem/core/keyed_random.hpp"
#include "polydem/io/packing_file.hpp"
#include "polydem/io/run_config.hpp"
#include "polydem/scenario/gradation_tables.hpp"
#include "polydem/sim/world.hpp"
#include "world_test_util.hpp"

using namespace polydem;

namespace {

using namespace polydem::test;

// ---------------------------------------------------------------------------------------------------
// unpack_templates: templates through the file's form and back

/// A stone's core vertices in the world frame: x + R(q)(scale · v).
std::vector<Vec3> world_vertices(const std::vector<Vec3> &body, const io::PackedStone &s) {
  std::vector<Vec3> out;
  for (const Vec3 &v : body) out.push_back(s.x + rotate(s.q, s.scale * v));
  return out;
}

/// The largest distance from a point of `a` to its nearest point of `b` (m).
Real one_sided_distance(const std::vector<Vec3> &a, const std::vector<Vec3> &b) {
  Real worst = 0;
  for (const Vec3 &p : a) {
    Real best = std::numeric_limits<Real>::infinity();
    for (const Vec3 &r : b) best = std::min(best, norm(p - r));
    worst = std::max(worst, best);
  }
  return worst;
}

/// ~10 Voronoi stones of 4 cm, 3 stones each with a keyed random scale in [0.5, 2), orientation
/// and position in a 0.3 m box.
struct Bed {
  std::vector<geometry::ShapeTemplate> templates;
  std::vector<io::PackedStone> stones;
};

Bed random_bed() {
  Bed b;
  b.templates = stones(10, 0.04);
  constexpr std::uint64_t seed = 31;
  Gid gid = 0;
  for (int t = 0; t < static_cast<int>(b.templates.size()); ++t)
    for (int k = 0; k < 3; ++k, ++gid) {
      const auto size = keyed_uniforms(seed, gid, Purpose::Size);
      const auto at = keyed_uniforms(seed, gid, Purpose::Position);
      b.stones.push_back({gid, t, 0.5 + 1.5 * size[0], Vec3{0.3 * at[0], 0.3 * at[1], 0.3 * at[2]},
                          random_rotation(keyed_uniforms(seed, gid, Purpose::Orientation))});
    }
  return b;
}

io::Packing packing_of(const std::vector<io::PackedTemplate> &templates, const std::vector<io::PackedStone> &stones) {
  io::Packing p;
  p.templates = templates;
  p.stones = stones;
  p.material = "ballast";
  p.box = {{0, 0, 0}, {0.3, 0.3, 0.3}, {true, true, false}};
  return p;
}

/// Every stone's rebuilt world vertices match `expected` as sets (to 1e-12 m), and every rebuilt
/// template has the radius and volume of `original` (to 1e-12 relative).
void expect_same_bed(const std::vector<geometry::ShapeTemplate> &original,
                     const std::vector<std::vector<Vec3>> &expected,
                     const std::vector<geometry::ShapeTemplate> &rebuilt, const std::vector<io::PackedStone> &stones) {
  ASSERT_EQ(rebuilt.size(), original.size());
  for (size_t t = 0; t < original.size(); ++t) {
    EXPECT_EQ(rebuilt[t].name, original[t].name);
    EXPECT_NEAR(rebuilt[t].radius, original[t].radius, 1e-12 * original[t].radius) << "template " << t;
    EXPECT_NEAR(rebuilt[t].mass.volume, original[t].mass.volume, 1e-12 * original[t].mass.volume) << "template " << t;
  }
  ASSERT_EQ(stones.size(), expected.size());
  for (size_t i = 0; i < stones.size(); ++i) {
    const std::vector<Vec3> got = world_vertices(rebuilt[stones[i].shape].core.vertices, stones[i]);
    ASSERT_EQ(got.size(), expected[i].size()) << "stone " << i;
    EXPECT_LT(one_sided_distance(got, expected[i]), 1e-12) << "stone " << i;
    EXPECT_LT(one_sided_distance(expected[i], got), 1e-12) << "stone " << i;
    const Quat &q = stones[i].q;
    EXPECT_NEAR(std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z), 1, 1e-14) << "stone " << i;
  }
}

TEST(BallastBed, UnpackTemplatesRoundTripKeepsEveryStoneWhereItWas) {
  const Bed b = random_bed();
  ASSERT_GE(b.templates.size(), 8u);
  std::vector<std::vector<Vec3>> expected;
  for (const io::PackedStone &s : b.stones) expected.push_back(world_vertices(b.templates[s.shape].core.vertices, s));

  io::Packing p = packing_of(sim::detail::packed_templates(b.templates), b.stones);
  ASSERT_EQ(p.templates.size(), b.templates.size());
  for (size_t t = 0; t < b.templates.size(); ++t) {
    EXPECT_EQ(p.templates[t].name, b.templates[t].name);
    EXPECT_EQ(p.templates[t].radius, b.templates[t].radius);
    EXPECT_EQ(p.templates[t].vertices.size(), b.templates[t].core.vertices.size());
  }
  const std::vector<geometry::ShapeTemplate> rebuilt = sim::detail::unpack_templates(p);
  expect_same_bed(b.templates, expected, rebuilt, p.stones);
}

// The file's body frame need not be the principal one (a file written by another tool, or by an
// older polydem): vertices given in a turned and shifted frame, with the stones posed in it, must
// come back where they were, through the rebuilt template's principal frame.
TEST(BallastBed, UnpackTemplatesReExpressesPosesFromAnyWrittenBodyFrame) {
  const Bed b = random_bed();
  std::vector<io::PackedTemplate> written = sim::detail::packed_templates(b.templates);
  for (size_t t = 0; t < written.size(); ++t) {
    const Quat turn = random_rotation(keyed_uniforms(5, static_cast<Gid>(t), Purpose::Orientation));
    const Vec3 shift{0.01 * (Real(t) - 4), 0.02, -0.015 * Real(t % 3)};
    for (Vec3 &v : written[t].vertices) v = rotate(turn, v) + shift;
  }
  std::vector<std::vector<Vec3>> expected;
  for (const io::PackedStone &s : b.stones) expected.push_back(world_vertices(written[s.shape].vertices, s));

  io::Packing p = packing_of(written, b.stones);
  const std::vector<geometry::ShapeTemplate> rebuilt = sim::detail::unpack_templates(p);
  expect_same_bed(b.templates, expected, rebuilt, p.stones);
  // The rebuilt templates are in their principal frame: centroid at the origin.
  for (const geometry::ShapeTemplate &t : rebuilt) EXPECT_LT(norm(t.mass.centroid), 1e-15);
}

// ---------------------------------------------------------------------------------------------------
// World: the deposition drag −c·m·v, −c·I·ω on free bodies

struct Spun {
  Vec3 v, omega, x;
  Vec3 v_prescribed; ///< a body with prescribed velocity: no drag on it
  Real time;
};

const Vec3 kV0{0.3, -0.2, 0.1}, kOmega0{5, -3, 2}, kX0{0, 0, 0};

Spun spin_down(Real drag, int steps, Real dt) {
  sim::World w;
  w.add_material(granite());
  w.add_shape(sphere(0.01));
  w.add_body({0, 0, 1, kX0, Quat::identity(), kV0, kOmega0});
  sim::BodyInit moving{0, 0, 1, {0.5, 0.5, 0.5}, Quat::identity(), kV0, kOmega0};
  moving.motion = integration::Motion::Velocity;
  w.add_body(moving);
  sim::Options o = options(dt, 1e-3, {{-1, -1, -1}, {1, 1, 1}, {}});
  o.drag = drag;
  w.set_options(o);
  w.start();
  for (int k = 0; k < steps; ++k) w.step();
  const particles::ParticleStore &s = w.store();
  const int i = s.index_of(0), j = s.index_of(1);
  return {s.v[i], s.omega[i], s.x[i], s.v[j], w.time()};
}

// With c·t = 0.01 over 1000 steps the velocity-Verlet splitting's error, ~ (c t)(c dt)/2 = 5e-8
// relative, lies far below the 1e-6 tolerance and the 1 % decay far above it.
TEST(Drag, FreeSphereDecaysExponentially) {
  constexpr Real c = 10, dt = 1e-6;
  constexpr int n = 1000;
  const Spun s = spin_down(c, n, dt);
  const Real t = n * dt;
  EXPECT_NEAR(s.time, t, 1e-15);
  const Real f = std::exp(-c * t);
  EXPECT_LT(norm(s.v - f * kV0), 1e-6 * norm(f * kV0)) << s.v.x << " " << s.v.y << " " << s.v.z;
  EXPECT_LT(norm(s.omega - f * kOmega0), 1e-6 * norm(f * kOmega0)) << s.omega.x << " " << s.omega.y << " " << s.omega.z;
  // x(t) = x0 + v0 (1 − e^{−ct}) / c
  const Vec3 dx = ((1 - f) / c) * kV0;
  EXPECT_LT(norm(s.x - kX0 - dx), 1e-6 * norm(dx));
  // Drag acts on free bodies only: a prescribed velocity is kept.
  EXPECT_TRUE(same_bits(s.v_prescribed, kV0));
}

TEST(Drag, ZeroDragLeavesTheMotionUndamped) {
  const Spun s = spin_down(0, 1000, 1e-6);
  EXPECT_TRUE(same_bits(s.v, kV0)) << s.v.x << " " << s.v.y << " " << s.v.z;
  // ω passes through the body frame at every half step (π = I R(q)ᵀ ω, then ω = R(q) π / I), so
  // it is not kept bit for bit: round-off only (~1.5e-13 relative after 1000 steps), no decay.
  EXPECT_NEAR(norm(s.omega), norm(kOmega0), 1e-12 * norm(kOmega0));
  EXPECT_LT(norm(s.omega - kOmega0), 1e-12 * norm(kOmega0));
  EXPECT_TRUE(same_bits(s.v_prescribed, kV0));
}

// ---------------------------------------------------------------------------------------------------
// gradation_of: a shipped table or the deck's own; errors name the deck key

TEST(BallastBed, GradationOfAShippedName) {
  io::BallastSpec b;
  b.where = "bed.toml:30:1: ballast";
  b.gradation = "TBT2140-special";
  const scenario::Gradation g = sim::detail::gradation_of(b);
  const scenario::Gradation &shipped = scenario::standard_gradation("TBT2140-special").table;
  EXPECT_EQ(g.sieve, shipped.sieve);
  EXPECT_EQ(g.passing, shipped.passing);
}

TEST(BallastBed, GradationOfAShippedNameTakesTheDecksBand) {
  io::BallastSpec b;
  b.where = "bed.toml:30:1: ballast";
  b.gradation = "TBT2140-special";
  b.band = "coarse";
  const scenario::NamedGradation &shipped = scenario::standard_gradation("TBT2140-special");
  EXPECT_EQ(sim::detail::gradation_of(b).passing, shipped.lower);
  b.band = "fine";
  EXPECT_EQ(sim::detail::gradation_of(b).passing, scenario::band_curve(shipped, scenario::Band::Fine).passing);
}

TEST(BallastBed, GradationOfAnUnknownNameNamesTheDeckKeyAndTheShippedNames) {
  io::BallastSpec b;
  b.where = "bed.toml:30:1: ballast";
  b.gradation = "EN13450";
  EXPECT_THROW(sim::detail::gradation_of(b), Error);
  const std::string msg = message_of([&] { sim::detail::gradation_of(b); });
  EXPECT_EQ(msg.rfind(b.where, 0), 0u) << msg;
  EXPECT_NE(msg.find("ballast.gradation"), std::string::npos) << msg;
  EXPECT_NE(msg.find("\"EN13450\""), std::string::npos) << msg;
  for (const scenario::NamedGradation &n : scenario::standard_gradations())
    EXPECT_NE(msg.find(n.name), std::string::npos) << n.name << " not listed: " << msg;
}

TEST(BallastBed, GradationOfTheDecksOwnTable) {
  io::BallastSpec b;
  b.where = "bed.toml:30:1: ballast";
  b.sieve = {0.02, 0.04, 0.06};
  b.passing = {0, 0.4, 1};
  const scenario::Gradation g = sim::detail::gradation_of(b);
  EXPECT_EQ(g.sieve, b.sieve);
  EXPECT_EQ(g.passing, b.passing);
}

// Through the deck reader, so `where` is the [ballast] table's real location.
TEST(BallastBed, GradationOfADeckTableWithNonIncreasingSievesNamesSievePassing) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / fmt::format("polydem_test_ballast_bed_{}", ::getpid());
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "sieves.toml").string();
  {
    std::ofstream f(path);
    f << R"([materials.ballast]
density = 2600.0
shear_modulus = 2.0e10
poisson = 0.3
friction = 0.5
restitution = 0.5

[walls.floor]
material = "ballast"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]

[domain]
lo = [0.0, 0.0, 0.0]
hi = [0.3, 0.3, 1.0]
periodic = [true, true, false]

[physics]
gravity = [0.0, 0.0, -9.81]

[time]
dt_fraction = 0.5

[ballast]
material = "ballast"
sieve = [0.02, 0.04, 0.04, 0.06]
passing = [0.0, 0.3, 0.6, 1.0]
count = 40

[packing]
thickness = 0.02

[sleeper]
size = [0.1, 0.3, 0.1]
mass = 10.0
material = "ballast"

[load]
min = 300.0
max = 3000.0
frequency = 10.0
cycles = 1
)";
  }
  const io::RunConfig cfg = io::read_run_config(path);
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(cfg.ballast.has_value());
  const std::string where = fmt::format("{}:24:1: ballast", path);
  EXPECT_EQ(cfg.ballast->where, where);
  const std::string msg = message_of([&] { sim::detail::gradation_of(*cfg.ballast); });
  EXPECT_EQ(msg.rfind(where + ".sieve/passing: ", 0), 0u) << msg;
  EXPECT_NE(msg.find("sieve sizes must increase"), std::string::npos) << msg;
}

} // namespace

// ---------------------------------------------------------------------------------------------------
// stiffening_factors: a jump G1 -> G2 multiplies the elastic energy of a bed at rest by G2/G1

TEST(BallastBed, StiffeningStepsAreEqualInLogGTheFewestNoneAboveRootTen) {
  const Real root10 = std::sqrt(Real(10));
  const std::vector<Real> hundredth = sim::detail::stiffening_factors(0.01);
  ASSERT_EQ(hundredth.size(), 3u);
  EXPECT_NEAR(hundredth[0], std::pow(Real(10), Real(-1.5)), 1e-15);
  EXPECT_NEAR(hundredth[1], 0.1, 1e-15);
  EXPECT_NEAR(hundredth[2], 1 / root10, 1e-15);
  EXPECT_TRUE(sim::detail::stiffening_factors(1).empty());
  EXPECT_TRUE(sim::detail::stiffening_factors(0.5).empty()); // one jump of 2x
  ASSERT_EQ(sim::detail::stiffening_factors(0.1).size(), 1u);
  for (const Real soft : {1e-6, 3e-4, 0.002, 0.01, 0.05, 0.1, 0.3, 0.5, 1.0}) {
    std::vector<Real> f = sim::detail::stiffening_factors(soft);
    f.insert(f.begin(), soft);
    f.push_back(1);
    const int jumps = static_cast<int>(f.size()) - 1;
    for (int k = 0; k < jumps; ++k) {
      const Real ratio = f[k + 1] / f[k];
      EXPECT_LE(ratio, root10 * (1 + 1e-12)) << "soft " << soft << ", step " << k;
      EXPECT_NEAR(ratio, std::pow(1 / soft, Real(1) / jumps), 1e-12 * ratio) << "soft " << soft << ", step " << k;
    }
    // The fewest: one jump less would need a step above √10.
    if (jumps > 1) {
      EXPECT_GT(std::pow(1 / soft, Real(1) / (jumps - 1)), root10) << "soft " << soft;
    }
  }
}
