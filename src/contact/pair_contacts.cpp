#include "pair_contacts.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace polydem::contact::detail {

namespace {

void append(const PairContext &ctx, FeatureKind ka, int ia, FeatureKind kb, int ib, ContactType type, const Vec3 &p_a,
            const Vec3 &q_b, const Vec3 &n, Real dist, bool tolerant, ContactBuffer &out) {
  if (out.count >= out.capacity) {
    out.status = DetectStatus::Overflow;
    return;
  }
  FeatureContact &c = out.contacts[out.count++]; // every field set here
  c.face_face = false;
  c.face_a = c.face_b = -1;
  c.weight = 0;
  c.kind_a = ka;
  c.id_a = ia;
  c.kind_b = kb;
  c.id_b = ib;
  c.type = type;
  c.tolerant = tolerant;
  c.distance = dist;
  c.overlap = ctx.reach - dist;
  // Midway between the two dilated surfaces along n: p + n r_A and q − n r_B (A's frame).
  const Vec3 mid = Real(0.5) * ((p_a + ctx.ra * n) + (q_b - ctx.rb * n));
  c.normal = rotate(ctx.pa.q, n);
  c.lever_a = rotate(ctx.pa.q, mid);
  c.point = ctx.pa.x + c.lever_a;
  c.lever_b = c.point - ctx.pb.x;
}

ContactType type_with_vertex(FeatureKind other) {
  switch (other) {
  case FeatureKind::Vertex:
    return ContactType::VertexVertex;
  case FeatureKind::Edge:
    return ContactType::VertexEdge;
  case FeatureKind::Face:
    return ContactType::VertexFace;
  }
  return ContactType::VertexVertex;
}

/// A's vertex at p_a (A frame) / p_b (B frame) owned by B's feature with projection pr (B frame).
void accept_vertex_a(const PairContext &ctx, int i, const Vec3 &p_a, const Vec3 &p_b, FeatureKind kb, int ib,
                     const PointProjection &pr, ContactBuffer &out) {
  if (!(pr.dist > 0 && pr.dist < ctx.reach)) return;
  const Vec3 n = ctx.frame.dir_b_to_a((pr.q - p_b) / pr.dist);
  const Real lean = vertex_cone_lean(ctx.a, i, n);
  if (lean > ctx.sin_tol) return;
  const bool tolerant = lean > kStrictConeSin;
  append(ctx, FeatureKind::Vertex, i, kb, ib, type_with_vertex(kb), p_a, ctx.frame.b_to_a(pr.q), n, pr.dist, tolerant,
         out);
}

/// B's vertex at p_a (A frame) owned by A's feature with projection pr (A frame).
void accept_vertex_b(const PairContext &ctx, int j, const Vec3 &p_a, FeatureKind ka, int ia, const PointProjection &pr,
                     ContactBuffer &out) {
  if (!(pr.dist > 0 && pr.dist < ctx.reach)) return;
  const Vec3 n = (p_a - pr.q) / pr.dist;
  const Vec3 n_b = ctx.frame.dir_a_to_b(-n);
  const Real lean = vertex_cone_lean(ctx.b, j, n_b);
  if (lean > ctx.sin_tol) return;
  const bool tolerant = lean > kStrictConeSin;
  append(ctx, ka, ia, FeatureKind::Vertex, j, type_with_vertex(ka), pr.q, p_a, n, pr.dist, tolerant, out);
}

} // namespace

PairContext make_context(const CoreView &a, const Pose &pa, const CoreView &b, const Pose &pb,
                         const DetectorOptions &opt) {
  const Real ra = a.radius * pa.scale, rb = b.radius * pb.scale;
  return {a, b, pa, pb, make_pair_frame(pa, pb), ra, rb, ra + rb, opt.sin_tol(), opt.cos_tol(), opt.sin_half_tol()};
}

void vertex_a_feature(const PairContext &ctx, int i, const Vec3 &p_a, const Vec3 &p_b, FeatureKind kind, int id,
                      ContactBuffer &out) {
  PointProjection pr;
  const Real sb = ctx.frame.sb;
  const bool owned = kind == FeatureKind::Face   ? face_owns_point(ctx.b, sb, id, p_b, pr)
                     : kind == FeatureKind::Edge ? edge_owns_point(ctx.b, sb, id, p_b, pr)
                                                 : vertex_owns_point(ctx.b, sb, id, p_b, pr);
  if (owned) accept_vertex_a(ctx, i, p_a, p_b, kind, id, pr, out);
}

