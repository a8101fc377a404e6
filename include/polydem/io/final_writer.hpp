#pragma once
// write_final: the end state of a run, DIR/final.h5 (layout: docs/output.md).
//
// Collective algorithm (comm.size() > 1), one parallel-HDF5 file, no gather onto one rank:
//   1. allgather every rank's owned gids; sort them: row k of every dataset is the k-th smallest
//      gid (a gid on two ranks is an Error on every rank, decided from the same gathered list);
//   2. create path.tmp with the MPI-IO driver, the attributes (root's values, broadcast) and the
//      global-size datasets, all collectively;
//   3. each rank writes its rows at their sorted positions (an element selection, collective
//      transfer; a rank with no rows selects none but still takes part);
//   4. close; if no rank failed, rank 0 fsyncs and renames path.tmp onto path.
// Ranks agree (comm.any) after every collective step, so a failure on one rank never leaves the
// others waiting in HDF5: all skip ahead, close, and throw the same polydem::Error (the first
// failing rank's message, naming the path); the .tmp is removed. A serial Comm writes with the
// sec2 driver and makes no MPI call. The file is the same, value for value, for any number of
// ranks and any distribution of the particles.

#include <cstdint>
#include <string>

#include "polydem/parallel/comm.hpp"
#include "polydem/particles/particle_store.hpp"

namespace polydem::io {

/// Collective over `comm`: writes the owned particles [0, n_owned) of every rank's `store`,
/// sorted by gid, to `path`: group /particles with gid, shape_id, position, quaternion
/// (w x y z), velocity, angular_velocity, scale, mass; root attributes format =
/// "polydem-final-1", deck, time (s), step (rank 0's values). The file is written as
/// `path` + ".tmp" and renamed onto `path` once complete and synced, so `path` is never a
/// half-written file. Throws polydem::Error naming the path on any failure, on every rank (the
/// .tmp is removed).
void write_final(const parallel::Comm &comm, const std::string &path, const particles::ParticleStore &store, Real time,
                 std::int64_t step, const std::string &deck_text);

/// Serial convenience: write_final(parallel::Comm{}, ...), this process's particles only.
void write_final(const std::string &path, const particles::ParticleStore &store, Real time, std::int64_t step,
                 const std::string &deck_text);

} // namespace polydem::io
