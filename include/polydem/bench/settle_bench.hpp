#pragma once
// The engine benchmark behind `polydem bench settle`: a settling bed of ballast-like Voronoi
// sphero-polyhedra (30 mm equivalent diameter, 20 distinct stones, dilation 5 %) in a box periodic
// in x and y on a floor wall, under gravity with friction and damping. The stones start
// unrotated on a lattice of their principal-frame boxes (1 % apart), falling at 1 m/s plus a
// random velocity (|v| ≤ 0.5 m/s), in about three layers, so that after the warm-up (30 000
// steps, 45 ms) they collide with each other and the floor throughout; the next `steps` are timed. dt = 0.2 × the
// critical step (sim/setup.hpp).

#include <array>
#include <cstdint>

#include "polydem/sim/world.hpp"

namespace polydem::bench {

struct SettleBenchOptions {
  int particles = 1000;
  int warmup = 30000;
  int steps = 2000;
  std::uint64_t seed = 1;
};

struct SettleBenchResult {
  int particles = 0, steps = 0;
  double seconds = 0; ///< wall time of the timed steps
  double particle_steps_per_second = 0;
  double contacts_per_particle = 0; ///< at the end
  double neighbour_builds = 0;      ///< during the timed steps
  std::array<double, static_cast<int>(sim::Phase::Count)> phase_seconds{};
};

SettleBenchResult run_settle_bench(const SettleBenchOptions &opt);

} // namespace polydem::bench
