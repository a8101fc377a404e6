// Face–face grouping: the contacts of a pair whose features all lie on one face f_A of A and one
// face f_B of B, with n_A(f_A) · n_B(f_B) ≤ −cos α, are the corners of the two faces' overlap
// polygon and form one face–face contact, however many they are, when the part of that polygon
// where the overlap is positive is more than a tenth of it (overlap_polygon.hpp). Two
// convex bodies have at most one such contact; the face pair gathering the most contacts wins
// (ties: lowest face ids).

#include <algorithm>
#include <cmath>

#include "overlap_polygon.hpp"
#include "pair_contacts.hpp"

namespace polydem::contact::detail {

namespace {

bool vertex_on_face(const CoreView &c, int v, int f) {
  for (int k = c.face_offsets[f]; k < c.face_offsets[f + 1]; ++k)
    if (c.face_vertices[k] == v) return true;
  return false;
}

bool feature_on_face(const CoreView &c, FeatureKind kind, int id, int f) {
  switch (kind) {
  case FeatureKind::Vertex:
    return vertex_on_face(c, id, f);
  case FeatureKind::Edge:
    return c.edge_faces[2 * id] == f || c.edge_faces[2 * id + 1] == f;
  case FeatureKind::Face:
    return id == f;
  }
  return false;
}

/// Calls visit(f) for each face of c containing the feature (a face may repeat for a vertex).
template <class Visit> void faces_of_feature(const CoreView &c, FeatureKind kind, int id, Visit visit) {
  if (kind == FeatureKind::Face) {
    visit(id);
  } else if (kind == FeatureKind::Edge) {
    for (int s = 0; s < 2; ++s)
      if (c.edge_faces[2 * id + s] >= 0) visit(c.edge_faces[2 * id + s]);
  } else {
    for (int k = c.vertex_edge_offsets[id]; k < c.vertex_edge_offsets[id + 1]; ++k)
      for (int s = 0; s < 2; ++s)
        if (c.edge_faces[2 * c.vertex_edges[k] + s] >= 0) visit(c.edge_faces[2 * c.vertex_edges[k] + s]);
  }
}

int count_on(const ContactBuffer &out, const PairContext &ctx, int fa, int fb) {
  int n = 0;
  for (int k = 0; k < out.count; ++k)
    n += feature_on_face(ctx.a, out.contacts[k].kind_a, out.contacts[k].id_a, fa) &&
         feature_on_face(ctx.b, out.contacts[k].kind_b, out.contacts[k].id_b, fb);
  return n;
}

/// The pressure patch of faces fa (A) and fb (B) (overlap_polygon.hpp): the faces' overlap
/// polygon in fa's plane (A's scaled frame), cut at δ = 0, and the members' face–face data.
/// Returns false when it carries no pressure.
bool share_faces(const PairContext &ctx, int fa, int fb, std::span<FeatureContact *const> members) {
  const Real sa = ctx.frame.sa, sb = ctx.frame.sb;
  const Vec3 n = ctx.a.face_normals[fa], m = ctx.frame.dir_b_to_a(ctx.b.face_normals[fb]);
  const Vec3 v0 = sa * ctx.a.vertices[ctx.a.face_vertices[ctx.a.face_offsets[fa]]];
  OverlapPolygon poly;
  for (int k = ctx.b.face_offsets[fb]; k < ctx.b.face_offsets[fb + 1] && poly.n < OverlapPolygon::kMax; ++k) {
    const Vec3 q = ctx.frame.b_to_a(sb * ctx.b.vertices[ctx.b.face_vertices[k]]);
    poly.p[poly.n] = q - dot(q - v0, n) * n;
    poly.cut[poly.n++] = false;
  }
  for (int k = ctx.a.face_offsets[fa]; k < ctx.a.face_offsets[fa + 1]; ++k) {
    const Vec3 t = ctx.a.half_edge_inward[k];
    clip_polygon(poly, t, -dot(t, sa * ctx.a.vertices[ctx.a.face_vertices[k]]), false);
  }
  const Real area = polygon_area(poly, n);
  if (!(area > 0)) return false;
  // The gap along n from fa's plane to fb's at x is (q₀ − x)·m/(n·m); δ = reach − gap.
  const Vec3 q0 = ctx.frame.b_to_a(sb * ctx.b.vertices[ctx.b.face_vertices[ctx.b.face_offsets[fb]]]);
  const Real nm = dot(n, m);
  const Vec3 g = m / nm;
  const Real c = ctx.reach - dot(q0, m) / nm;
  clip_polygon(poly, g, c, true);
  if (!patch_bears(poly, n, area)) return false;
  Vec3 points[kMaxPairContacts], centre;
  for (size_t k = 0; k < members.size(); ++k) points[k] = rotate_inv(ctx.pa.q, members[k]->lever_a);
  PatchCut cut;
  if (!share_patch(poly, n, g, c, area, std::span<const Vec3>(points, members.size()), members, centre, cut))
    return false;
  set_patch_blend(members, n, m, ctx.sin_tol, ctx.sin_half_tol, centre, cut, ctx.pa.q, ctx.pa.x, ctx.pb.x, true);
  return true;
}

} // namespace

/// The distinct faces holding a feature (at most `cap`); returns their count.
int distinct_faces(const CoreView &c, FeatureKind kind, int id, int *faces, int cap) {
  int n = 0;
  faces_of_feature(c, kind, id, [&](int f) {
    if (n < cap && std::find(faces, faces + n, f) == faces + n) faces[n++] = f;
  });
  return n;
}

void group_face_face(const PairContext &ctx, ContactBuffer &out) {
  if (out.count < 1) return;
  constexpr int kCap = 64;
  int best = 0, best_fa = -1, best_fb = -1;
  int faces_a[kCap], faces_b[kCap];
  Vec3 normals_b[kCap];
  for (int seed = 0; seed < out.count; ++seed) {
    const FeatureContact &c0 = out.contacts[seed];
    const int nb = distinct_faces(ctx.b, c0.kind_b, c0.id_b, faces_b, kCap);
    for (int j = 0; j < nb; ++j) normals_b[j] = ctx.frame.dir_b_to_a(ctx.b.face_normals[faces_b[j]]);
    const int na = distinct_faces(ctx.a, c0.kind_a, c0.id_a, faces_a, kCap);
    for (int i = 0; i < na; ++i)
      for (int j = 0; j < nb; ++j) {
        if (!(dot(ctx.a.face_normals[faces_a[i]], normals_b[j]) <= -ctx.cos_tol)) continue;
        const int fa = faces_a[i], fb = faces_b[j], n = count_on(out, ctx, fa, fb);
        if (n > best || (n == best && (fa < best_fa || (fa == best_fa && fb < best_fb)))) {
          best = n;
          best_fa = fa;
          best_fb = fb;
        }
      }
  }
  if (best < 1) return;
  FeatureContact *members[kMaxPairContacts];
  int n = 0;
  for (int k = 0; k < out.count; ++k) {
    FeatureContact &c = out.contacts[k];
    if (feature_on_face(ctx.a, c.kind_a, c.id_a, best_fa) && feature_on_face(ctx.b, c.kind_b, c.id_b, best_fb))
      members[n++] = &c;
  }
  if (!share_faces(ctx, best_fa, best_fb, std::span<FeatureContact *const>(members, static_cast<size_t>(n)))) return;
  for (int k = 0; k < n; ++k) {
    members[k]->face_face = true;
    members[k]->face_a = best_fa;
    members[k]->face_b = best_fb;
  }
}

} // namespace polydem::contact::detail
