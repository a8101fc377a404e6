#pragma once
// Internal to src/io: the XDMF index of the snapshots (DIR/snapshots.xmf) and what it needs to
// know of each snapshot file: its time, its step and the extents of its grids. The index is
// rebuilt whole from these entries at every snapshot; no HDF5 data is copied into it.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "polydem/core/config.hpp"

namespace polydem::io::xdmf {

/// The grids of one snapshot, in index order.
enum Grid { Particles = 0, Centres = 1, Walls = 2 };
constexpr int n_grids = 3;

/// The extents of one grid: its points (geometry rows) and its cells (topology rows).
struct Extent {
  std::uint64_t points = 0, cells = 0;
};

/// One snapshot: what the index lists of it.
struct Entry {
  int index = 0;
  Real time = 0;
  std::int64_t step = 0;
  std::array<Extent, n_grids> grid{};
};

/// "snap_000042.h5": the file name of snapshot `index` (at least 6 digits).
std::string file_name(int index);

/// The XDMF 3 text listing `entries` (ascending index and time), the HDF5 paths relative to the
/// index's folder: "snapshots/snap_NNNNNN.h5:/group/dataset".
std::string index_text(const std::vector<Entry> &entries);

/// Writes index_text(entries) to `path` + ".tmp" and renames it onto `path`.
void write_index(const std::string &path, const std::vector<Entry> &entries);

/// The entry of the existing snapshot file `path` (snapshot `index`), re-read from its root
/// attributes time and step and the extents of its datasets. Throws polydem::Error naming it.
Entry read_entry(const std::string &path, int index);

} // namespace polydem::io::xdmf
