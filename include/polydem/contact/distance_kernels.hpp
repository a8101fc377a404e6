#pragma once
// Clamped distances between points, segments and convex polygons (any frame). Used where a
// conservative or exact distance is needed outside the classification rules: the reference
// intersection test and the fast detector's pruning.

#include <algorithm>
#include <cmath>

#include "polydem/contact/pair_frame.hpp"

namespace polydem::contact {

/// Closest distance of two segments (a point is a segment of length 0), clamped.
POLYDEM_HD inline Real segment_distance(const Vec3 &p0, const Vec3 &p1, const Vec3 &q0, const Vec3 &q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const Real a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  Real s = 0, t = 0;
  if (a <= 0 && e <= 0) return norm(r);
  if (a <= 0) {
    t = std::clamp(f / e, Real(0), Real(1));
  } else {
    const Real c = dot(d1, r);
    if (e <= 0) {
      s = std::clamp(-c / a, Real(0), Real(1));
    } else {
      const Real b = dot(d1, d2), denom = a * e - b * b;
      s = denom > 0 ? std::clamp((b * f - c * e) / denom, Real(0), Real(1)) : 0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, Real(0), Real(1));
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, Real(0), Real(1));
      }
    }
  }
  return norm((p0 + s * d1) - (q0 + t * d2));
}

/// Distance from p to the segment a-b.
POLYDEM_HD inline Real point_segment_distance(const Vec3 &p, const Vec3 &a, const Vec3 &b) {
  const Vec3 d = b - a;
  const Real len2 = dot(d, d);
  const Real t = len2 > 0 ? std::clamp(dot(p - a, d) / len2, Real(0), Real(1)) : Real(0);
  return norm(p - (a + t * d));
}

/// A lower bound of the distance from p (core frame, scale s) to face f of the core: the plane
/// distance |h|, combined with how far p lies outside the face's most violated edge line, o:
/// the face lies in the half-plane inside that edge, so its distance is at least √(h² + o²).
/// Exact when p projects inside the face.
POLYDEM_HD inline Real point_face_distance_lower(const CoreView &c, Real s, int f, const Vec3 &p) {
  const int begin = c.face_offsets[f], end = c.face_offsets[f + 1];
  Real outside = 0;
  for (int k = begin; k < end; ++k)
    outside = std::max(outside, -dot(p - scaled_vertex(c, s, c.face_vertices[k]), c.half_edge_inward[k]));
  const Real h = dot(p - scaled_vertex(c, s, c.face_vertices[begin]), c.face_normals[f]);
  return std::sqrt(h * h + outside * outside);
}

} // namespace polydem::contact
