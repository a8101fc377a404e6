#pragma once
// Checkpoint files, DIR/checkpoints/ckpt_<step>.h5: the complete state of a run between two steps,
// from which `polydem restart` continues it bitwise (docs/output.md "Checkpoints",
// docs/architecture.md "Checkpoints").
//
// Layout (n bodies, m contacts, w walls, rows sorted by gid / contact key, so the file is the same
// for any number of ranks):
//   root attributes  format = "polydem-checkpoint-2", version (the code), deck (resolved deck
//                    text), kind ("run" or "ballast"), step (int64), time (s), ranks (int64, the
//                    ranks that wrote it: informative, not checksummed), checksum (16 hex digits)
//   /bodies          gid (n,) int64, shape (n,) int32, scale (n,), mass (n,) kg, position,
//                    velocity, angular_velocity, force, torque, position_at_build (n, 3),
//                    quaternion (n, 4: w x y z)
//   /contacts        gid (m, 2) int64 (a < b; a wall is −1 − its index), kind (m, 2) int32,
//                    feature (m, 2) int32, tangential_force (m, 3) N on a, age (m,) int64 steps,
//                    lever (m, 3) m (contact point minus a's centre, world frame)
//   /walls           point, point_at_build (w, 3) m
//   /templates       name (t,) strings, radius (t,) m, vertex_offsets (t + 1,) int64,
//                    vertices (v, 3) m (the World's templates, principal frame)
//   /state           one float64 attribute per driver quantity (cadences, output cursors, the
//                    per-cycle analysis; Checkpoint::scalars)
// The checksum is the sum (mod 2⁶⁴) over every row of every dataset and every attribute but
// `ranks` and `checksum` of a 64-bit hash of (object name, row index, row values as int64 or
// float64): independent of the rank count and the row order of the writers, verified on read.
//
// Writing is collective (parallel HDF5, every rank its rows) with the metadata added by rank 0
// after the collective close (parallel HDF5 1.10 cannot write variable-length strings
// collectively), then published atomically: path.tmp is synced and renamed onto path, and the
// directory synced. A failure on any rank throws the same polydem::Error on every rank naming the
// path, and leaves no temporary behind and every other file untouched.

#include <string>
#include <utility>
#include <vector>

#include "polydem/core/quat.hpp"
#include "polydem/interactions/contact_history.hpp"
#include "polydem/io/packing_file.hpp"
#include "polydem/parallel/comm.hpp"

namespace polydem::io {

struct CheckpointBody {
  Gid gid = 0;
  int shape = 0;
  Real scale = 1, mass = 0;
  Vec3 x{0, 0, 0};
  Quat q = Quat::identity();
  Vec3 v{0, 0, 0}, omega{0, 0, 0}, force{0, 0, 0}, torque{0, 0, 0};
  Vec3 x_at_build{0, 0, 0};
};

struct Checkpoint {
  std::string version, deck, kind;
  Real time = 0;
  std::int64_t step = 0;
  std::int64_t ranks = 1;                                    ///< read only: the ranks that wrote it
  std::vector<CheckpointBody> bodies;                        ///< written: this rank's; read: all, by gid
  std::vector<interactions::ContactHistory::Entry> contacts; ///< written: this rank's; read: all, by key
  std::vector<Vec3> wall_points, wall_points_at_build;
  std::vector<PackedTemplate> templates;
  std::vector<std::pair<std::string, double>> scalars; ///< driver state, names unique
  std::string checksum;                                ///< read only: as stored and verified

  /// The scalar `name`; throws polydem::Error naming it when absent.
  double scalar(const std::string &name) const;
};

/// Collective over `comm`: writes `mine` (every rank its bodies and contacts; the rest rank 0's)
/// to `path` as described above. Returns the checksum.
std::string write_checkpoint(const parallel::Comm &comm, const std::string &path, const Checkpoint &mine);

/// Reads a whole checkpoint (by one process; every rank of a restart reads it) and verifies its
/// checksum. Throws polydem::Error naming the path and what is wrong: missing, not HDF5 (a
/// truncated file), a missing or malformed object, or a checksum that does not match.
Checkpoint read_checkpoint(const std::string &path);

/// Copies the file `from` to `to` atomically (to.tmp, synced, renamed); throws naming both.
void copy_published(const std::string &from, const std::string &to);

} // namespace polydem::io
