#pragma once
// Broad phase: a cell grid and a Verlet pair list with skin ε (the seed's distance parameter).
// A pair (i, j), i < j, is listed when its bounding spheres come within the skin:
//   |x_i − x_j| < R_i + R_j + ε.
// The list stays complete — every pair whose bounding spheres overlap is in it — while no
// particle has moved more than ε/2 since the build (needs_rebuild). Pairs are sorted by (i, j),
// so the list does not depend on the order of the cells (determinism, DESIGN.md §4).
// Resizing the inputs invalidates the list; rebuild after any change of the particle set.

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "polydem/core/vec3.hpp"

namespace polydem::neighbor {

/// The seed's velocity-based choice of ε: c · v_max · Δt · n_steps, the distance the fastest
/// particle covers in n_steps steps, times a safety factor c ≥ 1. Only a way to choose ε: the
/// rebuild criterion (displacement > ε/2) is what keeps the list complete.
Real skin_from_velocity(Real safety, Real v_max, Real dt, int steps_between_builds);

class VerletList {
public:
  /// Builds the list with a cell grid of cell size ≥ 2 max R + ε over the particles' bounding box.
  void build(std::span<const Vec3> x, std::span<const Real> bound_radius, Real skin);

  /// True when some particle moved more than ε/2 since the build (or nothing was built).
  bool needs_rebuild(std::span<const Vec3> x) const;

  const std::vector<std::pair<int, int>> &pairs() const { return pairs_; }
  Real skin() const { return skin_; }
  std::int64_t builds() const { return builds_; }

private:
  std::vector<std::pair<int, int>> pairs_;
  std::vector<Vec3> x_at_build_;
  Real skin_ = 0;
  std::int64_t builds_ = 0;
};

} // namespace polydem::neighbor
