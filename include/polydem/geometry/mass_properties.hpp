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

/// Throws polydem::Error for a negative or non-finite radius or a core without vertices. A body of
/// zero volume (a degenerate core with radius 0) gets the vertex mean as centroid and zero inertia.
MassProperties dilated_mass_properties(const ConvexCore &core, Real radius);

/// Integrals over the normal cone Ω of a vertex, a region of the unit sphere (ω the unit direction):
/// the vertex's sphere sector of radius r has volume r³|Ω|/3, ∫ x dV = r⁴/4 ∫ω dΩ and
/// ∫ x xᵀ dV = r⁵/5 ∫ωωᵀ dΩ about the vertex. The cones of all vertices tile the sphere.
struct NormalCone {
  Real solid_angle = 0;       ///< |Ω| (sr)
  Vec3 first{0, 0, 0};        ///< ∫_Ω ω dΩ
  Mat3 second = Mat3::zero(); ///< ∫_Ω ω ωᵀ dΩ
};

/// The normal cone of vertex v: the whole sphere for a point core, a hemisphere at a segment's
/// end, a lune at a polygon's corner, the spherical polygon of the incident face normals otherwise.
NormalCone vertex_normal_cone(const ConvexCore &core, int v);

/// Mean curvature integral M_c = ½ Σ_e ℓ_e (π − θ_e) of the core (m); θ_e = 0 for a polygon's edges
/// and the segment counts as an edge with π − θ = 2π.
Real mean_curvature_integral(const ConvexCore &core);

} // namespace polydem::geometry
