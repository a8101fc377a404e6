#pragma once
// Halo targets: which ranks need a copy (ghost) of a particle, and at which periodic image.
// A particle in cell c is needed by every rank owning a cell of c's stencil (3×3×3, or
// (2·reach + 1)³ for a grid with a larger reach: CellGrid); along a
// periodic axis the stencil wraps, and the copy sent for a wrapped neighbour stands at image k
// (x + k·L) with k_a = −floor((c_a + o_a) / n_a) for stencil offset o. Targets are unique (rank,
// k) pairs in a fixed order (sorted by rank, then k); the particle's own (rank, k = 0) is left
// out, but (own rank, k ≠ 0) — a periodic image on the same rank — is a target.

#include <array>
#include <compare>
#include <cstdint>
#include <span>
#include <vector>

#include "polydem/domain/cell_grid.hpp"

namespace polydem::domain {

using Image = std::array<std::int8_t, 3>;

struct Target {
  int rank;
  Image k;
  auto operator<=>(const Target &) const = default;
};

/// The targets of a particle in `cell` owned by rank `me`; replaces `out`.
void halo_targets(const CellGrid &grid, std::span<const int> owner, int cell, int me, std::vector<Target> &out);

} // namespace polydem::domain
