#include "run_command.hpp"

#include <iostream>
#include <memory>

#include "polydem/sim/run.hpp"

namespace polydem::app {

void add_run_command(CLI::App &app) {
  auto opt = std::make_shared<sim::RunOptions>();
  CLI::App *cmd = app.add_subcommand("run", "run a simulation deck (TOML, docs/input.md)");
  cmd->add_option("deck", opt->deck, "the deck file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--set", opt->overrides, "override a deck value: dotted.key=value (TOML syntax), repeatable");
  cmd->add_option("-o,--output", opt->out_dir, "output directory (default out/<deck name>)");
  cmd->callback([opt] {
    opt->version = std::string("polydem ") + POLYDEM_VERSION + " (" + POLYDEM_GIT_HASH + ")";
    const int rc = sim::run_deck(*opt, std::cout);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

} // namespace polydem::app
