#pragma once
// Random Voronoi shapes (voro++): the cells of random seeds in a box, each eroded by the dilation
// radius r (every face plane moved inward by r, the hull recomputed) so that the dilated particle
// core ⊕ B(r) stays inside the cell's envelope. Reproducible from one seed (Random123 Philox keyed
// by seed and purpose; no global RNG state).

#include <cstdint>
#include <vector>

#include "polydem/geometry/convex_core.hpp"
#include "polydem/geometry/shape_template.hpp"

namespace polydem::geometry {

struct VoronoiOptions {
  std::uint64_t seed = 1;
  int count = 10;              ///< shapes wanted
  Real radius_fraction = 0.05; ///< dilation radius r as a fraction of the cell's equivalent diameter
  /// Each cell's x, y, z multiplied by these (> 0, largest/smallest ≤ kMaxStretchRatio) before it
  /// is scaled to unit size: [1.5, 1, 0.7] gives longer, flatter stones. [1, 1, 1]: the cells.
  Vec3 stretch{1, 1, 1};
};

inline constexpr Real kMaxStretchRatio = 4;

/// Erodes the convex polytope given by its vertices: each face plane moved inward by r.
/// Throws polydem::Error when r leaves nothing (r above the inradius).
ConvexCore erode(const ConvexCore &core, Real r);

/// `count` shapes from interior cells of a random Voronoi tessellation, each stretched by
/// opt.stretch and scaled to unit equivalent diameter (the diameter of the sphere of equal volume)
/// before erosion.
std::vector<ShapeTemplate> voronoi_shapes(const VoronoiOptions &opt);

/// Shape statistics: principal dimensions L ≥ I ≥ S (extents along the principal axes),
/// elongation I/L and flatness S/I (Zingg).
struct ShapeStats {
  int vertices = 0, edges = 0, faces = 0;
  Real length_l = 0, length_i = 0, length_s = 0;
  Real elongation = 0, flatness = 0;
};
ShapeStats shape_stats(const ShapeTemplate &t);

} // namespace polydem::geometry
