#pragma once
// Periodic boundaries: particles wrap into the box, and their periodic images are ghosts
// (DESIGN.md §3). A ghost image carries its owner's *unshifted* state and an integer image offset
// k; it stands at x + k·L. Pair geometry is then taken from unshifted coordinates plus integer
// offsets, d = (x_j − x_i) + (k_j − k_i)·L (DESIGN.md §4), so a pair seen through an image gives
// the same bits as the same pair seen directly — the rule that later makes ghosts from other MPI
// ranks and periodic images one mechanism.
//
// Images are made as ghosts by the domain halo (domain/halo.hpp) and refreshed each step by the
// World.

#include <span>
#include <vector>

#include "polydem/core/box.hpp"
#include "polydem/particles/particle_store.hpp"

namespace polydem::boundaries {

/// Throws polydem::Error when a periodic axis is shorter than 2·halo (a particle would meet
/// its own image or one pair two images of each other).
void check_periodic_box(const Box &box, Real halo);

/// Moves owned particles into [lo, hi) on the periodic axes (x ← x − L·floor((x − lo)/L)).
void wrap_owned(particles::ParticleStore &store, const Box &box);

/// The position a particle of the store stands at: x + k·L.
inline Vec3 image_position(const particles::ParticleStore &s, const Box &box, int i) {
  return s.x[i] + box.shift(s.image[i]);
}

} // namespace polydem::boundaries
