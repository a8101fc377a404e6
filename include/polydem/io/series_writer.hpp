#pragma once
// SeriesWriter: the time series of a run, DIR/series.h5 (layout: docs/output.md). One row per
// append() in every row dataset: step, time, contact count, kinetic energies, the largest
// overlap, the contact census, the full state of a fixed list of probe particles and, for a
// sleeper run, the sleeper's state. One row per append_cycle() in the /cycles datasets. The file
// is flushed (H5Dflush of each dataset written, then H5Fflush) after every append, so a run
// killed between appends leaves a readable file holding every row appended so far. Written by
// one process with the default (sec2) driver; the caller gathers the probes' states onto that
// process.
//
// Layout in short: root datasets step, time, n_contacts, ke_trans, ke_rot, max_overlap, shape
// (n,); group /probes with gid (p,) and position, velocity, angular_velocity, force, torque
// (n,p,3), quaternion (n,p,4: w x y z). /probes and /probes/gid always exist; the (n,p,...)
// datasets exist only when p > 0 (HDF5 chunks cannot have a zero extent). Group /contacts
// (always): vertex_edge, edge_edge, vertex_face, face_face (n,) int64, coordination (n,).
// Group /sleeper (only when constructed with a SleeperInfo): load, z, velocity, bed_force,
// settlement (n,), attributes frequency, load_min, load_max, cyclic_start, mass. Group /cycles
// (always, m rows): cycle (int64), t_start, t_end, stiffness, permanent, peak, trough. Root
// attributes: format = "polydem-series-1", deck (the resolved deck text); every dataset has
// `units`. NaN values are stored as they are.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "polydem/core/quat.hpp"
#include "polydem/io/cycle_row.hpp"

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

/// The state of the loaded sleeper at one row.
struct SleeperState {
  Real load = 0;       ///< applied load (N)
  Real z = 0;          ///< vertical position of the sleeper (m)
  Real velocity = 0;   ///< vertical velocity (m/s)
  Real bed_force = 0;  ///< vertical force of the ballast bed on the sleeper (N)
  Real settlement = 0; ///< mm; NaN before the cyclic loading starts
};

/// The sleeper's loading, written once as attributes of /sleeper.
struct SleeperInfo {
  Real frequency = 0;              ///< Hz
  Real load_min = 0, load_max = 0; ///< N
  Real cyclic_start = 0;           ///< time the cyclic loading starts (s)
  Real mass = 0;                   ///< kg
};

/// Contacts by kind of contact feature pair, and the mean coordination number.
struct ContactCensus {
  std::int64_t vertex_edge = 0, edge_edge = 0, vertex_face = 0, face_face = 0;
  Real coordination = 0;
};

struct SeriesRecord {
  std::int64_t step = 0;
  Real time = 0; ///< s
  std::int64_t n_contacts = 0;
  Real ke_trans = 0, ke_rot = 0, max_overlap = 0; ///< J, J, m
  std::vector<ProbeState> probes;                 ///< the writer's probe gids, in the same order
  ContactCensus census;
  std::optional<SleeperState> sleeper; ///< set exactly when the writer has a sleeper
};

class SeriesWriter {
public:
  /// Creates (truncates) `path`, writing the probe gids (distinct) and `deck_text`; with
  /// `sleeper`, also the /sleeper group and its attributes. Throws polydem::Error naming the
  /// path when the file cannot be created.
  /// Where a restarted run continues an existing series file: its first `rows` rows and
  /// `cycles` cycle rows are kept (the rest cut off), the next appends follow them.
  struct Continue {
    std::int64_t rows = 0, cycles = 0;
  };
  /// With `from`, continues the existing file at `path` instead (written by a writer constructed
  /// with the same probes and sleeper; deck_text is then not written again). Throws naming the
  /// path when it cannot be opened or holds fewer rows.
  SeriesWriter(const std::string &path, std::vector<Gid> probes, const std::string &deck_text,
               std::optional<SleeperInfo> sleeper = std::nullopt, std::optional<Continue> from = std::nullopt);
  /// Appends one row to every row dataset and flushes. Throws polydem::Error, before writing
  /// anything, when r.probes do not hold exactly the writer's gids in its order, or when
  /// r.sleeper is set and the writer has no sleeper or the other way round.
  void append(const SeriesRecord &r);
  /// Appends one row to the /cycles datasets and flushes.
  void append_cycle(const CycleRow &c);
  /// Rows appended so far by append().
  std::int64_t size() const;
  /// Rows appended so far by append_cycle().
  std::int64_t cycles() const;
  /// Whether the writer was constructed with a SleeperInfo.
  bool has_sleeper() const;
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
