#pragma once
// RunConfig: a `polydem run` deck as typed values (docs/input.md documents every key). The reader
// checks types, ranges, unknown keys and names that refer to each other (a particle's shape and
// material must exist); geometric checks that need the built shapes (overlapping explicit
// particles, particles outside the domain) are the simulation set-up's, which reports them with the
// particle's `where`. All values SI.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "polydem/core/quat.hpp"
#include "polydem/laws/material.hpp"

namespace polydem::io {

enum class ShapeKind { Sphere, Box, Tetrahedron, Octahedron, Icosahedron, Points, Voronoi };

struct ShapeSpec {
  std::string name;
  ShapeKind kind = ShapeKind::Sphere;
  Real radius = 0;          ///< dilation radius r (m); a sphere's radius; voronoi: radius_fraction · diameter
  Vec3 size{0, 0, 0};       ///< box: edge lengths of the core along x, y, z (m)
  Real edge = 0;            ///< tetrahedron / octahedron / icosahedron: core edge length (m)
  std::vector<Vec3> points; ///< points: the core is their convex hull (m)
  // voronoi: `count` stones of equivalent diameter `diameter`, dilated by radius_fraction · diameter.
  int count = 0;
  std::uint64_t seed = 1;
  Real diameter = 0;
  Real radius_fraction = 0.05;
  std::string where; ///< "file:line:col: shapes.name" for messages
};

/// How a body moves.
enum class Motion {
  Free,     ///< integrated from forces and torques
  Fixed,    ///< never moves
  Velocity, ///< moves with its prescribed (constant) velocity and angular velocity
  Axis      ///< translates along `axis` only (force component along it), no rotation
};

struct ParticleSpec {
  std::string shape, material;
  Vec3 position{0, 0, 0};
  Quat orientation = Quat::identity();               ///< body (principal) frame -> world
  Vec3 velocity{0, 0, 0}, angular_velocity{0, 0, 0}; ///< world frame (m/s, rad/s)
  Motion motion = Motion::Free;
  Vec3 axis{0, 0, 1}; ///< Motion::Axis: unit
  std::string where;
};

/// `count` particles on a lattice filling the box [lo, hi], random orientations and velocities
/// (|v| uniform in [0, speed], direction uniform), from a Philox stream keyed by (seed, gid).
/// A voronoi shape name cycles through its stones.
struct GenerateSpec {
  std::string shape, material;
  int count = 0;
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};
  std::uint64_t seed = 1;
  Real speed = 0;
  std::string where;
};

/// Infinite plane {x : normal·(x − point) ≥ 0 inside}, optionally moving with a constant velocity.
struct WallSpec {
  std::string name, material;
  Vec3 point{0, 0, 0}, normal{0, 0, 1}; ///< normal unit (the reader normalises it)
  Vec3 velocity{0, 0, 0};
  std::string where;
};

/// Explicit laws for a pair of materials instead of the mixing rules.
struct PairOverride {
  std::string a, b;
  Real friction = -1, restitution = -1; ///< < 0: from the mixing rule
  std::string where;
};

struct DomainSpec {
  Vec3 lo{0, 0, 0}, hi{1, 1, 1};
  std::array<bool, 3> periodic{false, false, false};
};

struct TimeSpec {
  Real dt = 0;          ///< explicit step (s); 0 when dt_fraction is given
  Real dt_fraction = 0; ///< step as a fraction of the critical step; 0 when dt is given
  Real end_time = 0;    ///< s; 0 when steps is given
  std::int64_t steps = 0;
};

struct ContactSpec {
  Real skin = 0; ///< Verlet skin ε (m); 0: skin_fraction of the smallest bounding radius
  Real skin_fraction = 0.2;
  /// > 0: ε = skin_safety · v_max · dt · skin_steps (the seed's velocity-based choice, v_max the
  /// fastest initial speed); only a way to choose ε, the ε/2 rebuild rule still keeps the list complete
  std::int64_t skin_steps = 0;
  Real skin_safety = 1.5;
  Real parallel_tol = 1e-2; ///< detector's angular tolerance (rad)
  bool reference_detector = false;
};

/// [parallel]: how the domain is shared among MPI ranks (ignored on one rank; results never
/// depend on it, only speed does).
struct ParallelSpec {
  std::string partitioner = "metis";   ///< "metis" | "bisection"
  Real rebalance_threshold = 1.2;      ///< repartition when max/mean cost exceeds this …
  std::int64_t rebalance_every = 1000; ///< … at a neighbour-list build at least this many steps after the last
};

struct OutputSpec {
  std::int64_t every_steps = 0; ///< series cadence in steps (1 = every step); 0 when every_time is given
  Real every_time = 0;          ///< series cadence in simulated seconds
  std::vector<Gid> probes;      ///< gids whose state the series records
  Real thermo_seconds = 2;      ///< wall-clock seconds between thermo lines
  Real snapshot_every = 0;      ///< ParaView snapshots every this many simulated seconds (0: none)
};

