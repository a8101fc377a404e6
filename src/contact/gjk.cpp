// GJK distance between two posed convex cores (van den Bergen's formulation, signed-volume
// sub-algorithm in gjk_simplex.hpp), warm-started from a cached axis, with an early exit as soon
// as a separating plane proves the cores at least stop_gap apart.
//
// Frame: world orientation, origin at A's position (so large coordinates do not cancel).
// The Minkowski difference is D = B - A; its point closest to the origin is v = p_B - p_A, and
// the axis n = v / |v| points from A towards B. The support of D in the direction -n is
// w = s_B(-n) - s_A(n), so dot(n, w) = min_B n.x - max_A n.x is the gap along n: a lower bound
// of the distance (n defines a separating plane), while |v| is an upper bound.

#include "polydem/contact/gjk.hpp"

#include "gjk_simplex.hpp"

namespace polydem::contact {

POLYDEM_HD int support_vertex(const CoreView &c, const Vec3 &dir_body, int hint) {
  int v = (hint >= 0 && hint < c.num_vertices) ? hint : 0;
  Real best = dot(c.vertices[v], dir_body);
  for (;;) {
    // Steepest ascent over the neighbours; a vertex with no strictly better neighbour is a
    // global maximum of a linear function on a convex polytope.
    int next = v;
    for (int k = c.vertex_edge_offsets[v]; k < c.vertex_edge_offsets[v + 1]; ++k) {
      const int e = c.vertex_edges[k];
      const int u = c.edges[2 * e] ^ c.edges[2 * e + 1] ^ v; // the other end of edge e
      const Real d = dot(c.vertices[u], dir_body);
      if (d > best) {
        best = d;
        next = u;
      }
    }
    if (next == v) return v;
    v = next;
  }
}

namespace {

using detail::Simplex;

constexpr int kMaxIterations = 64;
constexpr Real kRelTol = 1e-12;       ///< convergence: |v| - gap <= kRelTol |v| + kAbsTol size
constexpr Real kAbsTol = 1e-15;       ///< ... relative to the size of the pair
constexpr Real kIntersectTol = 1e-12; ///< |v| <= kIntersectTol size: the cores touch or overlap

struct Body {
  const CoreView *c;
  Quat q;
  Real s;
  Vec3 x; ///< position relative to A's
};

struct Support {
  Vec3 n;   ///< the (unit) direction it was taken along
  Real gap; ///< min_B n.x - max_A n.x
  int ia, ib;
};

/// Support vertices of A along n and of B along -n, and the gap along n. The gap uses body-frame
/// dot products (rotations preserve them), so this costs two rotations and two hill climbs.
POLYDEM_HD inline Support support_along(const Body &a, const Body &b, const Vec3 &n, int hint_a, int hint_b) {
  const Vec3 da = rotate_inv(a.q, n), db = rotate_inv(b.q, -n);
  Support sp;
  sp.n = n;
  sp.ia = support_vertex(*a.c, da, hint_a);
  sp.ib = support_vertex(*b.c, db, hint_b);
  sp.gap = dot(n, b.x) - b.s * dot(db, b.c->vertices[sp.ib]) - a.s * dot(da, a.c->vertices[sp.ia]);
  return sp;
}

/// The point of the Minkowski difference behind a support pair.
POLYDEM_HD inline Vec3 difference_point(const Body &a, const Body &b, const Support &sp) {
  return (b.x + b.s * rotate(b.q, b.c->vertices[sp.ib])) - a.s * rotate(a.q, a.c->vertices[sp.ia]);
}

POLYDEM_HD inline bool in_simplex(const Simplex &s, const Support &sp) {
  for (int i = 0; i < s.n; ++i)
    if (s.ia[i] == sp.ia && s.ib[i] == sp.ib) return true;
  return false;
}

/// Fills the result and the cache from the last support pair (taken along the returned axis).
POLYDEM_HD inline GjkResult finish(const Support &sp, Real distance, bool intersect, int iterations, GjkCache &cache) {
  cache.axis = sp.n;
  cache.support_a = sp.ia;
  cache.support_b = sp.ib;
  GjkResult r;
  r.intersect = intersect;
  r.distance = intersect ? Real(0) : distance;
  r.gap = intersect && sp.gap > 0 ? Real(0) : sp.gap;
  r.axis = sp.n;
  r.iterations = iterations;
  return r;
}

/// The GJK iterations from a first support pair `sp` (already checked against stop_gap).
POLYDEM_HD GjkResult iterate(const Body &a, const Body &b, Support sp, Real stop_gap, GjkCache &cache) {
  const Real size = a.s * a.c->core_radius + b.s * b.c->core_radius;
  const Real eps_intersect2 = (kIntersectTol * size) * (kIntersectTol * size);
  Simplex s;
  s.p[0] = difference_point(a, b, sp);
  s.ia[0] = sp.ia;
  s.ib[0] = sp.ib;
  s.n = 1;
  Vec3 v = s.p[0];
  Real vv = norm2(v);
  int it = 1;
  if (vv <= eps_intersect2) return finish(sp, 0, true, it, cache);
  for (;;) {
    const Real dist = std::sqrt(vv);
    sp = support_along(a, b, v / dist, sp.ia, sp.ib);
    ++it;
    if (sp.gap >= stop_gap) return finish(sp, sp.gap, false, it, cache);
    if (dist - sp.gap <= kRelTol * dist + kAbsTol * size || in_simplex(s, sp) || it >= kMaxIterations)
      return finish(sp, dist, false, it, cache);
    s.p[s.n] = difference_point(a, b, sp);
    s.ia[s.n] = sp.ia;
    s.ib[s.n] = sp.ib;
    ++s.n;
    const Vec3 v_new = detail::closest_on_simplex(s);
    const Real vv_new = norm2(v_new);
    if (s.n == 4 || vv_new <= eps_intersect2) return finish(sp, 0, true, it, cache);
    if (vv_new >= vv) return finish(sp, dist, false, it, cache); // no progress (round-off)
    v = v_new;
    vv = vv_new;
  }
}

} // namespace

POLYDEM_HD GjkResult gjk_distance(const CoreView &a, const Pose &pa, const CoreView &b, const Pose &pb, Real stop_gap,
                                  GjkCache &cache) {
  const Body ba{&a, pa.q, pa.scale, {0, 0, 0}};
  const Body bb{&b, pb.q, pb.scale, pb.x - pa.x};
  Vec3 n = cache.axis;
  if (norm2(n) == 0) {
    n = normalized(bb.x);
    if (norm2(n) == 0) n = {1, 0, 0};
  }
  const Support sp = support_along(ba, bb, n, cache.support_a, cache.support_b);
  if (sp.gap >= stop_gap) return finish(sp, sp.gap, false, 1, cache);
  return iterate(ba, bb, sp, stop_gap, cache);
}

} // namespace polydem::contact
