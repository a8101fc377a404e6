#pragma once
// `polydem voronoi`: random Voronoi shapes (geometry::voronoi_shapes) and their Zingg statistics
// (geometry::shape_stats), as a table or as JSON.

namespace CLI {
class App;
}

namespace polydem::app {

/// Registers the `voronoi` subcommand on `app`.
void add_voronoi_command(CLI::App &app);

} // namespace polydem::app
