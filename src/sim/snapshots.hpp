#pragma once
// ParaView snapshots of a run every T simulated seconds ([output] snapshot_every; io/snapshot_writer.hpp):
// every rank gathers, rank 0 writes DIR/snapshots/ and DIR/snapshots.xmf (private to sim).

#include <filesystem>
#include <optional>

#include "checkpointing.hpp"
#include "polydem/io/snapshot_writer.hpp"
#include "polydem/sim/world.hpp"

namespace polydem::sim::detail {

class Snapshots {
public:
  /// every = 0: none. Resumed: continues the checkpoint's count and cadence.
  Snapshots(const World &w, Real every, const std::filesystem::path &dir, const io::Checkpoint *resumed);
  /// Writes a snapshot when one is due (collective).
  void maybe(const World &w);
  void save(Scalars &s) const;

private:
  Real every_, next_ = 0;
  int count_ = 0;
  std::optional<io::SnapshotWriter> writer_; ///< rank 0
  std::vector<io::SnapshotShape> shapes_;
};

} // namespace polydem::sim::detail
