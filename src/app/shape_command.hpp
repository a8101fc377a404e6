#pragma once
// `polydem shape`: mass properties of one sphero-polyhedron whose core is the convex hull of the
// points in a vertex file (one `x y z` per line), dilated by --radius, at uniform --density.

#include <string>
#include <vector>

#include "polydem/core/vec3.hpp"

namespace CLI {
class App;
}

namespace polydem::app {

/// Registers the `shape` subcommand on `app`.
void add_shape_command(CLI::App &app);

/// Reads a vertex file: one `x y z` per line; blank lines and lines starting with '#' are skipped.
/// Throws polydem::Error naming FILE:LINE for a malformed line, and for a missing or empty file.
std::vector<Vec3> read_vertex_file(const std::string &path);

} // namespace polydem::app
