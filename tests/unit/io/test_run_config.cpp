// read_run_config: a complete deck reads back every value, defaults, the example decks, --set
// overrides and the resolved deck.

#include <toml++/toml.h>

#include <gtest/gtest.h>

#include "run_config_fixture.hpp"

using namespace polydem;
using namespace polydem::io;
using namespace polydem::io::test;

namespace {
// ---------------------------------------------------------------------------------------------------
// Every value, defaults, the example, overrides.

constexpr const char *kFull = R"(# every key of every table
[materials.steel]
density = 7850.0
shear_modulus = 7.9e10
poisson = 0.3
friction = 0.4
restitution = 0.6

[materials.granite]
density = 2600
shear_modulus = 2.0e10
poisson = 0.25
friction = 0.6
restitution = 0.5

[[pairs]]
materials = ["granite", "steel"]
friction = 0.45

[[pairs]]
materials = ["granite", "granite"]
restitution = 0.3

[shapes.ball]
kind = "sphere"
radius = 0.01

[shapes.cube]
kind = "box"
size = [0.02, 0.03, 0.04]
radius = 0.001

[shapes.tet]
kind = "tetrahedron"
edge = 0.02
radius = 0.0005

[shapes.oct]
kind = "octahedron"
edge = 0.021
radius = 0

[shapes.ico]
kind = "icosahedron"
edge = 0.022
radius = 0.002

[shapes.wedge]
kind = "points"
points = [[0, 0, 0], [0.01, 0, 0], [0, 0.01, 0], [0, 0, 0.01]]
radius = 0.0001

[shapes.stone]
kind = "voronoi"
count = 4
seed = 9
diameter = 0.03
radius_fraction = 0.1

[[particles]]
shape = "cube"
material = "granite"
position = [0.1, 0.1, 0.1]
orientation = [0.0, 0.0, 0.0, 2.0]
velocity = [1.0, 2.0, 3.0]
angular_velocity = [4.0, 5.0, 6.0]
motion = "velocity"

[[particles]]
shape = "ball"
material = "steel"
position = [0.05, 0.05, 0.3]
motion = "axis"
axis = [0.0, 3.0, 4.0]

[[particles]]
shape = "wedge"
material = "granite"
position = [0.15, 0.15, 0.2]
motion = "fixed"

[[generate]]
shape = "stone"
material = "granite"
count = 10
lo = [0.0, 0.0, 0.2]
hi = [0.2, 0.2, 0.4]
seed = 11
speed = 0.25

[[generate]]
shape = "tet"
material = "steel"
count = 2
lo = [0.0, 0.0, 0.0]
hi = [0.1, 0.1, 0.1]

[walls.lid]
point = [0.0, 0.0, 0.4]
normal = [0.0, 0.0, -1.0]
material = "granite"
velocity = [0.0, 0.0, -0.01]

[walls.floor]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 2.0]
material = "steel"

[domain]
lo = [0.0, 0.0, -0.1]
hi = [0.2, 0.3, 0.4]
periodic = [true, false, true]

[physics]
gravity = [0.0, 0.0, -9.81]

[time]
dt_fraction = 0.25
steps = 1000

[contact]
skin = 0.002
parallel_tol = 0.05
detector = "reference"

[output]
every_time = 0.001
probes = [14, 0, 3]
thermo_seconds = 5.0
)";

