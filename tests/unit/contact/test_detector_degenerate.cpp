// Degenerate and borderline inputs: every geometric contact counted exactly once; the fast
// detector agrees with the reference on each.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "contact_test_util.hpp"
#include "polydem/bench/pose_pairs.hpp"
#include "random_pose.hpp"

using namespace polydem;
using namespace polydem::contact;
using polydem::test::Body;
using polydem::test::count_type;
using polydem::test::detect_ref;
using polydem::test::Detected;

namespace {

Pose at(Vec3 x, Quat q = Quat::identity()) { return {x, q, 1}; }

/// Reference result, checked against the fast detector (fresh and warm cache).
Detected detect_both(const Body &a, const Pose &pa, const Body &b, const Pose &pb) {
  const Detected ref = detect_ref(a, pa, b, pb);
  test::FastCache cache;
  for (int visit = 0; visit < 2; ++visit) {
    const Detected fast = test::detect_fast(a, pa, b, pb, cache);
    EXPECT_EQ(fast.status, ref.status);
    EXPECT_EQ(fast.contacts.size(), ref.contacts.size());
    for (size_t k = 0; k < std::min(fast.contacts.size(), ref.contacts.size()); ++k) {
      EXPECT_EQ(fast.contacts[k].id_a, ref.contacts[k].id_a);
      EXPECT_EQ(fast.contacts[k].id_b, ref.contacts[k].id_b);
      EXPECT_EQ(fast.contacts[k].overlap, ref.contacts[k].overlap);
    }
  }
  return ref;
}

TEST(DetectorDegenerate, SphereAroundCoresTouchesExactlyOnce) {
  // A sphere (point core) anywhere within reach of a box or a random hull: one contact, whose
  // distance is the point–core distance — faces, edges and vertices partition the outside.
  test::Rng rng(5);
  std::vector<Vec3> cloud;
  for (int k = 0; k < 40; ++k) cloud.push_back(test::random_in_ball(rng, 1));
  const Body hull(geometry::convex_hull(cloud), 0.05), box(geometry::box_core(1, 0.8, 0.6), 0.05);
  const Body sphere(geometry::point_core(), 0.1);
  for (const Body *b : {&box, &hull}) {
    int tested = 0;
    for (int k = 0; k < 4000; ++k) {
      const Pose pa = at(test::random_in_ball(rng, 1.2));
      const Real d = bench::core_distance(sphere.view(), pa, b->view(), at({0, 0, 0}));
      if (!(d > 1e-9 && d < 0.15 - 1e-9)) continue;
      ++tested;
      const Detected got = detect_both(sphere, pa, *b, at({0, 0, 0}));
      ASSERT_EQ(got.contacts.size(), 1u) << "sphere at " << pa.x.x << " " << pa.x.y << " " << pa.x.z;
      EXPECT_NEAR(got.contacts[0].distance, d, 1e-10);
    }
    EXPECT_GT(tested, 200);
  }
}

TEST(DetectorDegenerate, SphereExactlyAboveEdgesAndCornersTouchesOnce) {
  const Body box(geometry::box_core(1, 1, 1), 0.05), sphere(geometry::point_core(), 0.1);
  const Real h = 0.08 / std::sqrt(2.0), c = 0.08 / std::sqrt(3.0);
  const Vec3 spots[] = {{0.5 + h, 0.5 + h, 0.2}, {0.5 + c, 0.5 + c, 0.5 + c}, {0.5 + 0.08, 0.5, 0.5}, {0.5, 0.5, 0.58},
                        {0.0, 0.5, 0.58},        {0.5 + 0.08, 0.0, 0.0}};
  for (const Vec3 &p : spots) {
    const Detected got = detect_both(sphere, at(p), box, at({0, 0, 0}));
    ASSERT_EQ(got.contacts.size(), 1u) << p.x << " " << p.y << " " << p.z;
    EXPECT_NEAR(got.contacts[0].overlap, 0.15 - 0.08, 1e-14);
  }
}

TEST(DetectorDegenerate, DuplicatedVerticesGiveTheSameContacts) {
  std::vector<Vec3> pts;
  for (int k = 0; k < 8; ++k) pts.push_back({k & 1 ? 0.5 : -0.5, k & 2 ? 0.5 : -0.5, k & 4 ? 0.5 : -0.5});
  std::vector<Vec3> doubled = pts;
  doubled.insert(doubled.end(), pts.begin(), pts.end());
  const Body box(geometry::convex_hull(pts), 0.05), box2(geometry::convex_hull(doubled), 0.05);
  const Quat yaw = quat_from_axis_angle({0, 0, 1}, 0.4);
  const Detected a = detect_both(box, at({0.2, 0.1, 1.08}, yaw), box, at({0, 0, 0}));
  const Detected b = detect_both(box2, at({0.2, 0.1, 1.08}, yaw), box2, at({0, 0, 0}));
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (size_t k = 0; k < a.contacts.size(); ++k) EXPECT_EQ(a.contacts[k].overlap, b.contacts[k].overlap);
}

TEST(DetectorDegenerate, EdgeExactlyParallelToAFaceGivesItsTwoEndVertices) {
  // Body frames are principal frames: the bar's long axis (smallest moment) stays x, the slab's
  // thin axis (largest moment) stays z.
  const Body slab(geometry::box_core(2, 2, 1), 0.05), bar(geometry::box_core(1.2, 1, 1), 0.05);
  const Quat roll = quat_from_axis_angle({1, 0, 0}, std::numbers::pi / 4);
  const Detected d = detect_both(bar, at({0.05, 0.05, 0.5 + std::sqrt(0.5) + 0.07}, roll), slab, at({0, 0, 0}));
  ASSERT_EQ(d.contacts.size(), 2u);
  EXPECT_EQ(count_type(d, ContactType::VertexFace), 2);
  for (const auto &c : d.contacts) {
    EXPECT_FALSE(c.face_face);
    EXPECT_NEAR(c.overlap, 0.03, 1e-14);
  }
}

TEST(DetectorDegenerate, CollinearSegmentsMeetEndToEnd) {
  const Body cap(geometry::segment_core(1), 0.1);
  const Detected d = detect_both(cap, at({0, 0, 0}), cap, at({1.15, 0, 0}));
  ASSERT_EQ(d.contacts.size(), 1u);
  EXPECT_EQ(d.contacts[0].type, ContactType::VertexVertex);
  EXPECT_NEAR(d.contacts[0].overlap, 0.05, 1e-14);
}

TEST(DetectorDegenerate, CapsuleLyingOnAFace) {
  const Body cap(geometry::segment_core(0.6), 0.1), box(geometry::box_core(1, 1, 1), 0.05);
  const Detected d = detect_both(cap, at({0.1, 0.2, 0.62}), box, at({0, 0, 0}));
  ASSERT_EQ(d.contacts.size(), 2u);
  EXPECT_EQ(count_type(d, ContactType::VertexFace), 2);
  for (const auto &c : d.contacts) EXPECT_NEAR(c.overlap, 0.03, 1e-14);
}

TEST(DetectorDegenerate, ParallelEdgesAreLeftToTheirEndVertices) {
  // Two boxes standing on an edge along y, side by side along x, rotated 45° about y: their
  // facing edges are parallel; the contacts come from the edges' end vertices.
  const Body box(geometry::box_core(1, 1, 1), 0.05);
  const Quat q = quat_from_axis_angle({0, 1, 0}, std::numbers::pi / 4);
  const Real w = std::sqrt(0.5);
  const Detected d = detect_both(box, at({0, 0, 0}, q), box, at({2 * w + 0.07, 0.3, 0}, q));
  EXPECT_EQ(count_type(d, ContactType::EdgeEdge), 0);
  ASSERT_EQ(d.contacts.size(), 2u);
  for (const auto &c : d.contacts) EXPECT_NEAR(c.overlap, 0.03, 1e-14);
}

TEST(DetectorDegenerate, PointAndSegmentCoresIntersecting) {
  const Body cap(geometry::segment_core(1), 0.1), sphere(geometry::point_core(), 0.1);
  EXPECT_EQ(detect_both(sphere, at({0.2, 0, 0}), cap, at({0, 0, 0})).status, DetectStatus::CoresIntersect);
  EXPECT_EQ(detect_both(cap, at({0, 0, 0}), cap, at({0, 0, 0})).status, DetectStatus::CoresIntersect);
  const Quat qz = quat_from_axis_angle({0, 0, 1}, std::numbers::pi / 2);
  EXPECT_EQ(detect_both(cap, at({0, 0, 0}), cap, at({0, 0, 0}, qz)).status, DetectStatus::CoresIntersect);
}

} // namespace
