// Face–face grouping: the contacts of a pair whose features all lie on one face f_A of A and one
// face f_B of B, with n_A(f_A) · n_B(f_B) ≤ −cos α, are the corners of the two faces' overlap
// polygon. With three or more of them they form one face–face contact. Two convex bodies have at
// most one such contact; the face pair gathering the most contacts wins (ties: lowest face ids).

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

} // namespace

void group_face_face(const PairContext &ctx, ContactBuffer &out) {
  if (out.count < 3) return;
  int best = 0, best_fa = -1, best_fb = -1;
  for (int seed = 0; seed < out.count; ++seed) {
    const FeatureContact &c0 = out.contacts[seed];
    faces_of_feature(ctx.a, c0.kind_a, c0.id_a, [&](int fa) {
      faces_of_feature(ctx.b, c0.kind_b, c0.id_b, [&](int fb) {
        const Real c = dot(ctx.a.face_normals[fa], ctx.frame.dir_b_to_a(ctx.b.face_normals[fb]));
        if (!(c <= -ctx.cos_tol)) return;
        const int n = count_on(out, ctx, fa, fb);
        if (n > best || (n == best && (fa < best_fa || (fa == best_fa && fb < best_fb)))) {
          best = n;
          best_fa = fa;
          best_fb = fb;
        }
      });
    });
  }
  if (best < 3) return;
  for (int k = 0; k < out.count; ++k) {
    FeatureContact &c = out.contacts[k];
    if (feature_on_face(ctx.a, c.kind_a, c.id_a, best_fa) && feature_on_face(ctx.b, c.kind_b, c.id_b, best_fb)) {
      c.face_face = true;
      c.face_a = best_fa;
      c.face_b = best_fb;
    }
  }
}

} // namespace polydem::contact::detail
