// Normal cones of the vertices of a core and the integrals of ω and ω ωᵀ over them.
//
// Derivation (divergence theorem on the unit cone K = {ρ ω : ρ in [0, 1], ω in Ω}). Its boundary
// is the cap Ω (normal ω, x·ν = 1) and one planar sector per side k through the origin (outward
// normal n_k, x·ν = 0, opening θ_k, points ρ (cos α g_k + sin α c_k)).
//  * ∫_K x dV = ¼ ∫_Ω ω dΩ and, with ∇(|x|²/2) = x, = ∮ |x|²/2 ν dS = ½ ∫_Ω ω dΩ + Σ_k θ_k/8 n_k,
//    hence ∫_Ω ω dΩ = −½ Σ_k θ_k n_k.
//  * ∂_i(|x|² x_j) = 2 x_i x_j + |x|² δ_ij, ∫_K x xᵀ dV = ⅕ ∫_Ω ω ωᵀ dΩ, ∫_K |x|² dV = |Ω|/5 and
//    the side integral ∫ |x|² x dS = ⅕ (sin θ_k g_k + (1 − cos θ_k) c_k) = 2 S_k give
//    ⅖ Σ + |Ω|/5 I = Σ + 2 Σ_k n_k S_kᵀ with Σ = ∫_Ω ω ωᵀ dΩ, hence Σ = ⅓ (|Ω| I − 10 Σ_k n_k S_kᵀ).
// The sum is symmetric only in total, so the result is symmetrised.

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "mass_pieces.hpp"
#include "polydem/core/error.hpp"

namespace polydem::geometry {

namespace detail {

namespace {

/// Drops generators equal (to rounding) to their cyclic predecessor.
std::vector<Vec3> drop_repeated(const std::vector<Vec3> &g) {
  std::vector<Vec3> out;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const Vec3 &next = g[(k + 1) % g.size()];
    if (norm(cross(g[k], next)) > Real(1e-14) || dot(g[k], next) < 0) out.push_back(g[k]);
  }
  return out;
}

Real angle_between(const Vec3 &a, const Vec3 &b) { return std::atan2(norm(cross(a, b)), dot(a, b)); }

} // namespace

NormalCone polygon_cone(const std::vector<Vec3> &generators, const Vec3 &interior, Real solid_angle) {
  const std::vector<Vec3> g = drop_repeated(generators);
  const std::size_t m = g.size();
  Real orient = 0; // > 0 when g_k × g_{k+1} points into the cone
  for (std::size_t k = 0; k < m; ++k) orient += dot(cross(g[k], g[(k + 1) % m]), interior);
  const Real sign = orient > 0 ? -1 : 1;
  NormalCone cone;
  cone.solid_angle = solid_angle;
  Mat3 ns = Mat3::zero();
  for (std::size_t k = 0; k < m; ++k) {
    const Vec3 &a = g[k], &b = g[(k + 1) % m];
    const Vec3 cr = cross(a, b);
    const Real sn = norm(cr), cs = dot(a, b);
    const Vec3 nu = cr / sn;     // unit normal of the side plane
    const Vec3 c = cross(nu, a); // ⊥ a, towards b
    const Vec3 n = sign * nu;    // outward
    cone.first += (-std::atan2(sn, cs) / 2) * n;
    ns = ns + outer(n, Real(0.1) * (sn * a + one_minus_cos(sn, cs) * c));
  }
  const Mat3 s = (Real(1) / 3) * (solid_angle * Mat3::identity() + Real(-10) * ns);
  cone.second = Real(0.5) * (s + transpose(s));
  return cone;
}

NormalCone full_sphere_cone() {
  constexpr Real pi = std::numbers::pi_v<Real>;
  return {4 * pi, {0, 0, 0}, (4 * pi / 3) * Mat3::identity()};
}

} // namespace detail

