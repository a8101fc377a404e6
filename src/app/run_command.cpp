#include "run_command.hpp"

#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "polydem/core/error.hpp"
#include "polydem/parallel/comm.hpp"
#include "polydem/sim/ballast.hpp"
#include "polydem/sim/run.hpp"

namespace polydem::app {

namespace {

/// `polydem run` and `polydem pack` share their options; both run on the ranks of MPI_COMM_WORLD.
CLI::App *add_deck_command(CLI::App &app, const char *name, const char *help,
                           int (*driver)(const sim::RunOptions &, std::ostream &),
                           const std::shared_ptr<sim::RunOptions> &opt) {
  CLI::App *cmd = app.add_subcommand(name, help);
  cmd->add_option("deck", opt->deck, "the deck file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--set", opt->overrides, "override a deck value: dotted.key=value (TOML syntax), repeatable");
  cmd->add_option("-o,--output", opt->out_dir, "output directory (default out/<deck name>)");
  cmd->callback([opt, driver] {
    opt->version = std::string("polydem ") + POLYDEM_VERSION + " (" + POLYDEM_GIT_HASH + ")";
    opt->comm = parallel::Comm::world();
    const int rc = driver(*opt, std::cout);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
  return cmd;
}

} // namespace

void add_run_command(CLI::App &app) {
  auto run = std::make_shared<sim::RunOptions>();
  CLI::App *cmd =
      add_deck_command(app, "run", "run a simulation deck (TOML, docs/input.md, docs/ballast.md)", &sim::run_deck, run);
  cmd->add_option("--packing", run->packing, "a ballast deck: start from this packing.h5 (polydem pack)")
      ->check(CLI::ExistingFile);
  add_deck_command(app, "pack", "pack a ballast deck's bed into DIR/packing.h5 (docs/ballast.md)", &sim::pack_deck,
                   std::make_shared<sim::RunOptions>());
}

} // namespace polydem::app
