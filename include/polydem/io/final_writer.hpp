#pragma once
// write_final: the end state of a run, DIR/final.h5 (layout: docs/output.md). One process
// writes the particles it owns (the caller gathers them first when there are several ranks).

#include <cstdint>
#include <string>

#include "polydem/particles/particle_store.hpp"

namespace polydem::io {

/// Writes the owned particles of `store`, sorted by gid, to `path`: group /particles with gid,
/// shape_id, position, quaternion (w x y z), velocity, angular_velocity, scale, mass; root
/// attributes format = "polydem-final-1", deck, time (s), step. The file is written as
/// `path` + ".tmp" and renamed onto `path` once complete and synced, so `path` is never a
/// half-written file. Throws polydem::Error naming the path on any failure (the .tmp is removed).
void write_final(const std::string &path, const particles::ParticleStore &store, Real time, std::int64_t step,
                 const std::string &deck_text);

} // namespace polydem::io
