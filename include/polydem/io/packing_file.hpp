#pragma once
// The packing file, packing.h5: a deposited ballast packing (the stones' templates, poses and
// material, the box it was packed in, how the deposition went, and the resolved deck that made
// it), written by a packing run and read back to start a test from it. Full layout:
// docs/output.md, section "packing.h5".
//
// Layout in short (n stones, n_t templates, n_v core vertices in all, k sieves):
//   root attributes  format = "polydem-packing-1", deck (resolved deck text), material (name)
//   /box             attributes lo, hi (3 float64, m), periodic (3 int32, 0 or 1)
//   /templates       name (n_t,) variable-length UTF-8 strings, radius (n_t,) m,
//                    vertex_offsets (n_t+1,) int64 (CSR: template t owns the vertices
//                    [offsets[t], offsets[t+1]) ), vertices (n_v, 3) m, body frame
//   /stones          gid (n,) int64 ascending, shape (n,) int32 (template index), scale (n,),
//                    position (n, 3) m, quaternion (n, 4: w x y z, body -> world)
//   /report          scalar attributes count (int64), mass, thickness, target_thickness,
//                    porosity, max_speed, ke_per_particle, speed_threshold, ke_threshold,
//                    time (float64, SI); datasets sieve (k,) m, target_passing (k,),
//                    achieved_passing (k,) (fractions passing)
// Every dataset has a string attribute `units`; types on disk are little-endian int32/int64
// and IEEE float64, arrays row-major.
//
// write_packing and read_packing check the same rules, so a file written is a file readable:
// every number finite; template radii >= 0, each template with at least one vertex; stone
// scales > 0, unit quaternions (to 1e-6), shapes in [0, n_t), gids strictly increasing; box
// lo < hi on every axis; the three sieve arrays of equal length. report.count is written as
// given (it is not checked against the number of stones).

#include <span>
#include <string>
#include <vector>

#include "polydem/core/box.hpp"
#include "polydem/core/quat.hpp"
#include "polydem/parallel/comm.hpp"

namespace polydem::io {

struct PackedTemplate {
  std::string name;
  Real radius = 0;            ///< dilation radius (m)
  std::vector<Vec3> vertices; ///< core vertices in the template's body frame (m)
};

struct PackedStone {
  Gid gid = 0;
  int shape = 0;             ///< index into Packing::templates
  Real scale = 1;            ///< length scale applied to the template (core and radius)
  Vec3 x{0, 0, 0};           ///< centre of mass (m)
  Quat q = Quat::identity(); ///< body -> world
};

struct PackingReport {
  int count = 0;                            ///< stones in the packing
  Real mass = 0;                            ///< kg
  Real thickness = 0, target_thickness = 0; ///< m
  Real porosity = 0;
  Real max_speed = 0, ke_per_particle = 0;                   ///< at the end of deposition (m/s, J)
  Real speed_threshold = 0, ke_threshold = 0;                ///< the quasi-static thresholds used (m/s, J)
  Real time = 0;                                             ///< simulated deposition time (s)
  std::vector<Real> sieve, target_passing, achieved_passing; ///< m, fractions
};

struct Packing {
  std::vector<PackedTemplate> templates;
  std::vector<PackedStone> stones; ///< sorted by gid
  std::string material;            ///< the stones' material name
  Box box;                         ///< the domain it was packed in (lo, hi, periodic)
  PackingReport report;
  std::string deck; ///< resolved deck text
};

/// Writes `p` to `path` atomically: to path + ".tmp", flushed, closed, synced and renamed onto
/// `path`, so `path` is either the previous file or the complete new one. Throws polydem::Error
/// naming the path (and, for a packing that breaks the rules above, the offending object)
/// before touching any file when `p` is invalid, and leaving no temporary behind on failure.
void write_packing(const std::string &path, const Packing &p);

/// Collective over `comm`: writes the packing whose stones are spread over the ranks, each rank
/// passing its own stones `mine` (in any order; p.stones is ignored and may be empty) and the same
/// metadata in `p` (templates, material, box, report, deck). The file is the one the serial
/// write_packing writes for p with stones = the union of every rank's `mine` sorted by gid: the
/// same objects, types, shapes, attributes and values. Every rank checks the rules above on its
/// metadata and its stones before any file is touched (a gid given by two ranks, or twice, breaks
/// "strictly increasing"); the metadata written is rank 0's. On any failure every rank throws
/// the same polydem::Error naming the path (the first rule broken in file order, or the first
/// failing rank's write error), no rank waits for ever, and no temporary is left. Parallel HDF5
/// cannot write variable-length strings to a dataset, so the stones are written collectively
/// (MPI-IO driver) and rank 0 then adds the attributes, /box, /templates and /report to the
/// closed temporary before it syncs and renames it. A serial `comm` writes as the serial
/// overload does.
void write_packing(const parallel::Comm &comm, const std::string &path, const Packing &p,
                   std::span<const PackedStone> mine);

/// Reads a packing file. Throws polydem::Error naming the path and, where relevant, the
/// dataset or attribute that is missing or malformed, or the format mismatch.
Packing read_packing(const std::string &path);

} // namespace polydem::io
