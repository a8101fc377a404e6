#pragma once
// Broad phase: a cell grid and a Verlet pair list with skin ε (the seed's distance parameter).
// A pair (i, j), i < j, is listed when its bounding spheres come within the skin:
//   |x_j + k·L − x_i| < R_i + R_j + ε,
// with k the integer image offset of j on the periodic axes of the box (0 elsewhere), L the
// box lengths: pairs are computed from unshifted coordinates plus integer image offsets
// (DESIGN.md §4).
// The list stays complete — every pair whose bounding spheres overlap is in it — while no
// particle has moved more than ε/2 since the build (needs_rebuild). Pairs are sorted by (i, j),
// so the list does not depend on the order of the cells (determinism, DESIGN.md §4).
// Resizing the inputs invalidates the list; rebuild after any change of the particle set.

#include <array>
#include <compare>
#include <cstdint>
#include <span>
#include <vector>

#include "polydem/core/box.hpp"

namespace polydem::neighbor {

/// The seed's velocity-based choice of ε: c · v_max · Δt · n_steps, the distance the fastest
/// particle covers in n_steps steps, times a safety factor c ≥ 1. Only a way to choose ε: the
/// rebuild criterion (displacement > ε/2) is what keeps the list complete.
Real skin_from_velocity(Real safety, Real v_max, Real dt, int steps_between_builds);

using polydem::Box;

struct NeighborPair {
  int i, j;                         ///< i < j
  std::array<std::int8_t, 3> image; ///< j is taken at x_j + image·L
  auto operator<=>(const NeighborPair &) const = default;
};

class VerletList {
public:
  /// Open boundaries: a cell grid of cell size ≥ 2 max R + ε over the particles' bounding box.
  void build(std::span<const Vec3> x, std::span<const Real> bound_radius, Real skin);
  /// With a box: periodic axes wrap (particles must lie in [lo, hi) there, and the box must be at
  /// least 3 cells long so that one image at most of each pair is within reach).
  void build(std::span<const Vec3> x, std::span<const Real> bound_radius, Real skin, const Box &box);

  /// True when some particle moved more than ε/2 since the build (or nothing was built).
  bool needs_rebuild(std::span<const Vec3> x) const;

  const std::vector<NeighborPair> &pairs() const { return pairs_; }
  Real skin() const { return skin_; }
  std::int64_t builds() const { return builds_; }

private:
  void build_impl(std::span<const Vec3> x, std::span<const Real> bound_radius, Real skin, const Box *box);
  std::vector<NeighborPair> pairs_;
  std::vector<Vec3> x_at_build_;
  Real skin_ = 0;
  std::int64_t builds_ = 0;
};

} // namespace polydem::neighbor
