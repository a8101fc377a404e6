#pragma once
// What `polydem run` prints: the banner (version, deck, set-up summary, dt vs the critical step,
// the resolved deck), thermo lines (step, t, % done, steps/s, ETA, contacts, kinetic energies,
// max δ/r) and the end-of-run table of phase times.

#include <string>

#include "polydem/io/run_config.hpp"
#include "polydem/sim/run.hpp"
#include "polydem/sim/setup.hpp"
#include "run_log.hpp"

namespace polydem::sim {

void print_banner(RunLog &log, const RunOptions &opt, const io::RunConfig &cfg, const Setup &setup,
                  const std::string &dir);
void print_thermo_header(RunLog &log);
/// The rate and ETA count the steps since first_step (the run's, or its restart's, first).
void print_thermo(RunLog &log, const World &w, std::int64_t first_step, std::int64_t total_steps, double wall_seconds);
/// Phase times per step of the steps since first_step, and particle-steps/s over them.
void print_phase_table(RunLog &log, const World &w, std::int64_t first_step, double output_seconds,
                       double wall_seconds);

} // namespace polydem::sim