TEST_F(RunConfigTest, CompleteDeckReadsMaterialsAndPairs) {
  const std::string file = write(kFull);
  const RunConfig c = read_run_config(file);
  EXPECT_EQ(c.file, file);
  ASSERT_EQ(c.materials.size(), 2u); // in file order
  EXPECT_EQ(c.materials[0].name, "steel");
  EXPECT_EQ(c.materials[0].shear_modulus, 7.9e10);
  EXPECT_EQ(c.materials[1].name, "granite");
  EXPECT_EQ(c.materials[1].density, 2600);
  EXPECT_EQ(c.materials[1].poisson, 0.25);
  EXPECT_EQ(c.materials[1].friction, 0.6);
  EXPECT_EQ(c.materials[1].restitution, 0.5);
  ASSERT_EQ(c.pairs.size(), 2u);
  EXPECT_EQ(c.pairs[0].a, "granite");
  EXPECT_EQ(c.pairs[0].b, "steel");
  EXPECT_EQ(c.pairs[0].friction, 0.45);
  EXPECT_LT(c.pairs[0].restitution, 0);
  EXPECT_LT(c.pairs[1].friction, 0);
  EXPECT_EQ(c.pairs[1].restitution, 0.3);
  EXPECT_NE(c.pairs[1].where.find(file + ":" + std::to_string(line_of(kFull, "[[pairs]]") + 4) + ":"),
            std::string::npos)
      << c.pairs[1].where;
  EXPECT_NE(c.pairs[1].where.find("pairs[1]"), std::string::npos) << c.pairs[1].where;
}

TEST_F(RunConfigTest, CompleteDeckReadsEveryShapeKind) {
  const std::string file = write(kFull);
  const RunConfig c = read_run_config(file);
  ASSERT_EQ(c.shapes.size(), 7u);
  const std::vector<ShapeKind> kinds = {ShapeKind::Sphere,     ShapeKind::Box,         ShapeKind::Tetrahedron,
                                        ShapeKind::Octahedron, ShapeKind::Icosahedron, ShapeKind::Points,
                                        ShapeKind::Voronoi};
  for (std::size_t i = 0; i < kinds.size(); ++i) EXPECT_EQ(c.shapes[i].kind, kinds[i]) << i;
  EXPECT_EQ(c.shapes[0].name, "ball");
  EXPECT_EQ(c.shapes[0].radius, 0.01);
  EXPECT_EQ(c.shapes[1].size, (Vec3{0.02, 0.03, 0.04}));
  EXPECT_EQ(c.shapes[1].radius, 0.001);
  EXPECT_NE(c.shapes[1].where.find(file + ":" + std::to_string(line_of(kFull, "[shapes.cube]")) + ":"),
            std::string::npos);
  EXPECT_NE(c.shapes[1].where.find("shapes.cube"), std::string::npos) << c.shapes[1].where;
  EXPECT_EQ(c.shapes[2].edge, 0.02);
  EXPECT_EQ(c.shapes[2].radius, 0.0005);
  EXPECT_EQ(c.shapes[3].edge, 0.021);
  EXPECT_EQ(c.shapes[3].radius, 0);
  EXPECT_EQ(c.shapes[4].edge, 0.022);
  ASSERT_EQ(c.shapes[5].points.size(), 4u);
  EXPECT_EQ(c.shapes[5].points[3], (Vec3{0, 0, 0.01}));
  EXPECT_EQ(c.shapes[5].radius, 0.0001);
  EXPECT_EQ(c.shapes[6].count, 4);
  EXPECT_EQ(c.shapes[6].seed, 9u);
  EXPECT_EQ(c.shapes[6].diameter, 0.03);
  EXPECT_EQ(c.shapes[6].radius_fraction, 0.1);
  EXPECT_DOUBLE_EQ(c.shapes[6].radius, 0.003);
}

