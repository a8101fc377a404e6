#pragma once
// PairFrame: the working frame of a pair's narrow phase is A's body frame, scaled (A's template
// vertices times its scale); B's scaled body-frame points map into it by a relative rigid motion.
// Computing in A's frame from x_B − x_A keeps pairs translation-invariant (DESIGN.md §4).

#include "polydem/contact/core_view.hpp"

namespace polydem::contact {

struct PairFrame {
  Quat q_rel;  ///< B body -> A body rotation: conj(q_A) q_B
  Vec3 t_rel;  ///< B's origin in A's body frame
  Real sa, sb; ///< scales

  POLYDEM_HD Vec3 b_to_a(const Vec3 &xb) const { return rotate(q_rel, xb) + t_rel; }
  POLYDEM_HD Vec3 a_to_b(const Vec3 &xa) const { return rotate_inv(q_rel, xa - t_rel); }
  POLYDEM_HD Vec3 dir_b_to_a(const Vec3 &d) const { return rotate(q_rel, d); }
  POLYDEM_HD Vec3 dir_a_to_b(const Vec3 &d) const { return rotate_inv(q_rel, d); }
};

POLYDEM_HD inline PairFrame make_pair_frame(const Pose &pa, const Pose &pb) {
  return {conj(pa.q) * pb.q, rotate_inv(pa.q, pb.x - pa.x), pa.scale, pb.scale};
}

/// Vertex i of a core at scale s, in its own scaled body frame.
POLYDEM_HD inline Vec3 scaled_vertex(const CoreView &c, Real s, int i) { return s * c.vertices[i]; }

} // namespace polydem::contact