void vertex_b_feature(const PairContext &ctx, int j, const Vec3 &p_a, FeatureKind kind, int id, ContactBuffer &out) {
  PointProjection pr;
  const Real sa = ctx.frame.sa;
  const bool owned =
      kind == FeatureKind::Face ? face_owns_point(ctx.a, sa, id, p_a, pr) : edge_owns_point(ctx.a, sa, id, p_a, pr);
  if (owned) accept_vertex_b(ctx, j, p_a, kind, id, pr, out);
}

void vertex_a_contacts(const PairContext &ctx, int i, const FeatureList &bf, ContactBuffer &out) {
  const Vec3 p_a = scaled_vertex(ctx.a, ctx.frame.sa, i);
  const Vec3 p_b = ctx.frame.a_to_b(p_a);
  for (int k = 0; k < bf.num_faces; ++k) vertex_a_feature(ctx, i, p_a, p_b, FeatureKind::Face, bf.faces[k], out);
  for (int k = 0; k < bf.num_edges; ++k) vertex_a_feature(ctx, i, p_a, p_b, FeatureKind::Edge, bf.edges[k], out);
  for (int k = 0; k < bf.num_vertices; ++k)
    vertex_a_feature(ctx, i, p_a, p_b, FeatureKind::Vertex, bf.vertices[k], out);
}

void vertex_b_contacts(const PairContext &ctx, int j, const FeatureList &af, ContactBuffer &out) {
  const Vec3 p_a = ctx.frame.b_to_a(scaled_vertex(ctx.b, ctx.frame.sb, j));
  for (int k = 0; k < af.num_faces; ++k) vertex_b_feature(ctx, j, p_a, FeatureKind::Face, af.faces[k], out);
  for (int k = 0; k < af.num_edges; ++k) vertex_b_feature(ctx, j, p_a, FeatureKind::Edge, af.edges[k], out);
}

MappedEdge map_edge_b(const PairContext &ctx, int eb) {
  return {eb, ctx.frame.b_to_a(scaled_vertex(ctx.b, ctx.frame.sb, ctx.b.edges[2 * eb])),
          ctx.frame.dir_b_to_a(ctx.b.edge_dirs[eb]), ctx.frame.sb * ctx.b.edge_lengths[eb]};
}

void edge_edge_contact(const PairContext &ctx, int ea, const MappedEdge &mb, ContactBuffer &out) {
  const Vec3 a0 = scaled_vertex(ctx.a, ctx.frame.sa, ctx.a.edges[2 * ea]);
  EdgeEdgeProjection pr;
  if (!edge_edge_interior(a0, ctx.a.edge_dirs[ea], ctx.frame.sa * ctx.a.edge_lengths[ea], mb.start, mb.dir, mb.length,
                          pr))
    return;
  const int eb = mb.id;
  if (!(pr.dist > 0 && pr.dist < ctx.reach)) return;
  const Vec3 n = (pr.pb - pr.pa) / pr.dist;
  const Vec3 n_b = ctx.frame.dir_a_to_b(-n);
  const Real lean_a = edge_cone_lean(ctx.a, ea, n);
  if (lean_a > ctx.sin_tol) return;
  const Real lean_b = edge_cone_lean(ctx.b, eb, n_b);
  if (lean_b > ctx.sin_tol) return;
  const bool tolerant = lean_a > kStrictConeSin || lean_b > kStrictConeSin;
  append(ctx, FeatureKind::Edge, ea, FeatureKind::Edge, eb, ContactType::EdgeEdge, pr.pa, pr.pb, n, pr.dist, tolerant,
         out);
}

const int *iota_ids() {
  static const std::array<int, kMaxCoreFeatures> ids = [] {
    std::array<int, kMaxCoreFeatures> v{};
    for (int k = 0; k < kMaxCoreFeatures; ++k) v[k] = k;
    return v;
  }();
  return ids.data();
}

void finish_contacts(const PairContext &ctx, ContactBuffer &out, bool no_face_pair) {
  const auto key = [](const FeatureContact &c) {
    return std::array<int, 5>{static_cast<int>(c.type), static_cast<int>(c.kind_a), c.id_a, static_cast<int>(c.kind_b),
                              c.id_b};
  };
  std::sort(out.contacts, out.contacts + out.count,
            [&](const FeatureContact &x, const FeatureContact &y) { return key(x) < key(y); });
  if (!no_face_pair) group_face_face(ctx, out);
  drop_tolerant_singles(out);
}

void drop_tolerant_singles(ContactBuffer &out) {
  int kept = 0;
  for (int k = 0; k < out.count; ++k)
    if (!out.contacts[k].tolerant || out.contacts[k].face_face) out.contacts[kept++] = out.contacts[k];
  out.count = kept;
}

} // namespace polydem::contact::detail
