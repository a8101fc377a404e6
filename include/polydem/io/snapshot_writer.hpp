#pragma once
// SnapshotWriter: ParaView output (layout: docs/output.md § Snapshots). Every write() makes one
// HDF5 file DIR/snapshots/snap_NNNNNN.h5 (N = the snapshot index, 6 digits) and rewrites the
// XDMF 3 index DIR/snapshots.xmf that lists snapshots 0..N as a time series (a temporal
// collection of spatial collections of the grids "particles", "centres" and "walls").
//
// - particles: every core vertex of every body in world coordinates,
//   x_world = x + rotate(q, scale * vertex); each core face fan-triangulated (a face v0 v1 ... vm
//   gives (v0, vk, vk+1), k = 1 .. m-2, so the winding is kept); cell fields gid, shape_id,
//   velocity, contacts, radius (scale * dilation radius). The drawn surface is the core: the
//   dilation is not drawn, `radius` says how much it adds. A point or segment core (no faces)
//   gives points but no triangles.
// - centres: one point per body (Polyvertex) with position, velocity, angular_velocity, gid,
//   shape_id, contacts, radius.
// - walls: each wall plane as a quad (2 triangles) clipped to the box: an axis-aligned plane is
//   the box's face at the plane's position; any other plane is a square of side the box diagonal
//   centred at the projection of the box centre; cell field wall (the wall's index).
//
// Both files are written under a ".tmp" name and renamed into place, so neither is ever seen
// half-written by ParaView or a reader (no fsync: a crash of the machine may lose the last one).
// A grid with no elements (no triangles, no bodies, no walls) is left out of that snapshot's
// entry in the index (its datasets still exist, with a zero extent).
//
// Restart: a writer built with first_index = k re-reads the times, steps and dataset extents of
// snap_000000.h5 .. snap_(k-1).h5 from the files themselves (no side file: the snapshots are
// the record), so the index it writes lists 0..k-1 as before; a missing or unreadable one is an
// Error naming it. Snapshots with an index >= k left by an earlier run are overwritten as the
// run reaches them and are not listed before then.
//
// Written by one process with the default (sec2) driver; the caller gathers onto it. Times must
// increase strictly from one snapshot to the next (ParaView cannot tell equal times apart).
// Every failure throws polydem::Error naming the file.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "polydem/core/box.hpp"
#include "polydem/core/quat.hpp"

namespace polydem::io {

struct SnapshotShape {                 // one shape template, body frame (m)
  std::vector<Vec3> vertices;          // core vertices
  std::vector<std::vector<int>> faces; // core faces as vertex-index polygons (convex, any winding consistent), may be
                                       // empty for point/segment cores
  Real radius = 0;                     // dilation radius (m)
};

struct SnapshotBody {
  Gid gid = 0;
  int shape = 0;
  Real scale = 1;
  Vec3 x{0, 0, 0};
  Quat q = Quat::identity();
  Vec3 v{0, 0, 0}, omega{0, 0, 0};
  int contacts = 0; // force-bearing contacts on it
};

struct SnapshotWall {
  std::string name;
  Vec3 point{0, 0, 0}, normal{0, 0, 1};
};

/// Writes DIR/snapshots/snap_NNNNNN.h5 (N = index, 6 digits) and rewrites DIR/snapshots.xmf (atomically: .tmp +
/// rename) to list every snapshot 0..index.
class SnapshotWriter {
public:
  /// dir: the run's output directory (created if needed; DIR/snapshots/ too). first_index: the index of the next
  /// snapshot (0 for a new run; a restarted run passes the count already written, and the index then still lists
  /// 0..first_index-1, their times re-read from the existing snap files).
  SnapshotWriter(std::string dir, int first_index = 0);
  ~SnapshotWriter();
  SnapshotWriter(SnapshotWriter &&) noexcept;
  SnapshotWriter &operator=(SnapshotWriter &&) noexcept;

  /// Writes snapshot count() at `time` (s, greater than the previous snapshot's) and `step`. Every body's shape must
  /// index `shapes`, every face index a vertex of its shape; `bodies` sorted by gid (strictly ascending).
  void write(Real time, std::int64_t step, const std::vector<SnapshotShape> &shapes,
             const std::vector<SnapshotBody> &bodies /* sorted by gid */, const std::vector<SnapshotWall> &walls,
             const Box &box);
  int count() const; // snapshots written so far including those before first_index

  /// DIR/snapshots.xmf.
  std::string index_path() const;
  /// DIR/snapshots/snap_NNNNNN.h5 of snapshot `index`.
  std::string snapshot_path(int index) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace polydem::io
