#pragma once
// SeriesWriter: the time series of a run, DIR/series.h5 (layout: docs/output.md). One row per
// append() in every dataset: step, time, contact count, kinetic energies, the largest overlap
// and the full state of a fixed list of probe particles. The file is flushed (H5Fflush) after
// every append, so a run killed between appends leaves a readable file holding every row
// appended so far. Written by one process with the default (sec2) driver; the caller gathers
// the probes' states onto that process.
//
// Layout in short: root datasets step, time, n_contacts, ke_trans, ke_rot, max_overlap, shape
// (n,); group /probes with gid (p,) and position, velocity, angular_velocity, force, torque
// (n,p,3), quaternion (n,p,4: w x y z). /probes and /probes/gid always exist; the (n,p,...)
// datasets exist only when p > 0 (HDF5 chunks cannot have a zero extent). Root attributes:
// format = "polydem-series-1", deck (the resolved deck text); every dataset has `units`.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "polydem/core/quat.hpp"

namespace polydem::io {

struct ProbeState {
  Gid gid = 0;
  Vec3 x{0, 0, 0}; ///< position (m)
  Quat q = Quat::identity();
  Vec3 v{0, 0, 0};      ///< m/s
  Vec3 omega{0, 0, 0};  ///< angular velocity (rad/s)
  Vec3 force{0, 0, 0};  ///< N
  Vec3 torque{0, 0, 0}; ///< N·m
};

struct SeriesRecord {
  std::int64_t step = 0;
  Real time = 0; ///< s
  std::int64_t n_contacts = 0;
  Real ke_trans = 0, ke_rot = 0, max_overlap = 0; ///< J, J, m
  std::vector<ProbeState> probes;                 ///< the writer's probe gids, in the same order
};

class SeriesWriter {
public:
  /// Creates (truncates) `path`, writing the probe gids (distinct) and `deck_text`. Throws
  /// polydem::Error naming the path when the file cannot be created.
  SeriesWriter(const std::string &path, std::vector<Gid> probes, const std::string &deck_text);
  /// Appends one row to every dataset and flushes. Throws polydem::Error, before writing
  /// anything, when r.probes do not hold exactly the writer's gids in its order.
  void append(const SeriesRecord &r);
  /// Rows appended so far.
  std::int64_t size() const;
  /// Closes the file, throwing on failure; append() after close() throws. Optional: the
  /// destructor closes too, but cannot report a failure.
  void close();
  const std::string &path() const;

  ~SeriesWriter();
  SeriesWriter(SeriesWriter &&) noexcept;
  SeriesWriter &operator=(SeriesWriter &&) noexcept;
  SeriesWriter(const SeriesWriter &) = delete;
  SeriesWriter &operator=(const SeriesWriter &) = delete;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace polydem::io
