#pragma once
// Closed-form moments of the pieces of a dilated core (internal to the geometry module): the
// volume ∫dV, first moment ∫x dV and second moment ∫x xᵀ dV about the origin, density 1.
// The derivations are in the comments of mass_pieces.cpp and sphere_sector.cpp; the tests check
// each piece against closed forms of whole bodies and against Monte Carlo integration.

#include <vector>

#include "polydem/geometry/mass_properties.hpp"

namespace polydem::geometry::detail {

struct Moments {
  Real volume = 0;
  Vec3 first{0, 0, 0};
  Mat3 second = Mat3::zero();

  Moments &operator+=(const Moments &o) {
    volume += o.volume;
    first += o.first;
    second = second + o.second;
    return *this;
  }
};

/// Tetrahedron (0, a, b, c), positive when (a, b, c) is counter-clockwise seen from outside:
/// V = a·(b×c)/6, ∫x = V s/4, ∫x xᵀ = V/20 (a aᵀ + b bᵀ + c cᵀ + s sᵀ), s = a + b + c.
Moments tetrahedron_moments(const Vec3 &a, const Vec3 &b, const Vec3 &c);

/// Prism {x + t n : x in triangle (a, b, c), t in [0, r]} (n the unit normal, (a, b, c)
/// counter-clockwise about n): with A, m = ∫x dA, Q = ∫x xᵀ dA of the triangle,
/// V = A r, ∫x = r m + r²/2 A n, ∫x xᵀ = r Q + r²/2 (m nᵀ + n mᵀ) + r³/3 A n nᵀ.
Moments triangle_prism_moments(const Vec3 &a, const Vec3 &b, const Vec3 &c, const Vec3 &n, Real r);

/// The opening of a cylinder wedge: directions cos α e1 + sin α e2, α in [0, φ] (e1 ⊥ e2 unit).
/// sin φ and cos φ are stored so that φ = π and 2π give exact zeros.
struct WedgeAngle {
  Vec3 e1{0, 0, 0}, e2{0, 0, 0};
  Real phi = 0, sin_phi = 0, cos_phi = 1;
};

/// Wedge {a + s u + ρ (cos α e1 + sin α e2) : s in [0, len], ρ in [0, r], α in [0, φ]}, u a unit
/// vector ⊥ e1, e2; volume element ρ dρ dα ds.
Moments wedge_moments(const Vec3 &a, const Vec3 &u, Real len, const WedgeAngle &w, Real r);

/// Sector {v + ρ ω : ρ in [0, r], ω in Ω} of the ball of radius r centred at v.
Moments sector_moments(const Vec3 &v, const NormalCone &cone, Real r);

/// The convex cone of the unit sphere with cyclic unit generators g_0..g_{m-1} (consecutive angles
/// in (0, π); either orientation), `interior` a direction strictly inside it and |Ω| its solid
/// angle, which the caller computes in a well-conditioned way (the spherical excess is not when
/// a side is short). ∫ω = −½ Σ θ_k n_k and ∫ωωᵀ = ⅓ (|Ω| I − 10 Σ n_k S_kᵀ), symmetrised, with
/// n_k the outward unit normal of side k (the plane through g_k, g_{k+1}), θ_k = ∠(g_k, g_{k+1}),
/// S_k = (sin θ_k g_k + (1 − cos θ_k) c_k)/10, c_k ⊥ g_k the unit vector towards g_{k+1}.
/// Consecutive repeated generators are dropped.
NormalCone polygon_cone(const std::vector<Vec3> &generators, const Vec3 &interior, Real solid_angle);

/// The whole sphere: |Ω| = 4π, ∫ω = 0, ∫ωωᵀ = 4π/3 I.
NormalCone full_sphere_cone();

/// A unit vector orthogonal to the unit vector u.
Vec3 unit_perpendicular(const Vec3 &u);

/// 1 − cos φ from sin φ and cos φ, without cancellation for small φ.
inline Real one_minus_cos(Real s, Real c) { return c > 0 ? s * s / (1 + c) : 1 - c; }

/// The exterior angle of edge e (the wedge's opening) and its frame; φ = 0 for coplanar faces.
WedgeAngle edge_wedge_angle(const ConvexCore &core, int e);

} // namespace polydem::geometry::detail
