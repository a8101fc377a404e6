#pragma once
// From a deck's RunConfig to a started World: shapes (Voronoi groups become `count` templates),
// materials and pair overrides, explicit then generated particles (gids in that order), walls, the
// time step and the Verlet skin. Impossible set-ups — a particle outside the domain, two particles
// overlapping, a particle touching a wall, a generate box too small for its count — throw
// polydem::Error naming the deck location of the particles involved. Nothing is written.
//
// Critical time step (docs/theory.md §11): Δt_c = min(Δt_R, Δt_H) over the free particles, with
//   Δt_R = π R √(ρ/G) / (0.1631 ν + 0.8766)   (R the volume-equivalent radius; Rayleigh)
//   Δt_H = T_H / π = 2 √(m* / k),  k = (3/2) k_H √(R_c δ),  m* = m/2, δ = ρ, R_c = max(2ρ, R)
// Δt_H is the explicit-Verlet stability limit 2/ω of the stiffest contact a particle may reach
// (overlap equal to its dilation radius ρ, the face–face rule's radius bounded by R).

#include <memory>
#include <string>
#include <vector>

#include "polydem/io/run_config.hpp"
#include "polydem/parallel/comm.hpp"
#include "polydem/sim/world.hpp"

namespace polydem::sim {

struct TimeStepReport {
  Real dt = 0, critical = 0, rayleigh = 0, hertz = 0;
  bool above_critical = false; ///< an explicit dt exceeds the critical step
};

struct Setup {
  std::unique_ptr<World> world;
  TimeStepReport time_step;
  std::int64_t steps = 0;               ///< steps to run
  std::vector<std::string> shape_names; ///< per template id ("stone#3" for Voronoi groups)
  std::vector<std::string> material_names;
};

/// Builds and starts the World (start() computes the first forces) on the ranks of `comm`
/// (every rank builds the same set-up; start() keeps each rank's share).
/// With `resume`, restarts the World from that state instead of starting it.
Setup build_setup(const io::RunConfig &cfg, const parallel::Comm &comm = {}, const DynamicState *resume = nullptr);

/// The deck's [parallel] table as the World's domain options (throws naming a bad partitioner).
DomainOptions domain_options(const io::ParallelSpec &p);

/// The critical step of the free bodies of an unstarted or started World (see above).
TimeStepReport critical_time_step(const World &w);

} // namespace polydem::sim
