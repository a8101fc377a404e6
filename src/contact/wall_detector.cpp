#include "polydem/contact/wall_detector.hpp"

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

/// Marks the contacts as face–face when ≥ 3 lie on one face of A antiparallel to the wall.
void group_wall_face(const CoreView &a, const Pose &pa, const Wall &wall, Real cos_tol, ContactBuffer &out) {
  if (out.count < 3) return;
  const Vec3 n_body = rotate_inv(pa.q, wall.normal);
  for (int f = 0; f < a.num_faces; ++f) {
    if (!(dot(a.face_normals[f], n_body) <= -cos_tol)) continue;
    int on = 0;
    for (int k = 0; k < out.count; ++k)
      for (int m = a.face_offsets[f]; m < a.face_offsets[f + 1]; ++m) on += a.face_vertices[m] == out.contacts[k].id_a;
    if (on < 3) continue;
    for (int k = 0; k < out.count; ++k)
      for (int m = a.face_offsets[f]; m < a.face_offsets[f + 1]; ++m)
        if (a.face_vertices[m] == out.contacts[k].id_a) {
          out.contacts[k].face_face = true;
          out.contacts[k].face_a = f;
          out.contacts[k].face_b = 0;
        }
    return;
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
    if (h < reach && vertex_cone_accepts(a, i, toward_wall, opt.sin_tol()))
      append_wall_contact(a, pa, wall, i, h, !vertex_cone_accepts(a, i, toward_wall, kStrictConeSin), out);
  }
  group_wall_face(a, pa, wall, opt.cos_tol(), out);
  detail::drop_tolerant_singles(out);
}

} // namespace polydem::contact
