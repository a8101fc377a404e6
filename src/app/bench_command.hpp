#pragma once
// `polydem bench narrowphase`: ns per pair of the reference and fast narrow-phase detectors
// (bench::run_narrowphase_bench), as a table or as JSON.

namespace CLI {
class App;
}

namespace polydem::app {

/// Registers the `bench` subcommand (with its `narrowphase` subcommand) on `app`.
void add_bench_command(CLI::App &app);

} // namespace polydem::app
