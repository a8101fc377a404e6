#pragma once
// `polydem run DECK [--set key=value]... [-o DIR]`

#include <CLI/CLI.hpp>

namespace polydem::app {

void add_run_command(CLI::App &app);

} // namespace polydem::app
