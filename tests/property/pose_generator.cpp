#include "pose_generator.hpp"

#include <cmath>

#include "polydem/bench/pose_pairs.hpp"
#include "polydem/geometry/voronoi.hpp"

namespace polydem::test {

using contact::Pose;

const char *to_string(PoseKind kind) {
  switch (kind) {
  case PoseKind::Generic:
    return "generic";
  case PoseKind::FaceParallel:
    return "face-parallel";
  case PoseKind::EdgeParallel:
    return "edge-parallel";
  case PoseKind::Hairline:
    return "hairline";
  case PoseKind::Apart:
    return "apart";
  }
  return "?";
}

std::vector<Body> property_bodies() {
  std::vector<Body> bodies;
  geometry::VoronoiOptions vo;
  vo.seed = 11;
  vo.count = 6;
  for (auto &t : geometry::voronoi_shapes(vo)) bodies.emplace_back(std::move(t));
  bodies.emplace_back(geometry::box_core(1, 0.7, 0.5), 0.05);
  bodies.emplace_back(geometry::tetrahedron_core(1), 0.05);
  bodies.emplace_back(geometry::point_core(), 0.4);
  bodies.emplace_back(geometry::segment_core(0.8), 0.15);
  bodies.emplace_back(geometry::convex_hull({{0, 0, 0}, {0.8, 0, 0}, {0.8, 0.6, 0}, {0, 0.6, 0}}), 0.05);
  return bodies;
}

namespace {

/// The rotation taking unit vector `from` onto unit vector `to`.
Quat rotation_between(const Vec3 &from, const Vec3 &to) {
  const Vec3 axis = cross(from, to);
  const Real s = norm(axis), c = dot(from, to);
  if (s < 1e-12) {
    if (c > 0) return Quat::identity();
    Vec3 perp = std::abs(from.x) < 0.9 ? cross(from, Vec3{1, 0, 0}) : cross(from, Vec3{0, 1, 0});
    return quat_from_axis_angle(normalized(perp), std::acos(Real(-1)));
  }
  return quat_from_axis_angle(axis / s, std::atan2(s, c));
}

/// Orientation of B so that its body-frame direction `db` maps onto world direction `target`,
/// spun randomly about it.
Quat align(const Vec3 &db, const Vec3 &target, Rng &rng) {
  const Quat spin = quat_from_axis_angle(target, uniform(rng, 0, 6.283185307179586));
  return spin * rotation_between(db, target);
}

Vec3 perpendicular_unit(const Vec3 &d, Rng &rng) {
  for (;;) {
    const Vec3 r = random_unit(rng);
    const Vec3 p = r - dot(r, d) * d;
    if (norm(p) > 0.1) return normalized(p);
  }
}

} // namespace

PosePair random_pose_pair(const std::vector<Body> &bodies, Rng &rng) {
  PosePair pp;
  const int n = static_cast<int>(bodies.size());
  pp.body_a = static_cast<int>(uniform(rng, 0, n));
  pp.body_b = static_cast<int>(uniform(rng, 0, n));
  const Body &a = bodies[pp.body_a], &b = bodies[pp.body_b];
  const auto ca = a.view(), cb = b.view();
  pp.pa = {random_in_ball(rng, 5), random_rotation(rng), uniform(rng, 0.7, 1.4)};
  pp.pb = {{0, 0, 0}, random_rotation(rng), uniform(rng, 0.7, 1.4)};
  const Real reach = pp.pa.scale * ca.radius + pp.pb.scale * cb.radius;
  const Real kind_roll = uniform(rng, 0, 1);
  Vec3 u = random_unit(rng), base{0, 0, 0};
  if (kind_roll < 0.25 && ca.num_faces > 0 && cb.num_faces > 0) {
    pp.kind = PoseKind::FaceParallel;
    const int fa = static_cast<int>(uniform(rng, 0, ca.num_faces)),
              fb = static_cast<int>(uniform(rng, 0, cb.num_faces));
    u = rotate(pp.pa.q, ca.face_normals[fa]);
    pp.pb.q = align(cb.face_normals[fb], -u, rng);
    base = uniform(rng, 0, 0.3) * pp.pa.scale * perpendicular_unit(u, rng);
  } else if (kind_roll < 0.45 && ca.num_edges > 0 && cb.num_edges > 0) {
    pp.kind = PoseKind::EdgeParallel;
    const int ea = static_cast<int>(uniform(rng, 0, ca.num_edges)),
              eb = static_cast<int>(uniform(rng, 0, cb.num_edges));
    const Vec3 da = rotate(pp.pa.q, ca.edge_dirs[ea]);
    pp.pb.q = align(cb.edge_dirs[eb], da, rng);
    u = perpendicular_unit(da, rng);
  } else if (kind_roll < 0.55) {
    pp.kind = PoseKind::Hairline;
  } else if (kind_roll < 0.7) {
    pp.kind = PoseKind::Apart;
  }
  Real target = reach * uniform(rng, 0.3, 1.0);
  if (pp.kind == PoseKind::Hairline) target = reach * (1 + uniform(rng, -1e-9, 1e-9));
  if (pp.kind == PoseKind::Apart) target = reach * uniform(rng, 1.0, 3.0);
  const Real extent = pp.pa.scale * a.shape.bounding_radius + pp.pb.scale * b.shape.bounding_radius;
  pp.pb = bench::place_at_distance(ca, pp.pa, cb, pp.pb, base, u, target, extent);
  return pp;
}

} // namespace polydem::test
