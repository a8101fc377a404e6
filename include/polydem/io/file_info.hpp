#pragma once
// describe_file: what a polydem HDF5 file holds, for `polydem info FILE` (docs/output.md,
// section "polydem info"). The kind is told by the root attribute `format`:
//   polydem-checkpoint-2  step, time, bodies, contacts, walls, templates, kind, version, ranks,
//                         checksum and whether it verifies (read_checkpoint), the state scalars
//   polydem-packing-1     stones, templates, material, box, the deposition report; read_packing's
//                         checks
//   polydem-snapshot-1    time, step, particles, triangles, walls
//   polydem-series-1      rows, time range, probes, sleeper, cycles
//   polydem-final-1       step, time, particles
// The fields are read one by one, each on its own, so a damaged file still shows what can be
// read: a field that cannot be read has the value "unreadable: <why>", and the file is then not
// usable. A checkpoint is usable only when read_checkpoint reads it whole and its checksum
// matches; a packing only when read_packing accepts it. Reads only (the default sec2 driver, one
// process); the file is never changed.

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace polydem::io {

struct FileInfo {
  std::string format; ///< the root attribute `format`, e.g. "polydem-checkpoint-2"
  std::string kind;   ///< the same in words: "checkpoint", "packing", "snapshot", "series", "final state"
  /// What it holds, in display order: (name, value with its units), e.g. ("time", "0.125 s").
  std::vector<std::pair<std::string, std::string>> fields;
  std::optional<std::string> deck; ///< the resolved deck stored in it; none for a snapshot or an unreadable one
  bool usable = true;              ///< false when anything could not be read or did not check
  std::string problem;             ///< when not usable: the first failure, naming the file
};

/// Describes the polydem file `path`. Throws polydem::Error "<path>: does not exist", "<path>: is
/// not an HDF5 file", "<path>: is an HDF5 file that HDF5 cannot open (truncated or damaged?)..."
/// or "<path>: not a polydem file (format attribute ...)" when there is nothing to describe; a
/// polydem file that is damaged is described, with usable = false.
FileInfo describe_file(const std::string &path);

} // namespace polydem::io
