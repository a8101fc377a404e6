#include "polydem/contact/wall_detector.hpp"

#include "overlap_polygon.hpp"
#include "pair_contacts.hpp"
#include "polydem/contact/feature_tests.hpp"

namespace polydem::contact {

namespace {

void append_wall_contact(const CoreView &a, const Pose &pa, const Wall &wall, int i, Real h, bool tolerant,
                         ContactBuffer &out) {
  if (out.count >= out.capacity) {
    out.status = DetectStatus::Overflow;
    return;
  }
  const Real ra = pa.scale * a.radius, reach = ra + wall.radius;
  FeatureContact &c = out.contacts[out.count++];
  c = FeatureContact{};
  c.kind_a = FeatureKind::Vertex;
  c.id_a = i;
  c.kind_b = FeatureKind::Face;
  c.id_b = 0;
  c.type = ContactType::VertexFace;
  c.tolerant = tolerant;
  c.normal = -wall.normal;
  c.distance = h;
  c.overlap = reach - h;
  // Midway between the particle's surface (vertex + r_A towards the wall) and the wall's.
  c.lever_a = rotate(pa.q, scaled_vertex(a, pa.scale, i)) + (ra - Real(0.5) * c.overlap) * c.normal;
  c.point = pa.x + c.lever_a;
  c.lever_b = c.point - wall.point;
}

/// Marks the contacts on one face of A antiparallel to the wall (within α) as one face–face
/// contact, with their shares of the face's part where δ > 0 (overlap_polygon.hpp); the face
/// with the most contacts wins (ties: the lowest id).
void group_wall_face(const CoreView &a, const Pose &pa, const Wall &wall, Real reach, const DetectorOptions &opt,
                     ContactBuffer &out) {
  const Vec3 n_body = rotate_inv(pa.q, wall.normal);
  const auto on_face = [&](const FeatureContact &c, int f) {
    for (int m = a.face_offsets[f]; m < a.face_offsets[f + 1]; ++m)
      if (a.face_vertices[m] == c.id_a) return true;
    return false;
  };
  int best = 0, best_f = -1;
  for (int f = 0; f < a.num_faces; ++f) {
    if (!(dot(a.face_normals[f], n_body) <= -opt.cos_tol())) continue;
    int on = 0;
    for (int k = 0; k < out.count; ++k) on += on_face(out.contacts[k], f);
    if (on > best) best = on, best_f = f;
  }
  if (best < 1) return;
  const Vec3 nf = a.face_normals[best_f];
  detail::OverlapPolygon poly;
  for (int m = a.face_offsets[best_f]; m < a.face_offsets[best_f + 1] && poly.n < detail::OverlapPolygon::kMax; ++m) {
    poly.p[poly.n] = scaled_vertex(a, pa.scale, a.face_vertices[m]);
    poly.cut[poly.n++] = false;
  }
  const Real area = detail::polygon_area(poly, nf);
  // Height above the plane h(x) = base + n_body·x (body frame); δ = reach − h.
  const Real base = dot(wall.normal, pa.x - wall.point);
  detail::clip_polygon(poly, -n_body, reach - base, true);
  if (!(area > 0) || !detail::patch_bears(poly, nf, area)) return;
  FeatureContact *members[kMaxPairContacts];
  Vec3 points[kMaxPairContacts], centre;
  int n = 0;
  for (int k = 0; k < out.count; ++k)
    if (on_face(out.contacts[k], best_f)) {
      points[n] = scaled_vertex(a, pa.scale, out.contacts[k].id_a);
      members[n++] = &out.contacts[k];
    }
  const auto count = static_cast<size_t>(n);
  const std::span<FeatureContact *const> group(members, count);
  detail::PatchCut cut;
  if (!detail::share_patch(poly, nf, -n_body, reach - base, area, std::span<const Vec3>(points, count), group,
                           out.patch, centre, cut))
    return;
  detail::set_patch_blend(out.patch, nf, n_body, opt.sin_tol(), opt.sin_half_tol(), centre, cut, pa.q, pa.x, wall.point,
                          false);
  for (int k = 0; k < n; ++k) {
    members[k]->face_face = true;
    members[k]->face_a = best_f;
    members[k]->face_b = 0;
  }
}

} // namespace

void detect_wall(const CoreView &a, const Pose &pa, const Wall &wall, const DetectorOptions &opt, ContactBuffer &out) {
  out.count = 0;
  out.status = DetectStatus::Ok;
  const Real reach = pa.scale * a.radius + wall.radius;
  // Heights above the plane from the body frame: h_i = n·(x − p₀) + s (Rᵀn)·v_i.
  const Real base = dot(wall.normal, pa.x - wall.point);
  if (base - pa.scale * a.core_radius >= reach) return; // no vertex within reach (nor behind)
  const Vec3 n_body = rotate_inv(pa.q, wall.normal), toward_wall = -n_body;
  for (int i = 0; i < a.num_vertices; ++i) {
    const Real h = base + pa.scale * dot(n_body, a.vertices[i]);
    if (!(h > 0)) {
      out.status = DetectStatus::CoresIntersect;
      out.count = 0;
      return;
    }
    if (!(h < reach)) continue;
    const Real lean = vertex_cone_lean(a, i, toward_wall);
    if (!(lean > opt.sin_tol())) append_wall_contact(a, pa, wall, i, h, lean > kStrictConeSin, out);
  }
  group_wall_face(a, pa, wall, reach, opt, out);
  detail::drop_tolerant_singles(out);
}

} // namespace polydem::contact