TEST_F(RunConfigTest, CompleteDeckReadsParticlesAndGenerators) {
  const std::string file = write(kFull);
  const RunConfig c = read_run_config(file);
  ASSERT_EQ(c.particles.size(), 3u);
  const ParticleSpec &p0 = c.particles[0];
  EXPECT_EQ(p0.shape, "cube");
  EXPECT_EQ(p0.material, "granite");
  EXPECT_EQ(p0.position, (Vec3{0.1, 0.1, 0.1}));
  EXPECT_EQ(p0.orientation.w, 0);
  EXPECT_EQ(p0.orientation.z, 1); // normalised
  EXPECT_EQ(p0.velocity, (Vec3{1, 2, 3}));
  EXPECT_EQ(p0.angular_velocity, (Vec3{4, 5, 6}));
  EXPECT_EQ(p0.motion, Motion::Velocity);
  EXPECT_EQ(c.particles[1].motion, Motion::Axis);
  EXPECT_NEAR(c.particles[1].axis.y, 0.6, 1e-15);
  EXPECT_NEAR(c.particles[1].axis.z, 0.8, 1e-15);
  EXPECT_EQ(c.particles[2].motion, Motion::Fixed);
  const int p2_line = line_of(kFull, "shape = \"wedge\"") - 1;
  EXPECT_NE(c.particles[2].where.find(file + ":" + std::to_string(p2_line) + ":"), std::string::npos)
      << c.particles[2].where;
  EXPECT_NE(c.particles[2].where.find("particles[2]"), std::string::npos) << c.particles[2].where;

  ASSERT_EQ(c.generate.size(), 2u);
  EXPECT_EQ(c.generate[0].shape, "stone");
  EXPECT_EQ(c.generate[0].count, 10);
  EXPECT_EQ(c.generate[0].lo, (Vec3{0, 0, 0.2}));
  EXPECT_EQ(c.generate[0].hi, (Vec3{0.2, 0.2, 0.4}));
  EXPECT_EQ(c.generate[0].seed, 11u);
  EXPECT_EQ(c.generate[0].speed, 0.25);
  EXPECT_EQ(c.generate[1].material, "steel");
  EXPECT_EQ(c.generate[1].seed, 1u);
  EXPECT_EQ(c.generate[1].speed, 0);
  EXPECT_NE(c.generate[1].where.find("generate[1]"), std::string::npos);
}

TEST_F(RunConfigTest, CompleteDeckReadsWallsDomainTimeContactOutput) {
  const std::string file = write(kFull);
  const RunConfig c = read_run_config(file);
  ASSERT_EQ(c.walls.size(), 2u); // in file order
  EXPECT_EQ(c.walls[0].name, "lid");
  EXPECT_EQ(c.walls[0].velocity, (Vec3{0, 0, -0.01}));
  EXPECT_EQ(c.walls[1].name, "floor");
  EXPECT_EQ(c.walls[1].normal, (Vec3{0, 0, 1}));
  EXPECT_EQ(c.walls[1].material, "steel");
  EXPECT_NE(c.walls[1].where.find("walls.floor"), std::string::npos);

  EXPECT_EQ(c.domain.lo, (Vec3{0, 0, -0.1}));
  EXPECT_EQ(c.domain.hi, (Vec3{0.2, 0.3, 0.4}));
  EXPECT_EQ(c.domain.periodic, (std::array<bool, 3>{true, false, true}));
  EXPECT_EQ(c.gravity, (Vec3{0, 0, -9.81}));
  EXPECT_EQ(c.time.dt, 0);
  EXPECT_EQ(c.time.dt_fraction, 0.25);
  EXPECT_EQ(c.time.end_time, 0);
  EXPECT_EQ(c.time.steps, 1000);
  EXPECT_EQ(c.contact.skin, 0.002);
  EXPECT_EQ(c.contact.parallel_tol, 0.05);
  EXPECT_TRUE(c.contact.reference_detector);
  EXPECT_EQ(c.output.every_steps, 0);
  EXPECT_EQ(c.output.every_time, 0.001);
  EXPECT_EQ(c.output.probes, (std::vector<Gid>{14, 0, 3}));
  EXPECT_EQ(c.output.thermo_seconds, 5);
}

