#pragma once
// Graded ballast stones (issue 4, docs/ballast.md): K random Voronoi templates (geometry/voronoi)
// reused with per-stone scales so that the stones' sizes follow a sieve gradation.
//
// A stone's size d is the square-mesh opening it passes: with I ≥ S its intermediate and short
// principal dimensions (extents of the dilated stone along the principal axes), an elliptical
// I × S cross-section passes a square hole turned diagonally when d ≥ √((I² + S²)/2) (≤ I, the
// hole taken straight). For the Voronoi stones d ≈ 1.03 × the equivalent diameter. Stone i (i = 0 … n−1) draws its size
// from the gradation (sample_sizes, keyed by (seed, i)) and its template k_i uniformly from the K (keyed by (seed, i,
// Purpose::Shape)); its scale is d_i / I(k_i) at unit scale.
//
// Dilation radius r:
// - relative (radius = 0): r = radius_fraction · the equivalent diameter, built into each template
//   (a template's cell eroded by r at unit size, so it scales with the stone);
// - absolute (radius > 0): every stone has the same r (m), the seed's constant basic sphere
//   radius; the cell is scaled to the stone's size first and then eroded by r, so each stone gets
//   its own template (n templates, built from the K cells), rescaled (a few fixed-point steps)
//   until its dilated sieve size is d.
// Either way the dilated stone fills its (scaled) Voronoi cell up to rounded edges.

#include <cstdint>
#include <vector>

#include "polydem/geometry/shape_template.hpp"
#include "polydem/scenario/gradation.hpp"

namespace polydem::scenario {

struct StoneOptions {
  Gradation gradation;
  int count = 0;
  int shapes = 50;
  std::uint64_t seed = 1;
  Real radius_fraction = 0.05;
  Real radius = 0;       ///< > 0: absolute r (m)
  Vec3 stretch{1, 1, 1}; ///< of the Voronoi cells (geometry::VoronoiOptions::stretch)
};

struct StoneSet {
  std::vector<geometry::ShapeTemplate> templates;
  std::vector<int> shape;  ///< per stone: its template
  std::vector<Real> scale; ///< per stone
  std::vector<Real> size;  ///< per stone: its sieve size d (m)
};

/// Throws polydem::Error when the gradation is invalid or an absolute radius leaves a stone
/// nothing to erode (naming the stone, its size and r).
StoneSet make_stones(const StoneOptions &opt);

/// Sieve size of template t at scale s: √((I² + S²)/2) of the dilated stone (m).
Real sieve_size(const geometry::ShapeTemplate &t, Real s);

} // namespace polydem::scenario
