// GJK warm start and early exit: a cached axis after a small motion gives the same distance in
// fewer iterations, and an early exit (gap >= stop_gap) never claims a pair apart wrongly.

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

/// Hulls and boxes, appended into one set of views.
ShapeSet solids(Rng &rng) {
  ShapeSet s = random_hulls(rng, 12);
  ShapeSet b = boxes();
  for (auto &p : b.packed) s.packed.push_back(std::move(p));
  s.views.insert(s.views.end(), b.views.begin(), b.views.end());
  return s;
}

/// Moves a pose by a small translation and rotation.
Pose nudge(Rng &rng, Pose p, Real step) {
  p.x += step * random_unit(rng);
  p.q = normalized(p.q * quat_from_axis_angle(random_unit(rng), step));
  return p;
}

TEST(GjkWarmStartTest, SameDistanceFewerIterationsAfterSmallMotion) {
  Rng rng(71);
  const ShapeSet s = solids(rng);
  const int n = static_cast<int>(s.views.size());
  long cold_iterations = 0, warm_iterations = 0, pairs = 0;
  for (int t = 0; t < 4000; ++t) {
    const CoreView &a = s.views[t % n], &b = s.views[(t / n) % n];
    Pose pa, pb;
    random_pose_pair(rng, a, b, pa, pb);
    GjkCache cache;
    contact::gjk_distance(a, pa, b, pb, kInf, cache);
    pa = nudge(rng, pa, 1e-3);
    pb = nudge(rng, pb, 1e-3);
    GjkCache fresh;
    const GjkResult cold = contact::gjk_distance(a, pa, b, pb, kInf, fresh);
    const GjkResult warm = contact::gjk_distance(a, pa, b, pb, kInf, cache);
    ASSERT_EQ(cold.intersect, warm.intersect);
    ASSERT_NEAR(cold.distance, warm.distance, 1e-9 * cold.distance + 1e-13);
    cold_iterations += cold.iterations;
    warm_iterations += warm.iterations;
    ++pairs;
  }
  std::printf("[ stats    ] iterations per call: cold %.2f, warm after a small motion %.2f\n",
              double(cold_iterations) / double(pairs), double(warm_iterations) / double(pairs));
  EXPECT_LE(warm_iterations, cold_iterations);
}

TEST(GjkEarlyExitTest, NeverClaimsApartWrongly) {
  Rng rng(81);
  const ShapeSet s = solids(rng);
  const int n = static_cast<int>(s.views.size());
  long exits = 0;
  for (int t = 0; t < 4000; ++t) {
    const CoreView &a = s.views[t % n], &b = s.views[(t / n) % n];
    Pose pa, pb;
    random_pose_pair(rng, a, b, pa, pb);
    const Real size = extent(a, pa) + extent(b, pb);
    const Reference ref = reference(to_world(a, pa), to_world(b, pb), size);
    const Real truth = ref.relation == Relation::Disjoint ? ref.distance : 0;
    GjkCache cache;
    if (t % 2 == 1) contact::gjk_distance(a, nudge(rng, pa, 0.05), b, nudge(rng, pb, 0.05), kInf, cache);
    const Real stop = uniform(rng, 0, 1.5) * truth + (t % 5 == 0 ? uniform(rng, 0, 0.1) * size : 0);
    const GjkResult r = contact::gjk_distance(a, pa, b, pb, stop, cache);
    if (r.gap >= stop) {
      ++exits;
      ASSERT_FALSE(r.intersect);
      ASSERT_GE(truth, stop - 1e-13 * size) << "claimed apart wrongly, t = " << t;
      ASSERT_LE(r.gap, truth + 1e-13 * size);
      ASSERT_EQ(r.distance, r.gap);
    } else {
      // no exit: converged fully, so the pair really is closer than stop
      ASSERT_LE(truth, stop + 1e-9 * truth + 1e-13 * size) << "missed an exit, t = " << t;
      if (ref.relation == Relation::Disjoint) {
        ASSERT_NEAR(r.distance, truth, 1e-9 * truth + 1e-13 * size);
      }
    }
    ASSERT_TRUE(cache.axis == r.axis);
  }
  std::printf("[ stats    ] early exits: %ld of 4000\n", exits);
  EXPECT_GT(exits, 1000);
}

TEST(GjkEarlyExitTest, CachedAxisExitsAfterOneSupport) {
  Rng rng(91);
  const ShapeSet s = solids(rng);
  const int n = static_cast<int>(s.views.size());
  int checked = 0;
  for (int t = 0; t < 2000; ++t) {
    const CoreView &a = s.views[t % n], &b = s.views[(t / n) % n];
    Pose pa, pb;
    random_pose_pair(rng, a, b, pa, pb);
    GjkCache cache;
    const GjkResult full = contact::gjk_distance(a, pa, b, pb, kInf, cache);
    if (full.intersect || full.distance <= 0) continue;
    const GjkResult again = contact::gjk_distance(a, pa, b, pb, 0.5 * full.distance, cache);
    ASSERT_EQ(again.iterations, 1);
    ASSERT_NEAR(again.gap, full.gap, 1e-12 * (full.gap + 1));
    ++checked;
  }
  EXPECT_GT(checked, 500);
}

} // namespace
} // namespace polydem::test
