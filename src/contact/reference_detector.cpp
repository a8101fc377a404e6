#include "pair_contacts.hpp"

namespace polydem::contact {

void detect_reference(const CoreView &a, const Pose &pa, const CoreView &b, const Pose &pb, const DetectorOptions &opt,
                      ContactBuffer &out) {
  out.count = 0;
  out.status = DetectStatus::Ok;
  const detail::PairContext ctx = detail::make_context(a, pa, b, pb, opt);
  if (cores_intersect_reference(a, b, ctx.frame)) {
    out.status = DetectStatus::CoresIntersect;
    return;
  }
  const int *ids = detail::iota_ids();
  const detail::FeatureList all_b{ids, b.num_vertices, ids, b.num_edges, ids, b.num_faces};
  const detail::FeatureList all_a{ids, a.num_vertices, ids, a.num_edges, ids, a.num_faces};
  for (int i = 0; i < a.num_vertices; ++i) detail::vertex_a_contacts(ctx, i, all_b, out);
  for (int j = 0; j < b.num_vertices; ++j) detail::vertex_b_contacts(ctx, j, all_a, out);
  for (int eb = 0; eb < b.num_edges; ++eb) {
    const detail::MappedEdge mb = detail::map_edge_b(ctx, eb);
    for (int ea = 0; ea < a.num_edges; ++ea) detail::edge_edge_contact(ctx, ea, mb, out);
  }
  detail::finish_contacts(ctx, out);
}

} // namespace polydem::contact
