#pragma once
// Internals of convex_hull (src/geometry/hull*.cpp): the qhull driver and face clean-up.
// Faces here refer to indices of the input points; hull.cpp renumbers them compactly.

#include <vector>

#include "polydem/geometry/convex_core.hpp"

namespace polydem::geometry::detail {

/// A face as a cycle of input point ids, counter-clockwise about its outward normal.
struct HullFace {
  std::vector<int> ids;
  Vec3 normal{0, 0, 0};
};

/// Ids of the vertices of the 2-d hull of xy (x0, y0, x1, y1, ...), unordered.
std::vector<int> qhull_2d_vertices(const std::vector<double> &xy);

/// Facets of the 3-d hull (qhull's merged, possibly non-simplicial facets), each ordered
/// counter-clockwise seen from outside, with qhull's outward normal.
std::vector<HullFace> qhull_3d_facets(const std::vector<Vec3> &points);

/// Newell's normal of a polygon (twice its vector area); not normalised.
Vec3 newell_normal(const std::vector<int> &ids, const std::vector<Vec3> &points);

/// True when p is within tol of the line through a and b.
bool is_collinear(const Vec3 &a, const Vec3 &p, const Vec3 &b, Real tol);

/// Merges adjacent faces whose vertices all lie within tol of each other's plane into one
/// polygon; normals are recomputed (Newell). Returns whether any merged. Throws polydem::Error
/// if the faces are not a closed, consistently oriented surface.
bool merge_coplanar_faces(std::vector<HullFace> &faces, const std::vector<Vec3> &points, Real tol);

/// Drops vertices that are within tol of the line through their neighbours in every face that
/// holds them (points on a hull edge or inside a face, not corners); faces left with fewer than
/// three vertices (slivers along an edge) are dropped. Returns whether any vertex was dropped.
bool remove_collinear_vertices(std::vector<HullFace> &faces, const std::vector<Vec3> &points, Real tol);

/// The Polygon core of points lying (within tol) in the plane through c with unit normal n;
/// u, v span the plane with cross(u, v) = n. The front face has normal +n.
ConvexCore planar_hull(const std::vector<Vec3> &points, const Vec3 &c, const Vec3 &n, const Vec3 &u, const Vec3 &v,
                       Real tol);

} // namespace polydem::geometry::detail
