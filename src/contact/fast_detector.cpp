// The fast detector: GJK (warm-started) proves most pairs apart at once; otherwise its axis n
// (unit, A towards B) bounds a slab outside which no feature can be within reach:
//   p ∈ A within reach of B  ⇒  n·p > min_B n·x − reach,   q ∈ B within reach of A  ⇒  n·q < max_A n·x + reach
// (|n| = 1), with a small relative margin for rounding. Only features with a vertex inside the
// slab are tested, with the very routines of the reference, so the contact sets are identical.

#include <algorithm>
#include <limits>

#include "pair_contacts.hpp"

namespace polydem::contact {

namespace {

constexpr Real kPruneRel = 1e-9;

/// Candidate features of one core: vertices with flag[v], edges and faces touching one.
struct Candidates {
  int vertices[kMaxCoreFeatures], edges[kMaxCoreFeatures], faces[kMaxCoreFeatures];
  bool flag[kMaxCoreFeatures];
  int nv = 0, ne = 0, nf = 0;

  detail::FeatureList list() const { return {vertices, nv, edges, ne, faces, nf}; }
};

/// side > 0: keep vertices with height > threshold; side < 0: height < threshold.
template <class Height> void select(const CoreView &c, Height height, Real threshold, int side, Candidates &out) {
  for (int i = 0; i < c.num_vertices; ++i) {
    const Real h = height(i);
    out.flag[i] = side > 0 ? h > threshold : h < threshold;
    if (out.flag[i]) out.vertices[out.nv++] = i;
  }
  for (int e = 0; e < c.num_edges; ++e)
    if (out.flag[c.edges[2 * e]] || out.flag[c.edges[2 * e + 1]]) out.edges[out.ne++] = e;
  for (int f = 0; f < c.num_faces; ++f)
    for (int k = c.face_offsets[f]; k < c.face_offsets[f + 1]; ++k)
      if (out.flag[c.face_vertices[k]]) {
        out.faces[out.nf++] = f;
        break;
      }
}

} // namespace

void detect_fast(const CoreView &a, const Pose &pa, const CoreView &b, const Pose &pb, const DetectorOptions &opt,
                 GjkCache &cache, ContactBuffer &out) {
  out.count = 0;
  out.status = DetectStatus::Ok;
  const detail::PairContext ctx = detail::make_context(a, pa, b, pb, opt);
  const PairFrame &fr = ctx.frame;
  const Real margin = kPruneRel * (ctx.reach + fr.sa * a.core_radius + fr.sb * b.core_radius);
  const GjkResult g = gjk_distance(a, pa, b, pb, ctx.reach + margin, cache);
  if (g.intersect) {
    out.status = DetectStatus::CoresIntersect;
    return;
  }
  if (g.gap >= ctx.reach + margin) return;

  const Vec3 n = rotate_inv(pa.q, g.axis), nb = fr.dir_a_to_b(n);
  const Real offset_b = dot(n, fr.t_rel);
  const auto height_a = [&](int i) { return fr.sa * dot(n, a.vertices[i]); };
  const auto height_b = [&](int j) { return fr.sb * dot(nb, b.vertices[j]) + offset_b; };
  Real max_a = -std::numeric_limits<Real>::infinity(), min_b = std::numeric_limits<Real>::infinity();
  for (int i = 0; i < a.num_vertices; ++i) max_a = std::max(max_a, height_a(i));
  for (int j = 0; j < b.num_vertices; ++j) min_b = std::min(min_b, height_b(j));

  Candidates ca, cb;
  select(a, height_a, min_b - ctx.reach - margin, +1, ca);
  select(b, height_b, max_a + ctx.reach + margin, -1, cb);
  const detail::FeatureList la = ca.list(), lb = cb.list();
  for (int k = 0; k < ca.nv; ++k) detail::vertex_a_contacts(ctx, ca.vertices[k], lb, out);
  for (int k = 0; k < cb.nv; ++k) detail::vertex_b_contacts(ctx, cb.vertices[k], la, out);
  for (int kb = 0; kb < cb.ne; ++kb) {
    const int eb = cb.edges[kb];
    const Vec3 b0 = fr.b_to_a(scaled_vertex(b, fr.sb, b.edges[2 * eb]));
    for (int ka = 0; ka < ca.ne; ++ka) detail::edge_edge_contact(ctx, ca.edges[ka], eb, b0, out);
  }
  detail::finish_contacts(ctx, out);
}

} // namespace polydem::contact
