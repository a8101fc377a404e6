#include "polydem/bench/pose_pairs.hpp"

#include <limits>

#include "polydem/contact/gjk.hpp"

namespace polydem::bench {

using contact::Pose;

Real core_distance(const contact::CoreView &a, const Pose &pa, const contact::CoreView &b, const Pose &pb) {
  contact::GjkCache cache;
  const auto g = contact::gjk_distance(a, pa, b, pb, std::numeric_limits<Real>::infinity(), cache);
  return g.intersect ? 0 : g.distance;
}

Pose place_at_distance(const contact::CoreView &a, const Pose &pa, const contact::CoreView &b, Pose pb,
                       const Vec3 &base, const Vec3 &u, Real target, Real extent) {
  Real lo = 0, hi = 2 * extent + target;
  for (int it = 0; it < 48; ++it) {
    const Real mid = 0.5 * (lo + hi);
    pb.x = pa.x + base + mid * u;
    (core_distance(a, pa, b, pb) < target ? lo : hi) = mid;
  }
  pb.x = pa.x + base + hi * u;
  return pb;
}

Pose nudge(const Pose &p, Real size, Real step, Rng &rng) {
  Pose q = p;
  q.x = p.x + random_in_ball(rng, step * size);
  q.q = normalized(quat_from_axis_angle(random_unit(rng), uniform(rng, 0, step)) * p.q);
  return q;
}

} // namespace polydem::bench