TEST_F(RunConfigTest, OptionalKeysAndTablesTakeTheirDefaults) {
  const RunConfig c = read_run_config(write(make_deck({})));
  ASSERT_EQ(c.particles.size(), 1u);
  const ParticleSpec &p = c.particles[0];
  EXPECT_EQ(p.orientation.w, 1);
  EXPECT_EQ(p.orientation.x, 0);
  EXPECT_EQ(p.velocity, (Vec3{0, 0, 0}));
  EXPECT_EQ(p.angular_velocity, (Vec3{0, 0, 0}));
  EXPECT_EQ(p.motion, Motion::Free);
  EXPECT_TRUE(c.pairs.empty());
  EXPECT_TRUE(c.generate.empty());
  EXPECT_TRUE(c.walls.empty());
  EXPECT_EQ(c.domain.periodic, (std::array<bool, 3>{false, false, false}));
  EXPECT_EQ(c.gravity, (Vec3{0, 0, 0}));
  EXPECT_EQ(c.time.dt, 1e-6);
  EXPECT_EQ(c.time.dt_fraction, 0);
  EXPECT_EQ(c.time.end_time, 0.5);
  EXPECT_EQ(c.time.steps, 0);
  EXPECT_EQ(c.contact.skin, 0);
  EXPECT_EQ(c.contact.skin_fraction, 0.2);
  EXPECT_EQ(c.contact.parallel_tol, 0.01);
  EXPECT_FALSE(c.contact.reference_detector);
  EXPECT_EQ(c.output.every_steps, 100);
  EXPECT_EQ(c.output.every_time, 0);
  EXPECT_TRUE(c.output.probes.empty());
  EXPECT_EQ(c.output.thermo_seconds, 2);

  const RunConfig v =
      read_run_config(write(make_deck({{"[shapes.stone]", "kind = \"voronoi\"\ncount = 3\ndiameter = 0.04\n"},
                                       {"[contact]", "skin_fraction = 0.3\n"},
                                       {"[output]", "every_steps = 7\n"}})));
  EXPECT_EQ(v.shapes[1].seed, 1u);
  EXPECT_EQ(v.shapes[1].radius_fraction, 0.05);
  EXPECT_EQ(v.contact.skin_fraction, 0.3);
  EXPECT_EQ(v.output.every_steps, 7);
}

TEST_F(RunConfigTest, ReadsTheSettleExample) {
  const RunConfig c = read_run_config(std::string(POLYDEM_SOURCE_DIR) + "/run/examples/settle.toml");
  EXPECT_EQ(c.particles.size() + static_cast<std::size_t>(c.generate.at(0).count), 8u);
  EXPECT_EQ(c.domain.periodic, (std::array<bool, 3>{true, true, false}));
  EXPECT_EQ(c.time.dt_fraction, 0.2);
  EXPECT_EQ(c.time.end_time, 0.6);
  EXPECT_EQ(c.output.every_time, 0.005);
  EXPECT_EQ(c.output.probes, (std::vector<Gid>{0, 1}));
  ASSERT_EQ(c.walls.size(), 1u);
  EXPECT_EQ(c.walls[0].material, "steel");
}

TEST_F(RunConfigTest, SetOverridesAreAppliedAndAppearInTheResolvedDeck) {
  const std::string file = write(make_deck({}));
  const RunConfig c = read_run_config(file, {"time.dt=2e-6", "materials.granite.friction=0.3"});
  EXPECT_EQ(c.time.dt, 2e-6);
  EXPECT_EQ(c.materials[0].friction, 0.3);
  const toml::table resolved = toml::parse(c.resolved);
  EXPECT_EQ(resolved["time"]["dt"].value<double>(), 2e-6);
  EXPECT_EQ(resolved["materials"]["granite"]["friction"].value<double>(), 0.3);
  EXPECT_EQ(resolved["particles"][0]["shape"].value<std::string>(), "cube");
  // The resolved deck is itself a valid deck that reads back the same.
  EXPECT_EQ(read_run_config(write(c.resolved)).time.dt, 2e-6);
  // Floats in their shortest exact form, and the text parses back to the same tree.
  EXPECT_NE(c.resolved.find("friction = 0.3\n"), std::string::npos) << c.resolved;
  EXPECT_EQ(c.resolved.find("00000000001"), std::string::npos) << c.resolved; // no 17-digit tails
  toml::table original = toml::parse_file(file);
  original["time"].as_table()->insert_or_assign("dt", 2e-6);
  original["materials"]["granite"].as_table()->insert_or_assign("friction", 0.3);
  EXPECT_EQ(resolved, original);
  // A bad overriding value is located by its --set.
  const std::string msg = error_of(file, {"time.dt=-1"});
  EXPECT_NE(msg.find("--set time.dt=-1: time.dt: expected a number > 0 (s), got -1"), std::string::npos) << msg;
}

} // namespace
