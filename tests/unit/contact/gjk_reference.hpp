#pragma once
// Brute-force references for the GJK tests: the distance between two posed convex cores as the
// minimum over all feature pairs (vertex-vertex, vertex-edge, edge-edge, vertex-face with the
// projection inside the face), and the separation along an axis from all vertices.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "polydem/contact/core_view.hpp"

namespace polydem::test {

/// A core's vertices, edges and faces in the world frame.
struct WorldCore {
  std::vector<Vec3> v;
  std::vector<std::array<int, 2>> e;
  std::vector<std::vector<int>> f;
  std::vector<Vec3> normal;
};

inline WorldCore to_world(const contact::CoreView &c, const contact::Pose &p) {
  WorldCore w;
  for (int i = 0; i < c.num_vertices; ++i) w.v.push_back(p.x + p.scale * rotate(p.q, c.vertices[i]));
  for (int i = 0; i < c.num_edges; ++i) w.e.push_back({c.edges[2 * i], c.edges[2 * i + 1]});
  for (int i = 0; i < c.num_faces; ++i) {
    w.f.emplace_back(c.face_vertices + c.face_offsets[i], c.face_vertices + c.face_offsets[i + 1]);
    w.normal.push_back(rotate(p.q, c.face_normals[i]));
  }
  return w;
}

/// Closest points of segments p1 q1 and p2 q2 (Ericson, Real-Time Collision Detection 5.1.9).
inline void closest_segments(Vec3 p1, Vec3 q1, Vec3 p2, Vec3 q2, Vec3 &c1, Vec3 &c2) {
  const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const Real a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  auto clamp01 = [](Real t) { return std::clamp(t, Real(0), Real(1)); };
  Real s = 0, t = 0;
  if (a > 0 && e > 0) {
    const Real b = dot(d1, d2), c = dot(d1, r), denom = a * e - b * b;
    s = denom > 0 ? clamp01((b * f - c * e) / denom) : 0;
    t = (b * s + f) / e;
    if (t < 0) {
      t = 0;
      s = clamp01(-c / a);
    } else if (t > 1) {
      t = 1;
      s = clamp01((b - c) / a);
    }
  } else if (a > 0) {
    s = clamp01(-dot(d1, r) / a);
  } else if (e > 0) {
    t = clamp01(f / e);
  }
  c1 = p1 + s * d1;
  c2 = p2 + t * d2;
}

struct ClosestPair {
  Real distance = std::numeric_limits<Real>::infinity();
  Vec3 pa{0, 0, 0}, pb{0, 0, 0};
  void offer(const Vec3 &x, const Vec3 &y) {
    const Real d = norm(y - x);
    if (d < distance) {
      distance = d;
      pa = x;
      pb = y;
    }
  }
};

/// Vertex p against every face of c whose plane projection of p lies inside it.
inline void vertex_faces(const Vec3 &p, const WorldCore &c, bool p_is_a, ClosestPair &best) {
  for (std::size_t f = 0; f < c.f.size(); ++f) {
    const std::vector<int> &fv = c.f[f];
    const Vec3 n = c.normal[f];
    bool inside = true;
    for (std::size_t k = 0; k < fv.size() && inside; ++k) {
      const Vec3 a = c.v[fv[k]], b = c.v[fv[(k + 1) % fv.size()]];
      inside = dot(cross(b - a, p - a), n) >= 0;
    }
    if (!inside) continue;
    const Vec3 q = p - dot(p - c.v[fv[0]], n) * n;
    if (p_is_a)
      best.offer(p, q);
    else
      best.offer(q, p);
  }
}

/// Segments of a core: its edges, or its single vertex as a zero-length segment (point core).
inline std::vector<std::array<Vec3, 2>> segments(const WorldCore &c) {
  std::vector<std::array<Vec3, 2>> s;
  for (const auto &e : c.e) s.push_back({c.v[e[0]], c.v[e[1]]});
  for (const Vec3 &x : c.v) s.push_back({x, x}); // vertex-edge and vertex-vertex pairs
  return s;
}

/// Minimum over all feature pairs; exact for disjoint cores (for overlapping ones it is the
/// distance between some boundary features, so use `separation` to tell the cases apart).
inline ClosestPair brute_distance(const WorldCore &a, const WorldCore &b) {
  ClosestPair best;
  const auto sa = segments(a), sb = segments(b);
  for (const auto &x : sa)
    for (const auto &y : sb) {
      Vec3 c1, c2;
      closest_segments(x[0], x[1], y[0], y[1], c1, c2);
      best.offer(c1, c2);
    }
  for (const Vec3 &p : a.v) vertex_faces(p, b, true, best);
  for (const Vec3 &p : b.v) vertex_faces(p, a, false, best);
  return best;
}

/// min_B dot(n, x) - max_A dot(n, x) over the vertices.
inline Real separation(const WorldCore &a, const WorldCore &b, const Vec3 &n) {
  Real max_a = -std::numeric_limits<Real>::infinity(), min_b = std::numeric_limits<Real>::infinity();
  for (const Vec3 &x : a.v) max_a = std::max(max_a, dot(n, x));
  for (const Vec3 &x : b.v) min_b = std::min(min_b, dot(n, x));
  return min_b - max_a;
}

/// Largest separation over the candidate axes of the Minkowski difference's facets (face normals,
/// edge-edge cross products): negative means the cores overlap. Needs a face on one side.
inline Real sat_max(const WorldCore &a, const WorldCore &b) {
  Real best = -std::numeric_limits<Real>::infinity();
  auto offer = [&](const Vec3 &n) {
    if (norm2(n) > 1e-24) best = std::max({best, separation(a, b, n), separation(a, b, -n)});
  };
  for (const Vec3 &n : a.normal) offer(n);
  for (const Vec3 &n : b.normal) offer(n);
  for (const auto &ea : a.e)
    for (const auto &eb : b.e)
      offer(normalized(cross(normalized(a.v[ea[1]] - a.v[ea[0]]), normalized(b.v[eb[1]] - b.v[eb[0]]))));
  return best;
}

enum class Relation { Disjoint, Overlap, Touching };

struct Reference {
  Relation relation = Relation::Touching;
  Real distance = 0; ///< exact where Disjoint
  Vec3 axis{0, 0, 0};
};

/// Disjoint: the closest-pair direction separates the cores by the distance; Overlap: no plane
/// separates them by more than -rel * size (a penetration); Touching: neither, within rel * size.
inline Reference reference(const WorldCore &a, const WorldCore &b, Real size, Real rel = 1e-9) {
  Reference r;
  const ClosestPair cp = brute_distance(a, b);
  r.distance = cp.distance;
  if (cp.distance > rel * size) {
    r.axis = (cp.pb - cp.pa) / cp.distance;
    if (separation(a, b, r.axis) > 0.5 * cp.distance) {
      r.relation = Relation::Disjoint;
      return r;
    }
  }
  const bool solid = !a.normal.empty() || !b.normal.empty();
  r.relation = solid && sat_max(a, b) < -rel * size ? Relation::Overlap : Relation::Touching;
  return r;
}

} // namespace polydem::test
