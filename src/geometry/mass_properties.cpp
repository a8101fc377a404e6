// Exact mass properties of core ⊕ ball(r) by decomposition into disjoint pieces: the core
// polyhedron, a prism over each face along its normal, a cylinder wedge along each edge over the
// edge's normal cone and a ball sector at each vertex over the vertex's normal cone. The moments
// are accumulated about the vertex mean (not the origin) to keep the final shift to the centroid
// free of cancellation.

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "mass_pieces.hpp"
#include "polydem/core/error.hpp"

namespace polydem::geometry {

namespace detail {

// Polyhedron: e1 = n1, e2 the unit component of n2 ⊥ n1, φ = atan2(|n1×n2|, n1·n2) = π − θ_e.
// Polygon: from the front normal n through the edge's in-plane outward normal to −n, φ = π.
// Segment: all around, φ = 2π.
WedgeAngle edge_wedge_angle(const ConvexCore &core, int e) {
  constexpr Real pi = std::numbers::pi_v<Real>;
  const Vec3 &a = core.vertices[core.edges[e][0]], &b = core.vertices[core.edges[e][1]];
  if (core.kind == CoreKind::Segment) {
    const Vec3 u = normalized(b - a), e1 = unit_perpendicular(u);
    return {e1, cross(u, e1), 2 * pi, 0, 1};
  }
  if (core.kind == CoreKind::Polygon) {
    const Vec3 n = core.face_normals[0];
    for (int k = core.face_offsets[0]; k < core.face_offsets[1]; ++k) {
      if (core.face_edges[k] != e) continue;
      const int next = k + 1 < core.face_offsets[1] ? k + 1 : core.face_offsets[0];
      const Vec3 d = core.vertices[core.face_vertices[next]] - core.vertices[core.face_vertices[k]];
      return {n, normalized(cross(d, n)), pi, 0, -1};
    }
    throw Error(fmt::format("edge {} is not on the front face of the polygon core", e));
  }
  const auto &ef = core.edge_faces[e];
  POLYDEM_VERIFY(ef[0] >= 0 && ef[1] >= 0, fmt::format("edge {} of the polyhedron lacks a face", e));
  const Vec3 &n1 = core.face_normals[ef[0]], &n2 = core.face_normals[ef[1]];
  const Vec3 cr = cross(n1, n2);
  const Real s = norm(cr), c = dot(n1, n2);
  if (!(s > 0)) return {}; // coplanar faces: no wedge
  return {n1, cross(cr / s, n1), std::atan2(s, c), s, c};
}

} // namespace detail

namespace {

using detail::Moments;

Vec3 vertex_mean(const ConvexCore &core) {
  Vec3 p{0, 0, 0};
  for (const Vec3 &v : core.vertices) p += v;
  return p / static_cast<Real>(core.num_vertices());
}

// Each face's fan (x0, xk, xk+1): a prism of height r along the normal and, for a polyhedron, a
// tetrahedron with apex at the reference point. Adds the face areas to `area`.
Moments face_moments(const ConvexCore &c, const std::vector<Vec3> &x, Real r, Real &area) {
  Moments m;
  for (int f = 0; f < c.num_faces(); ++f) {
    const int begin = c.face_offsets[f], n = c.face_size(f);
    const Vec3 &normal = c.face_normals[f];
    const Vec3 &x0 = x[c.face_vertices[begin]];
    for (int k = 1; k + 1 < n; ++k) {
      const Vec3 &x1 = x[c.face_vertices[begin + k]], &x2 = x[c.face_vertices[begin + k + 1]];
      area += dot(normal, cross(x1 - x0, x2 - x0)) / 2;
      m += detail::triangle_prism_moments(x0, x1, x2, normal, r);
      if (c.kind == CoreKind::Polyhedron) m += detail::tetrahedron_moments(x0, x1, x2);
    }
  }
  return m;
}

// Wedges along the edges; adds Σ φ_e ℓ_e to `measure`.
Moments edge_moments(const ConvexCore &c, const std::vector<Vec3> &x, Real r, Real &measure) {
  Moments m;
  for (int e = 0; e < c.num_edges(); ++e) {
    const Vec3 &a = x[c.edges[e][0]];
    const Vec3 d = x[c.edges[e][1]] - a;
    const Real len = norm(d);
    if (!(len > 0)) continue;
    const detail::WedgeAngle w = detail::edge_wedge_angle(c, e);
    measure += w.phi * len;
    m += detail::wedge_moments(a, d / len, len, w, r);
  }
  return m;
}

// Sectors at the vertices; adds Σ |Ω_v| (4π up to rounding) to `solid_angle`.
Moments vertex_moments(const ConvexCore &c, const std::vector<Vec3> &x, Real r, Real &solid_angle) {
  Moments m;
  for (int v = 0; v < c.num_vertices(); ++v) {
    const NormalCone cone = vertex_normal_cone(c, v);
    solid_angle += cone.solid_angle;
    m += detail::sector_moments(x[v], cone, r);
  }
  return m;
}

// Centroid c = p0 + ∫x/V and inertia tr(C) I − C with C = ∫x xᵀ − V c cᵀ (x from p0).
MassProperties assemble(const Moments &m, const Vec3 &p0) {
  MassProperties props;
  props.volume = m.volume;
  if (!(m.volume > 0)) {
    props.centroid = p0;
    return props;
  }
  const Vec3 c = m.first / m.volume;
  const Mat3 cov = m.second + (-m.volume) * outer(c, c);
  const Real trace = cov(0, 0) + cov(1, 1) + cov(2, 2);
  props.centroid = p0 + c;
  props.inertia = trace * Mat3::identity() + Real(-1) * cov;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < i; ++j) props.inertia(i, j) = props.inertia(j, i);
  return props;
}

void check_inputs(const ConvexCore &core, Real radius) {
  POLYDEM_VERIFY(std::isfinite(radius) && radius >= 0,
                 fmt::format("dilation radius must be finite and >= 0, got {}", radius));
  POLYDEM_VERIFY(core.num_vertices() > 0, "the core has no vertices");
  for (const Vec3 &v : core.vertices)
    POLYDEM_VERIFY(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z),
                   fmt::format("core vertex ({}, {}, {}) is not finite", v.x, v.y, v.z));
}

} // namespace

MassProperties dilated_mass_properties(const ConvexCore &core, Real radius) {
  check_inputs(core, radius);
  const Vec3 p0 = vertex_mean(core);
  std::vector<Vec3> x(core.vertices);
  for (Vec3 &v : x) v -= p0;
  Real core_area = 0, edge_measure = 0, solid_angle = 0;
  Moments m = face_moments(core, x, radius, core_area);
  m += edge_moments(core, x, radius, edge_measure);
  m += vertex_moments(core, x, radius, solid_angle);
  MassProperties props = assemble(m, p0);
  props.surface_area = core_area + edge_measure * radius + solid_angle * radius * radius;
  return props;
}

Real mean_curvature_integral(const ConvexCore &core) {
  Real sum = 0;
  for (int e = 0; e < core.num_edges(); ++e) {
    const Real len = norm(core.vertices[core.edges[e][1]] - core.vertices[core.edges[e][0]]);
    if (len > 0) sum += detail::edge_wedge_angle(core, e).phi * len;
  }
  return sum / 2;
}

} // namespace polydem::geometry
