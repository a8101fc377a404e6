// read_run_config errors: every class of bad input names the file, the line (of the offending
// key where it exists) and the dotted key, and says what was expected.

#include <gtest/gtest.h>

#include "run_config_fixture.hpp"

using namespace polydem;
using namespace polydem::io;
using namespace polydem::io::test;

namespace {

// ---------------------------------------------------------------------------------------------------
// Errors: each names the file, the line (of the offending key where it exists) and the dotted key.

struct ErrorCase {
  std::string name;
  Sections edits;
  std::string key;    ///< the dotted key the message names, after "file:line:col: "
  std::string needle; ///< text on the line the message must point at ("": any line)
  std::string what;   ///< a further part of the message
};

void PrintTo(const ErrorCase &e, std::ostream *os) { *os << e.name; }

class RunConfigErrorTest : public RunConfigTest, public ::testing::WithParamInterface<ErrorCase> {};

TEST_P(RunConfigErrorTest, NamesFileLineAndKey) {
  const ErrorCase &e = GetParam();
  const std::string text = make_deck(e.edits);
  const std::string file = write(text);
  const std::string msg = error_of(file);
  ASSERT_FALSE(msg.empty()) << "no error for\n" << text;
  const std::string line = e.needle.empty() ? std::string(R"(\d+)") : std::to_string(line_of(text, e.needle));
  ASSERT_NE(line, "0") << e.needle;
  EXPECT_TRUE(std::regex_search(msg, std::regex(escape(file) + ":" + line + R"(:\d+: )" + escape(e.key))))
      << msg << "\nexpected " << file << ":" << line << ":col: " << e.key;
  EXPECT_NE(msg.find(e.what), std::string::npos) << msg << "\nexpected: " << e.what;
}

const std::string kStone = "kind = \"voronoi\"\ncount = 3\ndiameter = 0.04\n";
const std::string kWall = "point = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\nmaterial = \"granite\"\n";
const std::string kBlock = "shape = \"cube\"\nmaterial = \"granite\"\ncount = 4\nlo = [0, 0, 0]\nhi = [1, 1, 1]\n";
const std::string kPair = "materials = [\"granite\", \"granite\"]\n";

const ErrorCase kErrorCases[] = {
    // unknown keys, with the valid ones
    {"UnknownMaterialKey",
     {{"+[materials.granite]", "colour = 1"}},
     "materials.granite.colour",
     "colour",
     "unknown key; valid keys here: density, friction, poisson, restitution, shear_modulus"},
    {"UnknownPairKey",
     {{"[[pairs]]", kPair + "friction = 0.3\nfrction = 0.3\n"}},
     "pairs[0].frction",
     "frction",
     "unknown key"},
    {"UnknownShapeKey", {{"+[shapes.cube]", "colour = 1"}}, "shapes.cube.colour", "colour", "unknown key"},
    {"UnknownParticleKey", {{"+[[particles]]", "mass = 1"}}, "particles[0].mass", "mass", "unknown key"},
    {"UnknownGenerateKey",
     {{"[[generate]]", kBlock + "spacing = 1\n"}},
     "generate[0].spacing",
     "spacing",
     "unknown key"},
    {"UnknownWallKey", {{"[walls.floor]", kWall + "size = 1\n"}}, "walls.floor.size", "size = 1", "unknown key"},
    {"UnknownDomainKey", {{"+[domain]", "cells = 3"}}, "domain.cells", "cells", "valid keys here: hi, lo, periodic"},
    {"UnknownPhysicsKey",
     {{"[physics]", "gravity = [0, 0, -9.81]\ng = 9.81\n"}},
     "physics.g",
     "g = 9.81",
     "unknown key"},
    {"UnknownTimeKey", {{"+[time]", "start = 0.1"}}, "time.start", "start", "unknown key"},
    {"UnknownContactKey", {{"[contact]", "skni = 0.001\n"}}, "contact.skni", "skni", "valid keys here: detector"},
    {"UnknownOutputKey", {{"[output]", "every = 3\n"}}, "output.every", "every", "unknown key"},
    {"UnknownTopLevelTable",
     {{"[otuput]", "every_steps = 3\n"}},
     "otuput",
     "[otuput]",
     "valid keys here: materials, pairs, shapes, particles, generate, walls, domain, physics, time, contact"},
    {"VoronoiKeyOnABox",
     {{"+[shapes.cube]", "count = 3"}},
     "shapes.cube.count",
     "count",
     "unknown key; valid keys here: kind, radius, size"},
    {"RadiusOnAVoronoiShape",
     {{"[shapes.stone]", kStone + "radius = 0.002\n"}},
     "shapes.stone.radius",
     "radius = 0.002",
     "unknown key"},
    {"AxisWithoutMotionAxis",
     {{"+[[particles]]", "axis = [1, 0, 0]"}},
     "particles[0].axis",
     "axis",
     "allowed only with motion = \"axis\""},
    // wrong types
    {"WrongTypeNumber",
     {{"[time]", "dt = \"small\"\nend = 1\n"}},
     "time.dt",
     "dt = ",
     "expected a number > 0 (s), got a string"},
    {"WrongTypeString",
     {{"+[[particles]]", "motion = 3"}},
     "particles[0].motion",
     "motion",
     "expected one of \"free\", \"fixed\", \"velocity\", \"axis\", got a integer"},
    {"WrongTypeVector",
     {{"[physics]", "gravity = -9.81\n"}},
     "physics.gravity",
     "gravity",
     "expected an array of 3 numbers"},
    {"WrongTypeBooleans",
     {{"+[domain]", "periodic = [1, 0, 0]"}},
     "domain.periodic",
     "periodic",
     "expected an array of 3 booleans"},
    {"WrongTypeProbes", {{"[output]", "probes = 0\n"}}, "output.probes", "probes", "expected an array of integers"},
    {"WrongTypeInteger",
     {{"[time]", "dt = 1e-6\nsteps = 10.5\n"}},
     "time.steps",
     "steps",
     "expected an integer in [1, "},
    {"ParticlesAsATable",
     {{"[[particles]]", ""}, {"[particles]", "shape = \"cube\"\n"}},
     "particles",
     "[particles]",
     "expected an array of tables [[particles]]"},
    {"WrongPointsEntry",
     {{"[shapes.cube]", "kind = \"points\"\npoints = [[0, 0, 0], [1, 2]]\nradius = 0\n"}},
     "shapes.cube.points",
     "points = [[",
     "entry 1: expected an array of 3 finite numbers"},
    // out of range
    {"PoissonOutOfRange",
     {{"[materials.granite]", "density = 1\nshear_modulus = 1\npoisson = 0.5\nfriction = 0\n"
                              "restitution = 1\n"}},
     "materials.granite.poisson",
     "poisson",
     "expected a number in (-1, 0.5), got 0.5"},
    {"RestitutionOutOfRange",
     {{"[[pairs]]", kPair + "restitution = -0.5\n"}},
     "pairs[0].restitution",
     "restitution = -0.5",
     "expected a number in (0, 1], got -0.5"},
    {"DtFractionOutOfRange",
     {{"[time]", "dt_fraction = 1.5\nend = 1\n"}},
     "time.dt_fraction",
     "dt_fraction",
     "expected a number in (0, 1] (of the critical step), got 1.5"},
    {"ParallelTolOutOfRange",
     {{"[contact]", "parallel_tol = 1.0\n"}},
     "contact.parallel_tol",
     "parallel_tol",
     "expected a number in [0, 0.785] (rad), got 1"},
    {"SphereRadiusZero",
     {{"[shapes.cube]", "kind = \"sphere\"\nradius = 0\n"}},
     "shapes.cube.radius",
     "radius",
     "expected a number > 0 (m), got 0"},
    {"BoxSizeNegative",
     {{"[shapes.cube]", "kind = \"box\"\nsize = [0.02, -0.02, 0.02]\nradius = 0\n"}},
     "shapes.cube.size",
     "size",
     "expected 3 edge lengths > 0"},
    {"RadiusFractionOutOfRange",
     {{"[shapes.stone]", kStone + "radius_fraction = 0.25\n"}},
     "shapes.stone.radius_fraction",
     "radius_fraction",
     "expected a number in (0, 0.25)"},
    {"GenerateCountZero",
     {{"[[generate]]", "shape = \"cube\"\nmaterial = \"granite\"\ncount = 0\n"}},
     "generate[0].count",
     "count",
     "expected an integer in [1, "},
    {"GenerateHiBelowLo",
     {{"[[generate]]", "shape = \"cube\"\nmaterial = \"granite\"\ncount = 2\nlo = [0, 0, 0]\n"
                       "hi = [1, 0, 1]\n"}},
     "generate[0].hi",
     "hi = [1, 0, 1]",
     "expected hi > lo on every axis"},
    {"DomainHiBelowLo",
     {{"[domain]", "lo = [0, 0, 0]\nhi = [1, 1, -1]\n"}},
     "domain.hi",
     "hi = [1, 1, -1]",
     "expected hi > lo on every axis"},
    {"BadKind",
     {{"[shapes.cube]", "kind = \"cylinder\"\nradius = 1\n"}},
     "shapes.cube.kind",
     "cylinder",
     "expected one of \"sphere\", \"box\", \"tetrahedron\", \"octahedron\", \"icosahedron\", \"points\", \"voronoi\", "
     "got \"cylinder\""},
    {"BadMotion", {{"+[[particles]]", "motion = \"spin\""}}, "particles[0].motion", "spin", "got \"spin\""},
    {"BadDetector",
     {{"[contact]", "detector = \"slow\"\n"}},
     "contact.detector",
     "slow",
     "expected one of \"fast\", \"reference\""},
    {"ZeroQuaternion",
     {{"+[[particles]]", "orientation = [0, 0, 0, 0]"}},
     "particles[0].orientation",
     "orientation",
     "expected a non-zero quaternion"},
    {"NonFiniteQuaternion",
     {{"+[[particles]]", "orientation = [nan, 0, 0, 1]"}},
     "particles[0].orientation",
     "orientation",
     "expected finite numbers"},
    {"ZeroNormal",
     {{"[walls.floor]", "point = [0, 0, 0]\nnormal = [0, 0, 0]\nmaterial = \"granite\"\n"}},
     "walls.floor.normal",
     "normal",
     "expected a non-zero vector"},
    {"ZeroAxis",
     {{"+[[particles]]", "motion = \"axis\"\naxis = [0, 0, 0]"}},
     "particles[0].axis",
     "axis = ",
     "expected a non-zero vector"},
    {"AxisMissingWithMotionAxis", {{"+[[particles]]", "motion = \"axis\""}}, "particles[0].axis", "", "missing key"},
    // missing tables, particles, exactly-one-of
    {"MissingTimeTable", {{"[time]", ""}}, "time", "", "missing table [time]"},
    {"MissingDomainTable", {{"[domain]", ""}}, "domain", "", "missing table [domain]"},
    {"MissingMaterialsTable", {{"[materials.granite]", ""}}, "materials", "", "missing table [materials]"},
    {"MissingShapesTable", {{"[shapes.cube]", ""}}, "shapes", "", "missing table [shapes]"},
    {"NoParticles", {{"[[particles]]", ""}}, "particles", "", "expected at least one particle"},
    {"BothDtAndDtFraction",
     {{"+[time]", "dt_fraction = 0.1"}},
     "time.dt_fraction",
     "dt_fraction",
     "give exactly one of dt and dt_fraction"},
    {"NeitherDtNorDtFraction", {{"[time]", "end = 1\n"}}, "time.dt", "", "missing key, expected exactly one of dt"},
    {"BothEndAndSteps", {{"+[time]", "steps = 10"}}, "time.steps", "steps", "give exactly one of end and steps"},
    {"NeitherEndNorSteps", {{"[time]", "dt = 1e-6\n"}}, "time.end", "", "expected exactly one of end"},
    {"BothSkinAndSkinFraction",
     {{"[contact]", "skin = 0.001\nskin_fraction = 0.2\n"}},
     "contact.skin_fraction",
     "skin_fraction",
     "at most one of skin, skin_fraction and skin_steps"},
    {"BothSkinAndSkinSteps",
     {{"[contact]", "skin = 0.001\nskin_steps = 20\n"}},
     "contact.skin_steps",
     "skin_steps",
     "at most one of skin, skin_fraction and skin_steps"},
    {"SkinSafetyBelowOne",
     {{"[contact]", "skin_steps = 20\nskin_safety = 0.5\n"}},
     "contact.skin_safety",
     "skin_safety",
     "expected a number in [1, 100]"},
    {"BothEveryStepsAndEveryTime",
     {{"[output]", "every_steps = 3\nevery_time = 0.1\n"}},
     "output.every_time",
     "every_time",
     "at most one of every_steps and every_time"},
    {"PairWithoutLaws", {{"[[pairs]]", kPair}}, "pairs[0].friction", "", "at least one of friction and restitution"},
    {"PairGivenTwice",
     {{"[[pairs]]", kPair + "friction = 0.1\n"},
      {"[[pairs]] # 2", "materials = [ \"granite\", \"granite\" ]\nfriction = 0.2\n"}},
     "pairs[1].materials",
     "[ \"granite\"",
     "is already given at"},
    // references
    {"UnknownShapeReference",
     {{"[[particles]]", "shape = \"cub\"\nmaterial = \"granite\"\nposition = [0, 0, 0]\n"}},
     "particles[0].shape",
     "\"cub\"",
     "no shape \"cub\"; the shapes are: cube"},
    {"UnknownGenerateMaterial",
     {{"[[generate]]", "shape = \"cube\"\nmaterial = \"basalt\"\ncount = 1\nlo = [0, 0, 0]\nhi = [1, 1, 1]\n"}},
     "generate[0].material",
     "basalt",
     "no material \"basalt\"; the materials are: granite"},
    {"UnknownWallMaterial",
     {{"[walls.floor]", "point = [0, 0, 0]\nnormal = [0, 0, 1]\nmaterial = \"steel\"\n"}},
     "walls.floor.material",
     "steel",
     "no material \"steel\""},
    {"UnknownPairMaterial",
     {{"[[pairs]]", "materials = [\"granite\", \"steel\"]\nfriction = 0.1\n"}},
     "pairs[0].materials",
     "steel",
     "no material \"steel\""},
    // probes
    {"ProbeOutOfRange",
     {{"[output]", "probes = [0, 1]\n"}},
     "output.probes",
     "probes",
     "entry 1: gid 1 is out of range, expected an integer in [0, 0] (the deck has 1 particles)"},
    {"ProbeNegative", {{"[output]", "probes = [-1]\n"}}, "output.probes", "probes", "entry 0: expected an array"},
    {"ProbeDuplicate",
     {{"[output]", "probes = [0, 0]\n"}, {"[[generate]]", kBlock}},
     "output.probes",
     "probes",
     "entry 1: gid 0 is listed twice"},
};

INSTANTIATE_TEST_SUITE_P(Deck, RunConfigErrorTest, ::testing::ValuesIn(kErrorCases),
                         [](const auto &p) { return p.param.name; });

} // namespace
