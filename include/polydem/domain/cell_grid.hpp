#pragma once
// CellGrid: the coarse grid of the domain decomposition. Ranks own cells; a particle belongs to
// the rank owning the cell of its (wrapped) centre at the last neighbour-list build. Cells are at
// least as wide as the halo (2 R_max + skin), so any two particles that can form a pair sit in the
// same or adjacent cells (the 3×3×3 stencil, wrapped across periodic axes). Finer cells balance
// better: with cells ≥ halo / reach, such particles are at most `reach` cells apart along each
// axis (the (2·reach + 1)³ stencil).

#include <array>
#include <cstdint>

#include "polydem/core/box.hpp"

namespace polydem::domain {

struct CellGrid {
  Vec3 lo{0, 0, 0};
  Vec3 cell{1, 1, 1}; ///< cell widths (m)
  std::array<int, 3> n{1, 1, 1};
  std::array<bool, 3> periodic{false, false, false};
  int reach = 1; ///< stencil half-width in cells (1..4)

  /// The box cut into the most cells no narrower than `min_width` along each axis (≥ 1 per axis).
  static CellGrid of(const Box &box, Real min_width);
  /// Cells no narrower than halo / reach, with that stencil reach: particles closer than `halo`
  /// are at most `reach` cells apart along each axis.
  static CellGrid of(const Box &box, Real halo, int reach);
  int count() const { return n[0] * n[1] * n[2]; }
  int index(const std::array<int, 3> &c) const { return (c[2] * n[1] + c[1]) * n[0] + c[0]; }
  std::array<int, 3> coords(int index) const;
  /// The cell holding x (clamped into the grid on every axis: centres outside an open box's
  /// bounds, or not yet wrapped, go to the nearest cell).
  int cell_of(const Vec3 &x) const;
};

} // namespace polydem::domain
