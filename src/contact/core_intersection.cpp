// Brute-force core intersection (the reference for GJK's): two convex cores overlap iff a vertex
// of one lies inside the other (polyhedra), an edge of one passes through a face of the other, or,
// for cores without faces (points, segments), their distance vanishes.

#include <algorithm>
#include <cmath>

#include "pair_contacts.hpp"
#include "polydem/contact/distance_kernels.hpp"

namespace polydem::contact {

namespace {

/// Points closer than this (relative to the cores' size) count as touching.
constexpr Real kTouchRel = 1e-12;

bool point_inside_polyhedron(const CoreView &c, Real s, const Vec3 &p) {
  if (c.num_faces < 4) return false; // a polygon's two faces bound no volume
  for (int f = 0; f < c.num_faces; ++f)
    if (dot(p - scaled_vertex(c, s, c.face_vertices[c.face_offsets[f]]), c.face_normals[f]) > 0) return false;
  return true;
}

/// Does segment p0-p1 (in c's frame) pass through face f of c?
bool segment_through_face(const CoreView &c, Real s, int f, const Vec3 &p0, const Vec3 &p1) {
  const Vec3 v0 = scaled_vertex(c, s, c.face_vertices[c.face_offsets[f]]);
  const Real h0 = dot(p0 - v0, c.face_normals[f]), h1 = dot(p1 - v0, c.face_normals[f]);
  if ((h0 > 0 && h1 > 0) || (h0 < 0 && h1 < 0) || h0 == h1) return false;
  const Vec3 x = p0 + (h0 / (h0 - h1)) * (p1 - p0);
  for (int k = c.face_offsets[f]; k < c.face_offsets[f + 1]; ++k)
    if (half_edge_side(c, s, k, x) < 0) return false;
  return true;
}

/// Edges of `e` (mapped by to_c into c's frame) through faces of c, or vertices of e inside c.
template <class Map> bool penetrates(const CoreView &e, Real se, const CoreView &c, Real sc, Map to_c) {
  for (int i = 0; i < e.num_vertices; ++i)
    if (point_inside_polyhedron(c, sc, to_c(scaled_vertex(e, se, i)))) return true;
  for (int k = 0; k < e.num_edges; ++k) {
    const Vec3 p0 = to_c(scaled_vertex(e, se, e.edges[2 * k])), p1 = to_c(scaled_vertex(e, se, e.edges[2 * k + 1]));
    for (int f = 0; f < c.num_faces; ++f)
      if (segment_through_face(c, sc, f, p0, p1)) return true;
  }
  return false;
}

Vec3 last_vertex(const CoreView &c, Real s) { return scaled_vertex(c, s, c.num_vertices - 1); }

} // namespace

bool cores_intersect_reference(const CoreView &a, const CoreView &b, const PairFrame &fr) {
  if (penetrates(b, fr.sb, a, fr.sa, [&](const Vec3 &x) { return fr.b_to_a(x); })) return true;
  if (penetrates(a, fr.sa, b, fr.sb, [&](const Vec3 &x) { return fr.a_to_b(x); })) return true;
  if (a.num_faces > 0 || b.num_faces > 0) return false;
  // Points and segments: first and last vertex span the core.
  const Real size = fr.sa * a.core_radius + fr.sb * b.core_radius;
  const Real d = segment_distance(scaled_vertex(a, fr.sa, 0), last_vertex(a, fr.sa),
                                  fr.b_to_a(scaled_vertex(b, fr.sb, 0)), fr.b_to_a(last_vertex(b, fr.sb)));
  return d <= kTouchRel * std::max(size, Real(1e-300));
}

} // namespace polydem::contact
