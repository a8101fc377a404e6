#include "run_command.hpp"

#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "polydem/core/error.hpp"
#include "polydem/sim/run.hpp"

namespace polydem::app {

namespace {

/// The number of processes of an mpirun/srun launch (1 when not launched in parallel).
int launched_ranks() {
  for (const char *var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "SLURM_NTASKS"})
    if (const char *v = std::getenv(var)) {
      const int n = std::atoi(v);
      if (n > 1) return n;
    }
  return 1;
}

} // namespace

void add_run_command(CLI::App &app) {
  auto opt = std::make_shared<sim::RunOptions>();
  CLI::App *cmd = app.add_subcommand("run", "run a simulation deck (TOML, docs/input.md)");
  cmd->add_option("deck", opt->deck, "the deck file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--set", opt->overrides, "override a deck value: dotted.key=value (TOML syntax), repeatable");
  cmd->add_option("-o,--output", opt->out_dir, "output directory (default out/<deck name>)");
  cmd->callback([opt] {
    // Until domain decomposition exists, N copies would run the same serial job into one directory.
    if (const int ranks = launched_ranks(); ranks > 1)
      throw Error(fmt::format("polydem run is serial in this version but was launched on {} processes; run it "
                              "without mpirun (or with -n 1) — domain decomposition over MPI ranks comes next",
                              ranks));
    opt->version = std::string("polydem ") + POLYDEM_VERSION + " (" + POLYDEM_GIT_HASH + ")";
    const int rc = sim::run_deck(*opt, std::cout);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

} // namespace polydem::app
