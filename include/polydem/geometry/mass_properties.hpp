#pragma once
// Exact mass properties of a dilated core (core ⊕ ball of radius r), uniform density 1:
// the body decomposes into the core polyhedron, a prism over each face, a cylinder wedge along
// each edge (opening angle π − θ_e, θ_e the interior dihedral angle) and a sphere sector at each
// vertex (solid angle of the vertex's normal cone). Each piece's volume, first and second moments
// are closed forms (docs/theory.md), so the result is exact to rounding.
//   V = V_c + S_c r + M_c r² + (4/3)π r³,  M_c = ½ Σ_e ℓ_e (π − θ_e)            (Steiner)
//   S = S_c + 2 M_c r + 4π r²

#include "polydem/core/mat3.hpp"
#include "polydem/geometry/convex_core.hpp"

namespace polydem::geometry {

struct MassProperties {
  Real volume = 0;       ///< m³
  Real surface_area = 0; ///< m²
  Vec3 centroid{0, 0, 0};
  /// Inertia tensor about the centroid per unit density (m⁵): ∫ (|x|² I − x xᵀ) dV, x from the centroid.
  Mat3 inertia = Mat3::zero();
};

MassProperties dilated_mass_properties(const ConvexCore &core, Real radius);

/// Mean curvature integral M_c = ½ Σ_e ℓ_e (π − θ_e) of the core (m); θ_e = 0 for a polygon's edges
/// and the segment counts as an edge with π − θ = 2π.
Real mean_curvature_integral(const ConvexCore &core);

} // namespace polydem::geometry
