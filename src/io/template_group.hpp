#pragma once
// Internal to src/io: the /templates group (name, radius, vertex_offsets, vertices; layout in
// packing_file.hpp) that packing.h5 and the checkpoints share.

#include <string>
#include <vector>

#include "h5_reader.hpp"
#include "polydem/io/packing_file.hpp"

namespace polydem::io {

void write_templates(const h5::Handle &file, const std::string &path, const std::vector<PackedTemplate> &templates);
/// Reads and checks /templates (the CSR offsets for consistency).
std::vector<PackedTemplate> read_templates(const h5::Reader &r);

} // namespace polydem::io
