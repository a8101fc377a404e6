#pragma once
// Convex core from a point set. Uses qhull (reentrant libqhull_r) for 3-d hulls and, after
// projection onto the best-fit plane, for planar ones; coplanar hull triangles are merged into
// convex polygon faces. The kind (point, segment, polygon, polyhedron) follows from the affine
// dimension of the points, decided with a tolerance relative to their extent.

#include <vector>

#include "polydem/geometry/convex_core.hpp"

namespace polydem::geometry {

struct HullOptions {
  /// Points closer than rel_tol * extent to a lower-dimensional affine hull are treated as on it
  /// (extent: the largest distance from the centroid). The same tolerance welds near-duplicate
  /// points, merges near-coplanar hull faces and drops vertices within it of a hull edge. A set
  /// whose extent is below rel_tol times its distance from the origin is a Point; nothing is
  /// resolved below 64 ulps of the coordinates' magnitude.
  Real rel_tol = 1e-10;
};

/// Throws polydem::Error (with what was expected) for an empty set or non-finite coordinates.
ConvexCore convex_hull(const std::vector<Vec3> &points, HullOptions opt = {});

} // namespace polydem::geometry