/// [checkpoint]: when a run writes DIR/checkpoints/ckpt_<step>.h5 (also at the end and on
/// SIGTERM / SIGUSR1 / --walltime; docs/output.md "Checkpoints").
struct CheckpointSpec {
  Real every_time = 0;     ///< simulated seconds between checkpoints (0: not by simulated time)
  Real every_minutes = 30; ///< wall-clock minutes between checkpoints (0: not by the clock)
  int keep = 3;            ///< the newest this many are kept
};

/// [ballast]: graded Voronoi stones (docs/ballast.md). The gradation is a shipped table named by
/// `gradation`, or a table given as `sieve` (m) and `passing` (mass fractions); the sim resolves
/// and checks it. A stone's size d is the square-mesh opening it passes (scenario/ballast_stones.hpp);
/// `shapes` templates are reused with per-stone scales.
struct BallastSpec {
  std::string material;
  std::string gradation;            ///< a shipped table's name; empty when sieve/passing are given
  std::string band = "mid";         ///< of a shipped table: "mid", "coarse" or "fine" (its band's limits)
  std::vector<Real> sieve, passing; ///< m, fractions
  int count = 0;                    ///< stones generated (before trimming to the bed thickness)
  int shapes = 50;                  ///< Voronoi templates K
  std::uint64_t seed = 1;
  Real radius_fraction = 0.05; ///< relative dilation: r = fraction · equivalent diameter
  Real radius = 0;             ///< > 0: absolute dilation r (m), the same for every stone
  Vec3 stretch{1, 1, 1};       ///< the Voronoi cells' x, y, z stretched by these before sizing
  std::string where;           ///< "file:line:col: ballast"
};

/// [packing]: deposition under gravity, levelling, quasi-static criterion.
struct PackingSpec {
  Real thickness = 0;           ///< target bed thickness above the floor (m)
  Real friction = -1;           ///< friction during deposition (< 0: the ballast material's)
  Real stiffness_factor = 0.01; ///< shear modulus during deposition = factor · G
  Real drag = 5;                ///< viscous drag during deposition (1/s)
  Real dt_fraction = 0.5;       ///< of the deposition's critical step
  Real max_speed = 0.01;        ///< quasi-static: fastest stone below this (m/s)
  Real max_ke = 1e-6;           ///< and kinetic energy per stone below this (J)
  Real max_time = 10;           ///< give up after this much simulated time per stage (s)
  Real max_relax_time = 0.5;    ///< the same for the relaxation at the deck's stiffness (s; its steps are small)
  std::string where;
};

/// [sleeper]: a rigid box on the bed, moving along z only.
struct SleeperSpec {
  Vec3 size{0.3, 0.3, 0.15}; ///< m; a size at least the periodic length spans that axis (an endless prism)
  Real mass = 34;            ///< kg
  std::string material;
  Real radius = 0.005; ///< dilation radius of its edges (m)
  Real gap = 0.001;    ///< placed this far above the highest stone under it (m)
  std::string where;
};

/// [load]: the harmonic load on the sleeper's top, after a ramp 0 → F_min and a settling period:
/// F(t) = F_min + (F_max − F_min)(1 − cos 2πf(t − t0))/2 for t ≥ t0 = ramp + settle.
struct LoadSpec {
  Real min = 0, max = 0, frequency = 0; ///< N, N, Hz
  Real ramp = 0.05, settle = 0.05;      ///< s
  std::int64_t cycles = 0;              ///< the run ends after this many cycles, or
  Real duration = 0;                    ///< after this much cyclic loading (s)
  std::string where;
};

struct RunConfig {
  std::string file;     ///< the deck's path
  std::string resolved; ///< the resolved deck (after --set overrides) as TOML text
  std::vector<laws::Material> materials;
  std::vector<PairOverride> pairs;
  std::vector<ShapeSpec> shapes;
  std::vector<ParticleSpec> particles; ///< explicit, gids 0, 1, ... in deck order
  std::vector<GenerateSpec> generate;  ///< after the explicit ones, gids continuing
  std::vector<WallSpec> walls;
  DomainSpec domain;
  Vec3 gravity{0, 0, 0};
  TimeSpec time;
  ContactSpec contact;
  ParallelSpec parallel;
  OutputSpec output;
  CheckpointSpec checkpoint;
  // A ballast deck (docs/ballast.md): stones from [ballast], packed by [packing], loaded by
  // [sleeper] and [load]. It has no [[particles]] or [[generate]]; its [time] has no end/steps
  // when [load] gives the duration.
  std::optional<BallastSpec> ballast;
  std::optional<PackingSpec> packing;
  std::optional<SleeperSpec> sleeper;
  std::optional<LoadSpec> load;
};

/// Reads a deck; throws polydem::Error naming file:line:col, the key and what was expected.
RunConfig read_run_config(const std::string &file, const std::vector<std::string> &overrides = {});
/// The same from deck text (a checkpoint's resolved deck); `name` stands for the file in messages.
RunConfig read_run_config_text(const std::string &name, const std::string &text);

} // namespace polydem::io
