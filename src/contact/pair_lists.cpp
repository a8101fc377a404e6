#include "pair_lists.hpp"

#include "polydem/contact/distance_kernels.hpp"

namespace polydem::contact::detail {

namespace {

struct ListWriter {
  std::uint32_t *out;
  int n = 0;
  bool overflow = false;
  void add(int first, FeatureKind kind, int second) {
    if (n == PairCache::kMaxPairs) {
      overflow = true;
      return;
    }
    out[n++] = pack_pair(first, kind, second);
  }
};

Vec3 vertex_b_in_a(const PairContext &ctx, int j) { return ctx.frame.b_to_a(scaled_vertex(ctx.b, ctx.frame.sb, j)); }

void edge_distance_pairs(const PairContext &ctx, const FeatureList &lf, const Vec3 &p, const CoreView &c, Real s,
                         int first, Real threshold, ListWriter &w) {
  for (int k = 0; k < lf.num_edges; ++k) {
    const int e = lf.edges[k];
    if (point_segment_distance(p, scaled_vertex(c, s, c.edges[2 * e]), scaled_vertex(c, s, c.edges[2 * e + 1])) <
        threshold)
      w.add(first, FeatureKind::Edge, e);
  }
  (void)ctx;
}

void face_distance_pairs(const FeatureList &lf, const Vec3 &p, const CoreView &c, Real s, int first, Real threshold,
                         ListWriter &w) {
  for (int k = 0; k < lf.num_faces; ++k)
    if (point_face_distance(c, s, lf.faces[k], p) < threshold) w.add(first, FeatureKind::Face, lf.faces[k]);
}

} // namespace

bool build_pair_lists(const PairContext &ctx, const FeatureList &ca, const FeatureList &cb, Real threshold,
                      PairCache &cache) {
  const Real sa = ctx.frame.sa, sb = ctx.frame.sb;
  ListWriter va{cache.pairs[0]}, vb{cache.pairs[1]}, ee{cache.pairs[2]};
  for (int k = 0; k < ca.num_vertices; ++k) {
    const int i = ca.vertices[k];
    const Vec3 p_b = ctx.frame.a_to_b(scaled_vertex(ctx.a, sa, i));
    face_distance_pairs(cb, p_b, ctx.b, sb, i, threshold, va);
    edge_distance_pairs(ctx, cb, p_b, ctx.b, sb, i, threshold, va);
    for (int m = 0; m < cb.num_vertices; ++m)
      if (norm(p_b - scaled_vertex(ctx.b, sb, cb.vertices[m])) < threshold)
        va.add(i, FeatureKind::Vertex, cb.vertices[m]);
  }
  for (int k = 0; k < cb.num_vertices; ++k) {
    const int j = cb.vertices[k];
    const Vec3 p_a = vertex_b_in_a(ctx, j);
    face_distance_pairs(ca, p_a, ctx.a, sa, j, threshold, vb);
    edge_distance_pairs(ctx, ca, p_a, ctx.a, sa, j, threshold, vb);
  }
  for (int kb = 0; kb < cb.num_edges; ++kb) {
    const int eb = cb.edges[kb];
    const Vec3 b0 = vertex_b_in_a(ctx, ctx.b.edges[2 * eb]), b1 = vertex_b_in_a(ctx, ctx.b.edges[2 * eb + 1]);
    for (int ka = 0; ka < ca.num_edges; ++ka) {
      const int ea = ca.edges[ka];
      if (segment_distance(scaled_vertex(ctx.a, sa, ctx.a.edges[2 * ea]),
                           scaled_vertex(ctx.a, sa, ctx.a.edges[2 * ea + 1]), b0, b1) < threshold)
        ee.add(eb, FeatureKind::Edge, ea);
    }
  }
  if (va.overflow || vb.overflow || ee.overflow) return false;
  cache.count[0] = static_cast<std::uint8_t>(va.n);
  cache.count[1] = static_cast<std::uint8_t>(vb.n);
  cache.count[2] = static_cast<std::uint8_t>(ee.n);
  return true;
}

void run_pair_lists(const PairContext &ctx, const PairCache &cache, ContactBuffer &out) {
  int last = -1;
  Vec3 p_a{0, 0, 0}, p_b{0, 0, 0};
  for (int k = 0; k < cache.count[0]; ++k) {
    const std::uint32_t p = cache.pairs[0][k];
    if (pair_first(p) != last) {
      last = pair_first(p);
      p_a = scaled_vertex(ctx.a, ctx.frame.sa, last);
      p_b = ctx.frame.a_to_b(p_a);
    }
    vertex_a_feature(ctx, last, p_a, p_b, pair_kind(p), pair_second(p), out);
  }
  last = -1;
  for (int k = 0; k < cache.count[1]; ++k) {
    const std::uint32_t p = cache.pairs[1][k];
    if (pair_first(p) != last) {
      last = pair_first(p);
      p_a = ctx.frame.b_to_a(scaled_vertex(ctx.b, ctx.frame.sb, last));
    }
    vertex_b_feature(ctx, last, p_a, pair_kind(p), pair_second(p), out);
  }
  last = -1;
  MappedEdge mb{};
  for (int k = 0; k < cache.count[2]; ++k) {
    const std::uint32_t p = cache.pairs[2][k];
    if (pair_first(p) != last) {
      last = pair_first(p);
      mb = map_edge_b(ctx, last);
    }
    edge_edge_contact(ctx, pair_second(p), mb, out);
  }
  finish_contacts(ctx, out);
}

} // namespace polydem::contact::detail
