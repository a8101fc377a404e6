// Closed-form moments of the solid pieces of a dilated core: the core's tetrahedra, the face
// prisms, the edge wedges and the vertex sectors (ball of radius r over a normal cone).

#include "mass_pieces.hpp"

#include <cmath>

namespace polydem::geometry::detail {

namespace {

/// a bᵀ + b aᵀ
Mat3 sym_outer(const Vec3 &a, const Vec3 &b) { return outer(a, b) + outer(b, a); }

} // namespace

Vec3 unit_perpendicular(const Vec3 &u) {
  // Cross with the axis along u's smallest component: never close to parallel.
  const Real ax = std::abs(u.x), ay = std::abs(u.y), az = std::abs(u.z);
  const Vec3 axis = (ax <= ay && ax <= az) ? Vec3{1, 0, 0} : (ay <= az ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
  return normalized(cross(u, axis));
}

// Tetrahedron (0, a, b, c): x = a ξ1 + b ξ2 + c ξ3 over the unit simplex, dV = 6V dξ;
// ∫ξ_i = 1/24, ∫ξ_i ξ_j = (1 + δ_ij)/120 give V s/4 and V/20 (Σ v vᵀ + s sᵀ).
Moments tetrahedron_moments(const Vec3 &a, const Vec3 &b, const Vec3 &c) {
  Moments m;
  const Vec3 s = a + b + c;
  m.volume = dot(a, cross(b, c)) / 6;
  m.first = (m.volume / 4) * s;
  m.second = (m.volume / 20) * (outer(a, a) + outer(b, b) + outer(c, c) + outer(s, s));
  return m;
}

// Triangle: A = ½ n·((b − a)×(c − a)), m = A s/3, Q = A/12 (Σ v vᵀ + s sᵀ). The prism's points
// x + t n, t in [0, r], integrate to r Q + r²/2 (m nᵀ + n mᵀ) + r³/3 A n nᵀ.
Moments triangle_prism_moments(const Vec3 &a, const Vec3 &b, const Vec3 &c, const Vec3 &n, Real r) {
  const Real area = dot(n, cross(b - a, c - a)) / 2;
  const Vec3 s = a + b + c;
  const Vec3 m1 = (area / 3) * s;
  const Mat3 q = (area / 12) * (outer(a, a) + outer(b, b) + outer(c, c) + outer(s, s));
  Moments m;
  m.volume = area * r;
  m.first = r * m1 + (r * r / 2 * area) * n;
  m.second = r * q + (r * r / 2) * sym_outer(m1, n) + (r * r * r / 3 * area) * outer(n, n);
  return m;
}

// Wedge points p(s) + ρ w(α), p = a + s u, w = cos α e1 + sin α e2, dV = ρ dρ dα ds. The three
// integrals factor: along s, P0 = ℓ, P1 = ℓ a + ℓ²/2 u, P2 = ℓ a aᵀ + ℓ²/2 (a uᵀ + u aᵀ) + ℓ³/3 u uᵀ;
// across α, W0 = φ, W1 = sin φ e1 + (1 − cos φ) e2,
// W2 = (φ/2 + sin 2φ/4) e1 e1ᵀ + (φ/2 − sin 2φ/4) e2 e2ᵀ + sin²φ/2 (e1 e2ᵀ + e2 e1ᵀ);
// along ρ, ∫ρ^k+1 dρ = r^(k+2)/(k+2). V = r²/2 φ ℓ, ∫x = r²/2 φ P1 + r³/3 ℓ W1,
// ∫x xᵀ = r²/2 φ P2 + r³/3 (P1 W1ᵀ + W1 P1ᵀ) + r⁴/4 ℓ W2.
Moments wedge_moments(const Vec3 &a, const Vec3 &u, Real len, const WedgeAngle &w, Real r) {
  const Real s = w.sin_phi, c = w.cos_phi, phi = w.phi;
  const Vec3 p1 = len * a + (len * len / 2) * u;
  const Mat3 p2 = len * outer(a, a) + (len * len / 2) * sym_outer(a, u) + (len * len * len / 3) * outer(u, u);
  const Vec3 w1 = s * w.e1 + one_minus_cos(s, c) * w.e2;
  const Mat3 w2 = ((phi + s * c) / 2) * outer(w.e1, w.e1) + ((phi - s * c) / 2) * outer(w.e2, w.e2) +
                  (s * s / 2) * sym_outer(w.e1, w.e2);
  const Real r2 = r * r / 2, r3 = r * r * r / 3, r4 = r * r * r * r / 4;
  Moments m;
  m.volume = r2 * phi * len;
  m.first = (r2 * phi) * p1 + (r3 * len) * w1;
  m.second = (r2 * phi) * p2 + r3 * sym_outer(p1, w1) + (r4 * len) * w2;
  return m;
}

// Sector points v + ρ ω, dV = ρ² dρ dΩ: V = r³|Ω|/3, ∫x = V v + r⁴/4 ∫ω,
// ∫x xᵀ = V v vᵀ + r⁴/4 (v ∫ωᵀ + ∫ω vᵀ) + r⁵/5 ∫ωωᵀ.
Moments sector_moments(const Vec3 &v, const NormalCone &cone, Real r) {
  const Real r3 = r * r * r / 3, r4 = r * r * r * r / 4, r5 = r * r * r * r * r / 5;
  Moments m;
  m.volume = r3 * cone.solid_angle;
  m.first = m.volume * v + r4 * cone.first;
  m.second = m.volume * outer(v, v) + r4 * sym_outer(v, cone.first) + r5 * cone.second;
  return m;
}

} // namespace polydem::geometry::detail
