#pragma once
// ShapeTemplate: a sphero-polyhedron stored once per shape, in its principal frame (centroid at
// the origin, principal axes of inertia along x, y, z with ascending moments). Particles refer to
// a template by id and a scale factor, which scales both the core and the radius.

#include <string>

#include "polydem/geometry/convex_core.hpp"
#include "polydem/geometry/mass_properties.hpp"
#include "polydem/geometry/transform.hpp"

namespace polydem::geometry {

struct ShapeTemplate {
  std::string name;
  ConvexCore core; ///< in the principal frame
  Real radius = 0; ///< dilation radius (m)
  /// Mass properties per unit density in the principal frame (centroid 0, inertia diagonal).
  MassProperties mass;
  Vec3 principal_moments{0, 0, 0}; ///< ascending, per unit density (m⁵)
  /// principal frame -> input frame: x_input = to_input.apply(x_principal).
  RigidTransform to_input;
  Real bounding_radius = 0; ///< max |vertex| + radius, about the centroid
};

/// Builds a template: computes the mass properties in the input frame, moves the core to its
/// principal frame (right-handed, ascending moments) and records the transform back.
ShapeTemplate make_template(std::string name, ConvexCore core, Real radius);

/// Mass properties in the input frame, recovered from the template (for reporting).
MassProperties input_frame_mass_properties(const ShapeTemplate &t);

} // namespace polydem::geometry
