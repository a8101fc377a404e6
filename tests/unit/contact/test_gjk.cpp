// GJK distance and support mapping against brute-force references (property tests on random
// poses of random hulls, boxes, polygons, segments and points).

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include "gjk_reference.hpp"
#include "gjk_shapes.hpp"

namespace polydem::test {
namespace {

using contact::CoreView;
using contact::GjkCache;
using contact::GjkResult;
using contact::Pose;

constexpr Real kInf = std::numeric_limits<Real>::infinity();

struct Stats {
  long pairs = 0, disjoint = 0, overlap = 0, iterations = 0, failures = 0;
  int max_iterations = 0;
  Real max_rel_error = 0;
  void print(const char *name) const {
    std::printf("[ stats    ] %s: %ld pairs (%ld disjoint, %ld overlap), iterations mean %.2f max %d, "
                "max rel. distance error %.2e\n",
                name, pairs, disjoint, overlap, pairs ? double(iterations) / double(pairs) : 0.0, max_iterations,
                max_rel_error);
  }
};

Real pair_size(const CoreView &a, const Pose &pa, const CoreView &b, const Pose &pb) {
  return extent(a, pa) + extent(b, pb) + 1e-3;
}

/// A failure message for the first few failing pairs only.
void report(Stats &st, const char *what, const GjkResult &r, const Reference &ref) {
  if (++st.failures <= 5)
    ADD_FAILURE() << what << ": gjk distance " << r.distance << " gap " << r.gap << " intersect " << r.intersect
                  << " iterations " << r.iterations << "; reference distance " << ref.distance << " relation "
                  << static_cast<int>(ref.relation);
}

/// Full GJK (stop_gap = inf) on one pose pair, checked against the brute-force reference.
void check_pair(const CoreView &a, const Pose &pa, const CoreView &b, const Pose &pb, Stats &st) {
  const Real size = pair_size(a, pa, b, pb);
  const Reference ref = reference(to_world(a, pa), to_world(b, pb), size);
  GjkCache cache;
  const GjkResult r = contact::gjk_distance(a, pa, b, pb, kInf, cache);
  ++st.pairs;
  st.iterations += r.iterations;
  st.max_iterations = std::max(st.max_iterations, r.iterations);
  if (!(r.gap <= r.distance + 1e-13 * size)) report(st, "gap > distance", r, ref);
  if (!(cache.axis == r.axis)) report(st, "cache not updated", r, ref);
  if (ref.relation == Relation::Overlap) {
    ++st.overlap;
    if (!r.intersect) report(st, "overlap missed", r, ref);
  } else if (ref.relation == Relation::Disjoint) {
    ++st.disjoint;
    const Real err = std::fabs(r.distance - ref.distance);
    st.max_rel_error = std::max(st.max_rel_error, err / ref.distance);
    if (r.intersect || err > 1e-9 * ref.distance + 1e-13 * size) report(st, "distance", r, ref);
    if (std::fabs(r.gap - r.distance) > 1e-9 * r.distance + 1e-13 * size) report(st, "gap != distance", r, ref);
    if (r.gap > ref.distance + 1e-13 * size) report(st, "gap > true distance", r, ref);
    if (ref.distance > 1e-6 * size && norm(r.axis - ref.axis) > 1e-6) report(st, "axis", r, ref);
  } else if (r.distance > 1e-8 * size) {
    report(st, "touching pair reported apart", r, ref);
  }
}

TEST(GjkSupportTest, HillClimbEqualsBruteForceArgmax) {
  Rng rng(11);
  ShapeSet s = random_hulls(rng, 30);
  const ShapeSet b = boxes(), m = mixed(rng);
  s.views.insert(s.views.end(), b.views.begin(), b.views.end());
  s.views.insert(s.views.end(), m.views.begin(), m.views.end());
  for (const CoreView &c : s.views) {
    for (int t = 0; t < 10000 / 10; ++t) {
      const Vec3 d = random_unit(rng);
      const int hint = t % 3 == 0 ? -1 : static_cast<int>(uniform(rng, 0, c.num_vertices)) % c.num_vertices;
      Real best = -kInf;
      for (int i = 0; i < c.num_vertices; ++i) best = std::max(best, dot(c.vertices[i], d));
      const int v = contact::support_vertex(c, d, hint);
      ASSERT_GE(v, 0);
      ASSERT_LT(v, c.num_vertices);
      ASSERT_GE(dot(c.vertices[v], d), best - 1e-14 * c.core_radius) << "core with " << c.num_vertices;
    }
  }
}

TEST(GjkDistanceTest, RandomHullsMatchBruteForce) {
  Rng rng(21);
  const ShapeSet s = random_hulls(rng, 24);
  Stats st;
  for (int t = 0; t < 8000; ++t) {
    const CoreView &a = s.views[t % s.views.size()], &b = s.views[(t / 7) % s.views.size()];
    Pose pa, pb;
    random_pose_pair(rng, a, b, pa, pb);
    check_pair(a, pa, b, pb, st);
  }
  st.print("random hulls");
  EXPECT_EQ(st.failures, 0);
  EXPECT_GT(st.overlap, 500);
  EXPECT_GT(st.disjoint, 3000);
}

TEST(GjkDistanceTest, BoxesMatchBruteForceIncludingParallelFaces) {
  Rng rng(31);
  const ShapeSet s = boxes();
  const Vec3 half[3] = {{0.5, 0.5, 0.5}, {1, 0.25, 0.5}, {0.15, 0.85, 0.45}};
  Stats random_st, parallel_st;
  for (int t = 0; t < 9000; ++t) {
    const int i = t % 3, j = (t / 3) % 3;
    Pose pa, pb;
    if (t % 3 == 0) {
      random_pose_pair(rng, s.views[i], s.views[j], pa, pb);
      check_pair(s.views[i], pa, s.views[j], pb, random_st);
      continue;
    }
    parallel_pose_pair(rng, half[i], half[j], uniform(rng, -0.1, 1), 2, pa, pb);
    if (t % 3 == 2) pb.q = normalized(pb.q * quat_from_axis_angle(random_unit(rng), uniform(rng, 0, 1e-7)));
    check_pair(s.views[i], pa, s.views[j], pb, parallel_st);
  }
  random_st.print("boxes, random poses");
  parallel_st.print("boxes, (nearly) parallel faces");
  EXPECT_EQ(random_st.failures + parallel_st.failures, 0);
  EXPECT_GT(parallel_st.disjoint, 3000);
}

TEST(GjkDistanceTest, DegenerateCoresMatchBruteForce) {
  Rng rng(41);
  const ShapeSet s = mixed(rng); // point, segment, polygon, box, tetrahedron, icosahedron, hull
  const int n = static_cast<int>(s.views.size());
  Stats st;
  for (int t = 0; t < 7000; ++t) {
    const CoreView &a = s.views[t % n], &b = s.views[(t / n) % n];
    Pose pa, pb;
    random_pose_pair(rng, a, b, pa, pb);
    check_pair(a, pa, b, pb, st);
  }
  st.print("points, segments, polygons, solids");
  EXPECT_EQ(st.failures, 0);
  EXPECT_GT(st.overlap, 300);
}

TEST(GjkDistanceTest, CoincidentAndSeparatedPoints) {
  Rng rng(51);
  const ShapeSet s = mixed(rng);
  const CoreView &p = s.views[0];
  GjkCache cache;
  const Pose pa{{1, 2, 3}, Quat::identity(), 1};
  EXPECT_TRUE(contact::gjk_distance(p, pa, p, pa, kInf, cache).intersect);
  const Pose pb{{1, 2, 7}, Quat::identity(), 1};
  const GjkResult r = contact::gjk_distance(p, pa, p, pb, kInf, cache);
  EXPECT_FALSE(r.intersect);
  EXPECT_DOUBLE_EQ(r.distance, 4);
  EXPECT_DOUBLE_EQ(r.gap, 4);
  EXPECT_DOUBLE_EQ(r.axis.z, 1);
}

TEST(GjkDistanceTest, TranslationInvariantFarFromOrigin) {
  Rng rng(61);
  const ShapeSet s = random_hulls(rng, 8);
  for (int t = 0; t < 1000; ++t) {
    const CoreView &a = s.views[t % 8], &b = s.views[(t / 8) % 8];
    Pose pa, pb;
    random_pose_pair(rng, a, b, pa, pb);
    GjkCache c1, c2;
    const GjkResult near = contact::gjk_distance(a, pa, b, pb, kInf, c1);
    const Vec3 shift{1e4, -3e4, 2e4};
    pa.x += shift;
    pb.x += shift;
    const GjkResult far = contact::gjk_distance(a, pa, b, pb, kInf, c2);
    ASSERT_EQ(near.intersect, far.intersect);
    ASSERT_NEAR(near.distance, far.distance, 1e-9 * (near.distance + 1));
  }
}

} // namespace
} // namespace polydem::test
