// The `polydem` executable: a thin CLI11 front end. Each subcommand lives in its own
// *_command.cpp, parses its options into a struct and calls the library; errors surface here.

#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "bench_command.hpp"
#include "polydem/core/error.hpp"
#include "run_command.hpp"
#include "shape_command.hpp"
#include "voronoi_command.hpp"

namespace {

constexpr const char *error_prefix = "polydem: error: ";

std::string failure_message(const CLI::App *, const CLI::Error &e) {
  return std::string(error_prefix) + e.what() + "\nRun with --help for more information.\n";
}

} // namespace

int main(int argc, char **argv) {
  CLI::App app{"polydem: DEM for sphero-polyhedra (convex core dilated by a sphere)", "polydem"};
  app.set_version_flag("--version", std::string("polydem ") + POLYDEM_VERSION + " (" + POLYDEM_GIT_HASH + ")");
  app.require_subcommand(1);
  app.failure_message(failure_message);
  polydem::app::add_shape_command(app);
  polydem::app::add_voronoi_command(app);
  polydem::app::add_bench_command(app);
  polydem::app::add_run_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError &e) {
    return e.get_exit_code(); // a subcommand's own status, already reported (polydem run: 2 = unstable)
  } catch (const CLI::ParseError &e) {
    return app.exit(e) == 0 ? 0 : 1;
  } catch (const polydem::Error &e) {
    std::cerr << error_prefix << e.what() << '\n';
    return 1;
  } catch (const std::exception &e) {
    std::cerr << error_prefix << "internal error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
