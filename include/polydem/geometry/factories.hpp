#pragma once
// Core factories in their natural frame (centred on the origin).

#include "polydem/geometry/convex_core.hpp"

namespace polydem::geometry {

ConvexCore point_core();
/// Segment of the given length along x.
ConvexCore segment_core(Real length);
/// Box with edge lengths a, b, c along x, y, z.
ConvexCore box_core(Real a, Real b, Real c);
/// Regular polyhedra with the given edge length.
ConvexCore tetrahedron_core(Real edge);
ConvexCore octahedron_core(Real edge);
ConvexCore icosahedron_core(Real edge);

} // namespace polydem::geometry
