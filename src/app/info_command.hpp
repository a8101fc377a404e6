#pragma once
// `polydem info FILE [--deck]`: what a polydem HDF5 file holds (io::describe_file), as aligned
// "key: value" lines; with --deck also the resolved deck stored in it. Exits 1 with an error
// naming the file when it is missing, not HDF5, not a polydem file, or damaged (not usable).

namespace CLI {
class App;
}

namespace polydem::app {

/// Registers the `info` subcommand on `app`.
void add_info_command(CLI::App &app);

} // namespace polydem::app
