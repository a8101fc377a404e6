#pragma once
// Shapes and poses for the GJK tests: random hulls, boxes, regular solids, polygons, segments
// and points, packed once; random pose pairs at distances from overlap to well apart.

#include <memory>
#include <vector>

#include "polydem/contact/gjk.hpp"
#include "polydem/contact/packed_core.hpp"
#include "polydem/geometry/factories.hpp"
#include "polydem/geometry/hull.hpp"
#include "random_pose.hpp"

namespace polydem::test {

/// Owns the packed cores (they must not move while views are used).
struct ShapeSet {
  std::vector<std::unique_ptr<contact::PackedCore>> packed;
  std::vector<contact::CoreView> views;
  void add(const geometry::ConvexCore &core) {
    packed.push_back(std::make_unique<contact::PackedCore>(core, 0));
    views.push_back(packed.back()->view());
  }
};

/// Hull of n random points: in the unit ball, on the unit sphere, or in a flattened ellipsoid.
inline geometry::ConvexCore random_hull(Rng &rng, int n, int style) {
  std::vector<Vec3> pts;
  for (int i = 0; i < n; ++i) {
    Vec3 p = style == 1 ? random_unit(rng) : random_in_ball(rng, 1);
    if (style == 2) p = {p.x, 0.5 * p.y, 0.2 * p.z};
    pts.push_back(p);
  }
  return geometry::convex_hull(pts);
}

/// Planar convex polygon of random points in the z = 0 plane.
inline geometry::ConvexCore random_polygon(Rng &rng, int n) {
  std::vector<Vec3> pts;
  for (int i = 0; i < n; ++i) {
    const Vec3 p = random_in_ball(rng, 1);
    pts.push_back({p.x, p.y, 0});
  }
  return geometry::convex_hull(pts);
}

inline ShapeSet random_hulls(Rng &rng, int count) {
  ShapeSet s;
  for (int i = 0; i < count; ++i) s.add(random_hull(rng, 5 + i % 10, i % 3));
  return s;
}

inline ShapeSet boxes() {
  ShapeSet s;
  s.add(geometry::box_core(1, 1, 1));
  s.add(geometry::box_core(2, 0.5, 1));
  s.add(geometry::box_core(0.3, 1.7, 0.9));
  return s;
}

inline ShapeSet mixed(Rng &rng) {
  ShapeSet s;
  s.add(geometry::point_core());
  s.add(geometry::segment_core(1.5));
  s.add(random_polygon(rng, 7));
  s.add(geometry::box_core(1, 0.6, 0.8));
  s.add(geometry::tetrahedron_core(1.2));
  s.add(geometry::icosahedron_core(1));
  s.add(random_hull(rng, 12, 0));
  return s;
}

inline Real extent(const contact::CoreView &c, const contact::Pose &p) { return p.scale * c.core_radius; }

/// A random pose, and a second one at a centre distance from 0 to 1.3 x the sum of the extents.
inline void random_pose_pair(Rng &rng, const contact::CoreView &a, const contact::CoreView &b, contact::Pose &pa,
                             contact::Pose &pb) {
  pa = {random_in_ball(rng, 5), random_rotation(rng), uniform(rng, 0.5, 2)};
  pb.q = random_rotation(rng);
  pb.scale = uniform(rng, 0.5, 2);
  const Real reach = extent(a, pa) + extent(b, pb) + 0.2;
  pb.x = pa.x + uniform(rng, 0, 1.3 * reach) * random_unit(rng);
}

/// Same orientation, B offset along one body axis by the sum of the half extents plus `gap`, and
/// sideways by up to `lateral`: face-face, edge-face and vertex-face contacts of parallel boxes.
inline void parallel_pose_pair(Rng &rng, const Vec3 &half_a, const Vec3 &half_b, Real gap, Real lateral,
                               contact::Pose &pa, contact::Pose &pb) {
  pa = {random_in_ball(rng, 5), random_rotation(rng), 1};
  pb = pa;
  const int k = static_cast<int>(uniform(rng, 0, 3)) % 3;
  Vec3 off{uniform(rng, -lateral, lateral), uniform(rng, -lateral, lateral), uniform(rng, -lateral, lateral)};
  const Real normal = (half_a[k] + half_b[k] + gap) * (uniform(rng, 0, 1) < 0.5 ? -1 : 1);
  off = {k == 0 ? normal : off.x, k == 1 ? normal : off.y, k == 2 ? normal : off.z};
  pb.x = pa.x + rotate(pa.q, off);
}

} // namespace polydem::test
