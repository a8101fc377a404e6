#pragma once
// Internal to the contact module: the GJK sub-algorithm. Given a simplex of 1 to 4 points of the
// Minkowski difference, finds the point v of their convex hull closest to the origin and reduces
// the simplex to the smallest subset whose hull contains v. Signed-volume variant (Montanari,
// Petrinic, Barbieri 2017): barycentric coordinates are ratios of signed volumes/areas, a
// sub-simplex is tried only where a coordinate's sign disagrees with the total's, and a
// degenerate (flat / collinear) simplex has a zero total, so all its faces are tried. No
// threshold decides between regions; only a collinear triangle (zero normal) is special-cased.

#include "polydem/core/vec3.hpp"

namespace polydem::contact::detail {

struct Simplex {
  Vec3 p[4];        ///< points of the Minkowski difference B - A
  int ia[4], ib[4]; ///< the support vertices of A and B behind each point
  int n = 0;
};

POLYDEM_HD inline bool same_sign(Real x, Real y) { return (x > 0 && y > 0) || (x < 0 && y < 0); }

/// The sub-simplex of s made of the points whose bit is set in `mask`.
POLYDEM_HD inline Simplex sub_simplex(const Simplex &s, int mask) {
  Simplex t;
  for (int i = 0; i < s.n; ++i)
    if (mask & (1 << i)) {
      t.p[t.n] = s.p[i];
      t.ia[t.n] = s.ia[i];
      t.ib[t.n] = s.ib[i];
      ++t.n;
    }
  return t;
}

/// Segment p0 p1: closest point by projection, clamped to the end points.
POLYDEM_HD inline Vec3 closest_on_segment(Simplex &s) {
  const Vec3 a = s.p[0], t = s.p[1] - s.p[0];
  const Real tt = norm2(t), mu = tt > 0 ? -dot(a, t) / tt : Real(0);
  if (mu <= 0) {
    s = sub_simplex(s, 1);
    return a;
  }
  if (mu >= 1) {
    s = sub_simplex(s, 2);
    return s.p[0];
  }
  return a + mu * t;
}

/// Of the sub-simplices of s in `masks` (count of them), the one closest to the origin.
template <class Solve> POLYDEM_HD inline Vec3 best_of(Simplex &s, const int *masks, int count, Solve solve) {
  Simplex best;
  Vec3 v_best{0, 0, 0};
  Real d_best = -1;
  for (int k = 0; k < count; ++k) {
    Simplex t = sub_simplex(s, masks[k]);
    const Vec3 v = solve(t);
    const Real d = norm2(v);
    if (d_best < 0 || d < d_best) {
      d_best = d;
      v_best = v;
      best = t;
    }
  }
  s = best;
  return v_best;
}

/// 2-d signed area of (p, q, r) in the coordinate plane (i, j).
POLYDEM_HD inline Real area2(const Vec3 &p, const Vec3 &q, const Vec3 &r, int i, int j) {
  return (q[i] - p[i]) * (r[j] - p[j]) - (q[j] - p[j]) * (r[i] - p[i]);
}

/// Triangle p0 p1 p2: projection of the origin on its plane, barycentric coordinates from areas
/// in the coordinate plane where the triangle's projection is largest.
POLYDEM_HD inline Vec3 closest_on_triangle(Simplex &s) {
  const Vec3 a = s.p[0], b = s.p[1], c = s.p[2];
  const Vec3 nrm = cross(b - a, c - a);
  const Real nn = norm2(nrm);
  int masks[3], count = 0;
  if (nn > 0) {
    const Vec3 p0 = (dot(a, nrm) / nn) * nrm;
    const Real ax = std::fabs(nrm.x), ay = std::fabs(nrm.y), az = std::fabs(nrm.z);
    const int k = (ax >= ay && ax >= az) ? 0 : (ay >= az ? 1 : 2);
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const Real total = nrm[k]; // == area2(a, b, c, i, j) for the cyclic order (i, j, k)
    const Real c0 = area2(p0, b, c, i, j), c1 = area2(a, p0, c, i, j), c2 = area2(a, b, p0, i, j);
    const bool s0 = same_sign(c0, total), s1 = same_sign(c1, total), s2 = same_sign(c2, total);
    if (s0 && s1 && s2) return p0;
    if (!s0) masks[count++] = 6; // edge p1 p2
    if (!s1) masks[count++] = 5; // edge p0 p2
    if (!s2) masks[count++] = 3; // edge p0 p1
  } else {
    masks[0] = 6;
    masks[1] = 5;
    masks[2] = 3;
    count = 3;
  }
  return best_of(s, masks, count, [](Simplex &t) { return closest_on_segment(t); });
}

/// Signed volume of the tetrahedron (p, q, r, u).
POLYDEM_HD inline Real volume6(const Vec3 &p, const Vec3 &q, const Vec3 &r, const Vec3 &u) {
  return dot(q - p, cross(r - p, u - p));
}

/// Tetrahedron p0..p3: the origin inside (all signed volumes agree) keeps all four points and
/// returns 0; otherwise the best of the faces seen from the origin.
POLYDEM_HD inline Vec3 closest_on_tetrahedron(Simplex &s) {
  const Vec3 a = s.p[0], b = s.p[1], c = s.p[2], d = s.p[3], o{0, 0, 0};
  const Real total = volume6(a, b, c, d);
  const Real cv[4] = {volume6(o, b, c, d), volume6(a, o, c, d), volume6(a, b, o, d), volume6(a, b, c, o)};
  int masks[4], count = 0;
  for (int m = 0; m < 4; ++m)
    if (!same_sign(cv[m], total)) masks[count++] = 15 & ~(1 << m);
  if (count == 0) return o;
  return best_of(s, masks, count, [](Simplex &t) { return closest_on_triangle(t); });
}

/// Closest point of the simplex to the origin; reduces s to the points that support it
/// (s.n == 4 on return: the origin is inside the tetrahedron).
POLYDEM_HD inline Vec3 closest_on_simplex(Simplex &s) {
  switch (s.n) {
  case 1:
    return s.p[0];
  case 2:
    return closest_on_segment(s);
  case 3:
    return closest_on_triangle(s);
  default:
    return closest_on_tetrahedron(s);
  }
}

} // namespace polydem::contact::detail
