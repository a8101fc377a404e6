// sim::build_setup (polydem/sim/setup.hpp) on small RunConfigs built in C++ and on decks read by
// io::read_run_config: impossible placements are errors naming the deck locations involved; the
// time step from dt_fraction or an explicit dt; the critical step in closed form for a sphere.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <string>

#include "polydem/core/error.hpp"
#include "polydem/io/run_config.hpp"
#include "polydem/sim/setup.hpp"

using namespace polydem;

namespace {

constexpr Real kPi = std::numbers::pi_v<Real>;

io::ParticleSpec particle(const std::string &shape, Vec3 x, int index) {
  io::ParticleSpec p;
  p.shape = shape;
  p.material = "granite";
  p.position = x;
  p.where = "deck.toml:" + std::to_string(30 + 5 * index) + ":1: particles[" + std::to_string(index) + "]";
  return p;
}

/// A valid config: a sphere (r = 0.01) and a box shape, one sphere particle in the unit-ish box.
/// Restitution 1 (no damping to solve for at start: fast).
io::RunConfig base() {
  io::RunConfig c;
  c.file = "deck.toml";
  c.materials.push_back({"granite", 2600, 2e10, 0.25, 0.5, 1.0});
  io::ShapeSpec ball;
  ball.name = "ball";
  ball.kind = io::ShapeKind::Sphere;
  ball.radius = 0.01;
  ball.where = "deck.toml:10:1: shapes.ball";
  io::ShapeSpec cube;
  cube.name = "cube";
  cube.kind = io::ShapeKind::Box;
  cube.size = {0.02, 0.02, 0.02};
  cube.radius = 0.001;
  cube.where = "deck.toml:14:1: shapes.cube";
  c.shapes = {ball, cube};
  c.particles.push_back(particle("ball", {0.05, 0.05, 0.05}, 0));
  c.domain.lo = {0, 0, 0};
  c.domain.hi = {0.1, 0.1, 0.1};
  c.time.dt_fraction = 0.2;
  c.time.steps = 10;
  c.output.every_steps = 1;
  return c;
}

std::string error_of(const io::RunConfig &c) {
  try {
    sim::build_setup(c);
  } catch (const Error &e) {
    return e.what();
  }
  return "";
}

bool has(const std::string &msg, const std::string &part) { return msg.find(part) != std::string::npos; }

// ---------------------------------------------------------------------------------------------------
// Placement

TEST(SetupPlacement, OverlappingParticlesNameBothLocations) {
  io::RunConfig c = base();
  c.particles.push_back(particle("ball", {0.065, 0.05, 0.05}, 1)); // 15 mm apart, radii 10 mm
  const std::string msg = error_of(c);
  EXPECT_TRUE(has(msg, "deck.toml:30:1: particles[0]")) << msg;
  EXPECT_TRUE(has(msg, "deck.toml:35:1: particles[1]")) << msg;
  EXPECT_TRUE(has(msg, "overlap")) << msg;
  // 1 µm apart: not an overlap.
  c.particles[1].position = {0.07 + 1e-6, 0.05, 0.05};
  EXPECT_EQ(error_of(c), "");
  // A cube's corner inside the sphere, the centres farther apart than the sphere's radius plus
  // the cube's inscribed half-width: the narrow phase decides, not the bounding spheres.
  c.particles[1] = particle("cube", {0.05 + 0.016, 0.05 + 0.016, 0.05}, 1);
  EXPECT_TRUE(has(error_of(c), "particles[1]"));
  c.particles[1].position = {0.05 + 0.019, 0.05 + 0.019, 0.05}; // bounding spheres overlap, bodies do not
  EXPECT_EQ(error_of(c), "");
}

TEST(SetupPlacement, OverlapThroughAPeriodicBoundaryIsFound) {
  io::RunConfig c = base();
  c.domain.hi = {0.2, 0.1, 0.1};
  c.particles[0].position = {0.005, 0.05, 0.05};
  c.particles.push_back(particle("ball", {0.19, 0.05, 0.05}, 1)); // 15 mm apart through x = 0
  EXPECT_EQ(error_of(c), "");                                     // x open: far apart
  c.domain.periodic = {true, false, false};
  const std::string msg = error_of(c);
  EXPECT_TRUE(has(msg, "particles[0]") && has(msg, "particles[1]") && has(msg, "overlap")) << msg;
}

TEST(SetupPlacement, ParticleOutsideTheDomainIsNamed) {
  for (const Vec3 &x : {Vec3{0.1, 0.05, 0.05}, Vec3{0.05, -0.001, 0.05}, Vec3{0.05, 0.05, 7.0}}) {
    io::RunConfig c = base();
    c.particles.push_back(particle("ball", x, 1));
    const std::string msg = error_of(c);
    EXPECT_TRUE(has(msg, "deck.toml:35:1: particles[1]")) << msg;
    EXPECT_TRUE(has(msg, "outside the domain")) << msg;
    EXPECT_FALSE(has(msg, "particles[0]")) << msg;
  }
}

TEST(SetupPlacement, ParticleTouchingOrBehindAWallIsNamed) {
  io::RunConfig c = base();
  io::WallSpec floor;
  floor.name = "floor";
  floor.material = "granite";
  floor.point = {0, 0, 0.02};
  floor.normal = {0, 0, 1};
  floor.where = "deck.toml:50:1: walls.floor";
  c.walls.push_back(floor);
  c.particles[0].position = {0.05, 0.05, 0.02 + 0.01 + 1e-6}; // 1 µm above: fine
  EXPECT_EQ(error_of(c), "");
  for (const Real z : {0.02 + 0.0099, 0.02, 0.005}) { // touching, centre on the plane, behind it
    c.particles[0].position.z = z;
    const std::string msg = error_of(c);
    EXPECT_TRUE(has(msg, "deck.toml:30:1: particles[0]")) << msg;
    EXPECT_TRUE(has(msg, "wall 'floor'")) << msg;
  }
}

TEST(SetupPlacement, GenerateBoxTooSmallNamesTheBlock) {
  io::RunConfig c = base();
  io::GenerateSpec g;
  g.shape = "ball";
  g.material = "granite";
  g.count = 9;
  g.lo = {0.0, 0.0, 0.07};
  g.hi = {0.045, 0.045, 0.095}; // a lattice of spacing 20.2 mm: room for 2 x 2 x 1, fewer than 9
  g.where = "deck.toml:60:1: generate[0]";
  c.generate.push_back(g);
  const std::string msg = error_of(c);
  EXPECT_TRUE(has(msg, "deck.toml:60:1: generate[0]")) << msg;
  EXPECT_TRUE(has(msg, "fewer than count = 9")) << msg;
  c.generate[0].count = 4; // fits
  EXPECT_EQ(error_of(c), "");
}

TEST(SetupPlacement, GeneratedParticlesFollowTheExplicitOnes) {
  io::RunConfig c = base();
  io::GenerateSpec g;
  g.shape = "cube";
  g.material = "granite";
  g.count = 4; // a lattice of spacing 37 mm: 2 x 2 x 1
  g.lo = {0.0, 0.0, 0.0};
  g.hi = {0.1, 0.1, 0.04};
  g.seed = 3;
  g.speed = 0.2;
  g.where = "deck.toml:60:1: generate[0]";
  c.generate.push_back(g);
  c.particles[0].position = {0.05, 0.05, 0.08};
  const sim::Setup s = sim::build_setup(c);
  const particles::ParticleStore &st = s.world->store();
  ASSERT_EQ(st.n_owned(), 5);
  EXPECT_EQ(st.shape[st.index_of(0)], 0);
  for (Gid gid = 1; gid < 5; ++gid) {
    const int i = st.index_of(gid);
    ASSERT_GE(i, 0);
    EXPECT_EQ(st.shape[i], 1);
    EXPECT_LE(norm(st.v[i]), 0.2);
    for (int a = 0; a < 3; ++a) EXPECT_TRUE(st.x[i][a] >= g.lo[a] && st.x[i][a] <= g.hi[a]);
  }
}

// ---------------------------------------------------------------------------------------------------
// Time step

TEST(SetupTimeStep, DtFractionIsThatFractionOfTheCriticalStep) {
  io::RunConfig c = base();
  c.time.dt_fraction = 0.37;
  const sim::Setup s = sim::build_setup(c);
  EXPECT_EQ(s.time_step.dt, 0.37 * s.time_step.critical);
  EXPECT_EQ(s.world->options().dt, s.time_step.dt);
  EXPECT_FALSE(s.time_step.above_critical);
  EXPECT_EQ(s.steps, 10);
}

TEST(SetupSkin, VelocityBasedSkinIsTheDistanceTheFastestParticleCovers) {
  io::RunConfig c = base();
  c.particles.push_back(particle("cube", {0.02, 0.02, 0.02}, 1));
  c.particles[0].velocity = {0.3, -0.4, 0}; // 0.5 m/s, the fastest
  c.particles[1].velocity = {0, 0, 0.1};
  c.contact.skin_steps = 40;
  c.contact.skin_safety = 1.5;
  const sim::Setup s = sim::build_setup(c);
  EXPECT_DOUBLE_EQ(s.world->options().skin, 1.5 * 0.5 * s.time_step.dt * 40);
}

TEST(SetupSkin, VelocityBasedSkinNeedsAMovingParticle) {
  io::RunConfig c = base();
  c.contact.skin_steps = 40;
  EXPECT_TRUE(has(error_of(c), "every particle starts at rest")) << error_of(c);
}

TEST(SetupTimeStep, ExplicitDtAboveTheCriticalStepIsFlagged) {
  io::RunConfig c = base();
  c.time.dt_fraction = 0;
  c.time.dt = 1e-3;
  sim::Setup s = sim::build_setup(c);
  EXPECT_EQ(s.time_step.dt, 1e-3);
  EXPECT_TRUE(s.time_step.above_critical);
  c.time.dt = 0.5 * s.time_step.critical;
  s = sim::build_setup(c);
  EXPECT_FALSE(s.time_step.above_critical);
  EXPECT_EQ(s.world->options().dt, c.time.dt);
}

TEST(SetupTimeStep, EndTimeGivesTheStepsThatReachIt) {
  io::RunConfig c = base();
  c.time.steps = 0;
  c.time.dt_fraction = 0;
  c.time.dt = 1e-6;
  c.time.end_time = 1e-3; // exactly 1000 steps (up to the division's round-off)
  EXPECT_EQ(sim::build_setup(c).steps, 1000);
  c.time.end_time = 1.0005e-3;
  EXPECT_EQ(sim::build_setup(c).steps, 1001);
}

TEST(SetupTimeStep, CriticalStepOfOneSphereInClosedForm) {
  const Real r = 0.01, rho = 2600, g = 2e10, nu = 0.25;
  io::RunConfig c = base();
  const sim::Setup s = sim::build_setup(c);
  // Rayleigh: π R √(ρ/G) / (0.1631 ν + 0.8766), R the sphere's radius.
  const Real rayleigh = kPi * r * std::sqrt(rho / g) / (0.1631 * nu + 0.8766);
  // Hertz: 2 √(m* / k), m* = m/2, k = (3/2) k_H √(R_c δ), k_H = 2√2 G/(3(1 − ν)), δ = ρ = r,
  // R_c = max(2ρ, R) = 2r.
  const Real mass = rho * 4.0 / 3.0 * kPi * r * r * r;
  const Real k_h = 2 * std::sqrt(2.0) * g / (3 * (1 - nu));
  const Real k = 1.5 * k_h * std::sqrt(2 * r * r);
  const Real hertz = 2 * std::sqrt(mass / 2 / k);
  EXPECT_NEAR(s.time_step.rayleigh, rayleigh, 1e-12 * rayleigh);
  EXPECT_NEAR(s.time_step.hertz, hertz, 1e-12 * hertz);
  EXPECT_EQ(s.time_step.critical, std::min(s.time_step.rayleigh, s.time_step.hertz));
  EXPECT_NEAR(s.time_step.critical, std::min(rayleigh, hertz), 1e-12 * hertz);
  EXPECT_EQ(sim::critical_time_step(*s.world).critical, s.time_step.critical);
}

TEST(SetupTimeStep, OnlyFreeBodiesSetTheCriticalStep) {
  io::RunConfig c = base();
  const Real alone = sim::build_setup(c).time_step.critical;
  io::ShapeSpec small;
  small.name = "pebble";
  small.kind = io::ShapeKind::Sphere;
  small.radius = 0.002;
  small.where = "deck.toml:18:1: shapes.pebble";
  c.shapes.push_back(small);
  c.particles.push_back(particle("pebble", {0.02, 0.02, 0.02}, 1));
  c.particles.back().motion = io::Motion::Fixed;
  EXPECT_EQ(sim::build_setup(c).time_step.critical, alone); // a fixed pebble does not count
  c.particles.back().motion = io::Motion::Free;
  const Real with_pebble = sim::build_setup(c).time_step.critical;
  EXPECT_NEAR(with_pebble, alone * 0.2, 1e-12 * alone); // both estimates scale with the size
}

// ---------------------------------------------------------------------------------------------------
// From a deck file

class SetupDeckTest : public ::testing::Test {
protected:
  std::string write(const std::string &text) {
    path_ = std::filesystem::temp_directory_path() /
            ("polydem_setup_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".toml");
    std::ofstream(path_) << text;
    return path_.string();
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::filesystem::path path_;
};

TEST_F(SetupDeckTest, OverlapNamesBothParticlesByFileLine) {
  const std::string deck = R"(
[materials.granite]
density = 2600.0
shear_modulus = 2.0e10
poisson = 0.25
friction = 0.5
restitution = 1.0

[shapes.ball]
kind = "sphere"
radius = 0.01

[[particles]]
shape = "ball"
material = "granite"
position = [0.05, 0.05, 0.05]

[[particles]]
shape = "ball"
material = "granite"
position = [0.05, 0.05, 0.06]

[domain]
lo = [0.0, 0.0, 0.0]
hi = [0.1, 0.1, 0.1]

[time]
dt_fraction = 0.2
steps = 10
)";
  const std::string file = write(deck);
  const io::RunConfig c = io::read_run_config(file);
  const std::string msg = error_of(c);
  // The [[particles]] tables start on lines 13 and 18.
  EXPECT_TRUE(
      std::regex_search(msg, std::regex(std::regex_replace(file, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                                        R"(:13:\d+: particles\[0\] and .*:18:\d+: particles\[1\])")))
      << msg;
}

} // namespace
