#pragma once
// Feature tests of the narrow phase, shared by the reference and the fast detector so that both
// decide every borderline case with the same arithmetic (their outputs are compared exactly).
//
// Ownership: a point p outside a convex core lies in the Voronoi region of exactly one feature:
//   face f    p − q ∥ n_f with q strictly inside f        (h = (p − v)·n_f > 0, all sides > 0)
//   edge e    q strictly inside e, (p − q)·t_k ≤ 0 for the in-face inward normals t_k of its faces
//   vertex v  (p − v)·u_k ≤ 0 for the unit directions u_k of its edges, away from v
// Regions are open at the feature's relative interior and closed on its normal cone; a face and
// its edge (an edge and its vertex) evaluate the very same expression on either side of the
// shared boundary, so in floating point too no point is owned twice by neighbours.
// Cone acceptance (tolerant): the contact direction n (unit, away from the core) lies within the
// angular tolerance α of the feature's normal cone: n·u_k ≤ sin α (vertex), n·t_k ≤ sin α (edge).

#include <algorithm>
#include <limits>

#include "polydem/contact/pair_frame.hpp"

namespace polydem::contact {

/// sin² of the smallest angle between two edges that are not treated as parallel.
inline constexpr Real kEdgeParallelSin2 = 1e-12;

struct PointProjection {
  Vec3 q{0, 0, 0}; ///< closest point on the feature (same frame as p)
  Real dist = 0;   ///< |p − q|
};

/// (p − v_k)·t_k for half-edge k of a face: > 0 on the face's side of that edge.
POLYDEM_HD inline Real half_edge_side(const CoreView &c, Real s, int k, const Vec3 &p) {
  return dot(p - scaled_vertex(c, s, c.face_vertices[k]), c.half_edge_inward[k]);
}

POLYDEM_HD inline bool face_owns_point(const CoreView &c, Real s, int f, const Vec3 &p, PointProjection &out) {
  const int begin = c.face_offsets[f], end = c.face_offsets[f + 1];
  const Vec3 n = c.face_normals[f];
  const Real h = dot(p - scaled_vertex(c, s, c.face_vertices[begin]), n);
  if (!(h > 0)) return false;
  for (int k = begin; k < end; ++k)
    if (!(half_edge_side(c, s, k, p) > 0)) return false;
  out.q = p - h * n;
  out.dist = h;
  return true;
}

POLYDEM_HD inline bool edge_owns_point(const CoreView &c, Real s, int e, const Vec3 &p, PointProjection &out) {
  const Vec3 a = scaled_vertex(c, s, c.edges[2 * e]), b = scaled_vertex(c, s, c.edges[2 * e + 1]);
  const Vec3 u = c.edge_dirs[e];
  const Real ta = dot(p - a, u);
  if (!(ta > 0) || !(dot(p - b, u) < 0)) return false;
  for (int side = 0; side < 2; ++side) {
    const int k = c.edge_face_half_edge[2 * e + side];
    if (k >= 0 && half_edge_side(c, s, k, p) > 0) return false;
  }
  out.q = a + ta * u;
  out.dist = norm(p - out.q);
  return true;
}

POLYDEM_HD inline bool vertex_owns_point(const CoreView &c, Real s, int i, const Vec3 &p, PointProjection &out) {
  const Vec3 v = scaled_vertex(c, s, i);
  for (int k = c.vertex_edge_offsets[i]; k < c.vertex_edge_offsets[i + 1]; ++k) {
    const int e = c.vertex_edges[k];
    const Real t = dot(p - v, c.edge_dirs[e]);
    if (c.edges[2 * e] == i ? t > 0 : t < 0) return false;
  }
  out.q = v;
  out.dist = norm(p - v);
  return true;
}

// Owner gaps: how far p must move, at least, before the feature can own it (0 when it may own it
// now) — the largest violation of its ownership constraints above, each linear in p with a unit
// gradient, so 1-Lipschitz. A point that moves less than the gap stays unowned.

POLYDEM_HD inline Real face_owner_gap(const CoreView &c, Real s, int f, const Vec3 &p) {
  const int begin = c.face_offsets[f], end = c.face_offsets[f + 1];
  Real gap = -dot(p - scaled_vertex(c, s, c.face_vertices[begin]), c.face_normals[f]);
  for (int k = begin; k < end; ++k) gap = std::max(gap, -half_edge_side(c, s, k, p));
  return std::max(gap, Real(0));
}

POLYDEM_HD inline Real edge_owner_gap(const CoreView &c, Real s, int e, const Vec3 &p) {
  const Vec3 u = c.edge_dirs[e];
  Real gap =
      std::max(-dot(p - scaled_vertex(c, s, c.edges[2 * e]), u), dot(p - scaled_vertex(c, s, c.edges[2 * e + 1]), u));
  for (int side = 0; side < 2; ++side) {
    const int k = c.edge_face_half_edge[2 * e + side];
    if (k >= 0) gap = std::max(gap, half_edge_side(c, s, k, p));
  }
  return std::max(gap, Real(0));
}

POLYDEM_HD inline Real vertex_owner_gap(const CoreView &c, Real s, int i, const Vec3 &p) {
  const Vec3 v = scaled_vertex(c, s, i);
  Real gap = 0;
  for (int k = c.vertex_edge_offsets[i]; k < c.vertex_edge_offsets[i + 1]; ++k) {
    const int e = c.vertex_edges[k];
    const Real t = dot(p - v, c.edge_dirs[e]);
    gap = std::max(gap, c.edges[2 * e] == i ? t : -t);
  }
  return gap;
}

/// How far the unit n (body frame, pointing away from the core) leans out of vertex i's normal
/// cone: the largest n·u over the unit edge directions u leaving i (−∞ for none). The cone with
/// tolerance sin α accepts n when the lean is not above sin α: one pass serves both tolerances.
POLYDEM_HD inline Real vertex_cone_lean(const CoreView &c, int i, const Vec3 &n) {
  Real lean = -std::numeric_limits<Real>::infinity();
  for (int k = c.vertex_edge_offsets[i]; k < c.vertex_edge_offsets[i + 1]; ++k) {
    const int e = c.vertex_edges[k];
    const Real t = dot(n, c.edge_dirs[e]), out = c.edges[2 * e] == i ? t : -t;
    if (out > lean) lean = out;
  }
  return lean;
}

/// The same for edge e's normal wedge: the largest n·t over its faces' inward half-edge normals t
/// (the wedge with tolerance sin α accepts n when the lean is not above sin α).
POLYDEM_HD inline Real edge_cone_lean(const CoreView &c, int e, const Vec3 &n) {
  Real lean = -std::numeric_limits<Real>::infinity();
  for (int side = 0; side < 2; ++side) {
    const int k = c.edge_face_half_edge[2 * e + side];
    if (k < 0) continue;
    const Real t = dot(n, c.half_edge_inward[k]);
    if (t > lean) lean = t;
  }
  return lean;
}

struct EdgeEdgeProjection {
  Vec3 pa{0, 0, 0}, pb{0, 0, 0}; ///< closest points on edge a and edge b
  Real dist = 0;
};

/// Closest points of two non-parallel edges a0 + s·ua (0 < s < la) and b0 + t·ub (0 < t < lb),
/// both strictly inside their edges; false for parallel edges (left to their end vertices).
POLYDEM_HD inline bool edge_edge_interior(const Vec3 &a0, const Vec3 &ua, Real la, const Vec3 &b0, const Vec3 &ub,
                                          Real lb, EdgeEdgeProjection &out) {
  const Vec3 w = a0 - b0;
  const Real c = dot(ua, ub), denom = 1 - c * c;
  if (!(denom > kEdgeParallelSin2)) return false;
  const Real d = dot(ua, w), e = dot(ub, w);
  const Real s = (c * e - d) / denom, t = (e - c * d) / denom;
  if (!(s > 0 && s < la && t > 0 && t < lb)) return false;
  out.pa = a0 + s * ua;
  out.pb = b0 + t * ub;
  out.dist = norm(out.pb - out.pa);
  return true;
}

} // namespace polydem::contact