namespace {

using detail::angle_between;

int vertex_position(const ConvexCore &c, int f, int v) {
  for (int k = c.face_offsets[f]; k < c.face_offsets[f + 1]; ++k)
    if (c.face_vertices[k] == v) return k;
  throw Error(fmt::format("vertex {} is not on face {} of the core", v, f));
}

int next_position(const ConvexCore &c, int f, int k) {
  return k + 1 < c.face_offsets[f + 1] ? k + 1 : c.face_offsets[f];
}
int prev_position(const ConvexCore &c, int f, int k) {
  return k > c.face_offsets[f] ? k - 1 : c.face_offsets[f + 1] - 1;
}

// The incident face normals in cyclic order: from face f across the edge leaving v in f.
// |Ω| = 2π − Σ face angles at v (the polar of the tangent cone), well conditioned.
NormalCone polyhedron_vertex_cone(const ConvexCore &c, int v) {
  POLYDEM_VERIFY(c.vertex_edge_offsets[v + 1] > c.vertex_edge_offsets[v], fmt::format("vertex {} has no edge", v));
  const int f0 = c.edge_faces[c.vertex_edges[c.vertex_edge_offsets[v]]][0];
  std::vector<Vec3> g;
  Vec3 interior{0, 0, 0};
  Real face_angles = 0;
  int f = f0;
  do {
    POLYDEM_VERIFY(f >= 0 && static_cast<int>(g.size()) < c.num_faces(),
                   fmt::format("the faces around vertex {} do not close", v));
    const int k = vertex_position(c, f, v);
    const Vec3 &x = c.vertices[v];
    const Vec3 p = c.vertices[c.face_vertices[prev_position(c, f, k)]] - x;
    const Vec3 q = c.vertices[c.face_vertices[next_position(c, f, k)]] - x;
    face_angles += angle_between(p, q);
    g.push_back(c.face_normals[f]);
    interior += c.face_normals[f];
    const auto &ef = c.edge_faces[c.face_edges[k]];
    f = ef[0] == f ? ef[1] : ef[0];
  } while (f != f0);
  return detail::polygon_cone(g, interior, 2 * std::numbers::pi_v<Real> - face_angles);
}

// A lune between the in-plane outward normals of the two edges at v, from +n to −n: |Ω| = 2β.
NormalCone polygon_vertex_cone(const ConvexCore &c, int v) {
  const Vec3 n = c.face_normals[0];
  const int k = vertex_position(c, 0, v);
  const Vec3 &x = c.vertices[v];
  const Vec3 &p = c.vertices[c.face_vertices[prev_position(c, 0, k)]];
  const Vec3 &q = c.vertices[c.face_vertices[next_position(c, 0, k)]];
  const Vec3 out_in = normalized(cross(x - p, n)), out_out = normalized(cross(q - x, n));
  return detail::polygon_cone({n, out_out, -n, out_in}, out_in + out_out, 2 * angle_between(out_in, out_out));
}

// A hemisphere about the segment's direction at that end.
NormalCone segment_vertex_cone(const ConvexCore &c, int v) {
  const Vec3 &a = c.vertices[c.edges[0][0]], &b = c.vertices[c.edges[0][1]];
  const Vec3 u = normalized(v == c.edges[0][1] ? b - a : a - b);
  const Vec3 e1 = detail::unit_perpendicular(u), e2 = cross(u, e1);
  return detail::polygon_cone({e1, e2, -e1, -e2}, u, 2 * std::numbers::pi_v<Real>);
}

} // namespace

NormalCone vertex_normal_cone(const ConvexCore &core, int v) {
  POLYDEM_VERIFY(v >= 0 && v < core.num_vertices(),
                 fmt::format("vertex {} out of range [0, {})", v, core.num_vertices()));
  switch (core.kind) {
  case CoreKind::Point:
    return detail::full_sphere_cone();
  case CoreKind::Segment:
    return segment_vertex_cone(core, v);
  case CoreKind::Polygon:
    return polygon_vertex_cone(core, v);
  case CoreKind::Polyhedron:
    return polyhedron_vertex_cone(core, v);
  }
  return {};
}

} // namespace polydem::geometry
