// The reference detector on configurations with closed-form answers.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "contact_test_util.hpp"

using namespace polydem;
using namespace polydem::contact;
using polydem::test::Body;
using polydem::test::count_type;
using polydem::test::detect_ref;

namespace {

Pose at(Vec3 x, Quat q = Quat::identity()) { return {x, q, 1}; }

TEST(ReferenceDetector, TwoSpheresGiveOneVertexVertexContact) {
  const Body s(geometry::point_core(), 0.5);
  const auto touching = detect_ref(s, at({0, 0, 0}), s, at({0.6, 0.8, 0})); // d = r_A + r_B exactly
  ASSERT_EQ(touching.status, DetectStatus::Ok);
  EXPECT_TRUE(touching.contacts.empty());
  const auto d2 = detect_ref(s, at({0, 0, 0}), s, at({0.54, 0.72, 0}));
  ASSERT_EQ(d2.contacts.size(), 1u);
  EXPECT_EQ(d2.contacts[0].type, ContactType::VertexVertex);
  EXPECT_NEAR(d2.contacts[0].overlap, 0.1, 1e-14);
  EXPECT_NEAR(d2.contacts[0].normal.x, 0.6, 1e-14);
  EXPECT_NEAR(d2.contacts[0].normal.y, 0.8, 1e-14);
  EXPECT_NEAR(d2.contacts[0].point.x, 0.27, 1e-14);
  EXPECT_NEAR(d2.contacts[0].lever_b.y, -0.36, 1e-14);
  EXPECT_TRUE(detect_ref(s, at({0, 0, 0}), s, at({1.0001, 0, 0})).contacts.empty());
}

TEST(ReferenceDetector, SphereOnBoxFaceEdgeAndCorner) {
  const Body box(geometry::box_core(1, 1, 1), 0.05);
  const Body s(geometry::point_core(), 0.2);
  const auto face = detect_ref(s, at({0.1, -0.2, 0.7}), box, at({0, 0, 0}));
  ASSERT_EQ(face.contacts.size(), 1u);
  EXPECT_EQ(face.contacts[0].type, ContactType::VertexFace);
  EXPECT_EQ(face.contacts[0].kind_b, FeatureKind::Face);
  EXPECT_NEAR(face.contacts[0].overlap, 0.25 - 0.2, 1e-14);
  EXPECT_NEAR(face.contacts[0].normal.z, -1, 1e-14);
  const auto edge = detect_ref(s, at({0.1, 0.6, 0.6}), box, at({0, 0, 0}));
  ASSERT_EQ(edge.contacts.size(), 1u);
  EXPECT_EQ(edge.contacts[0].type, ContactType::VertexEdge);
  EXPECT_NEAR(edge.contacts[0].overlap, 0.25 - 0.1 * std::sqrt(2.0), 1e-14);
  const auto corner = detect_ref(s, at({0.6, 0.6, 0.6}), box, at({0, 0, 0}));
  ASSERT_EQ(corner.contacts.size(), 1u);
  EXPECT_EQ(corner.contacts[0].type, ContactType::VertexVertex);
  EXPECT_NEAR(corner.contacts[0].overlap, 0.25 - 0.1 * std::sqrt(3.0), 1e-14);
}

TEST(ReferenceDetector, OffsetParallelBoxesGiveTheOverlapRectangleCorners) {
  const Body box(geometry::box_core(1, 1, 1), 0.05);
  // A on top of B, shifted by (0.3, 0.2): overlap rectangle 0.7 × 0.8. Its corners: one vertex of A
  // inside B's top face, one vertex of B inside A's bottom face, two edge crossings.
  const auto d = detect_ref(box, at({0.3, 0.2, 1.08}), box, at({0, 0, 0}));
  ASSERT_EQ(d.status, DetectStatus::Ok);
  ASSERT_EQ(d.contacts.size(), 4u);
  EXPECT_EQ(count_type(d, ContactType::VertexFace), 2);
  EXPECT_EQ(count_type(d, ContactType::EdgeEdge), 2);
  for (const auto &c : d.contacts) {
    EXPECT_TRUE(c.face_face);
    EXPECT_NEAR(c.overlap, 0.02, 1e-14);
    EXPECT_NEAR(c.normal.z, -1, 1e-14);
    EXPECT_NEAR(c.point.z, 0.54, 1e-14);
  }
}

TEST(ReferenceDetector, AlignedBoxesGiveFourVertexVertexCorners) {
  const Body box(geometry::box_core(1, 1, 1), 0.05);
  const auto d = detect_ref(box, at({0, 0, 1.09}), box, at({0, 0, 0}));
  ASSERT_EQ(d.contacts.size(), 4u);
  EXPECT_EQ(count_type(d, ContactType::VertexVertex), 4);
  for (const auto &c : d.contacts) EXPECT_TRUE(c.face_face);
}

TEST(ReferenceDetector, YawedBoxGivesTheEightCornersOfTheOverlapOctagon) {
  const Body box(geometry::box_core(1, 1, 1), 0.05);
  const Quat yaw = quat_from_axis_angle({0, 0, 1}, std::numbers::pi / 4);
  const auto d = detect_ref(box, at({0, 0, 1.09}, yaw), box, at({0, 0, 0}));
  ASSERT_EQ(d.contacts.size(), 8u);
  EXPECT_EQ(count_type(d, ContactType::EdgeEdge), 8);
  for (const auto &c : d.contacts) {
    EXPECT_TRUE(c.face_face);
    EXPECT_NEAR(c.overlap, 0.01, 1e-14);
  }
}

TEST(ReferenceDetector, SlightlyTiltedBoxKeepsItsFaceContactWithinTolerance) {
  const Body box(geometry::box_core(1, 1, 1), 0.05);
  const Quat tilt = quat_from_axis_angle({1, 0, 0}, 1e-4);
  const auto d = detect_ref(box, at({0.3, 0.2, 1.08}, tilt), box, at({0, 0, 0}));
  ASSERT_EQ(d.contacts.size(), 4u);
  for (const auto &c : d.contacts) EXPECT_TRUE(c.face_face);
  const DetectorOptions exact(0.0);
  const auto e = detect_ref(box, at({0.3, 0.2, 1.08}, tilt), box, at({0, 0, 0}), exact);
  EXPECT_LT(e.contacts.size(), 4u); // without tolerance only the lowest features touch
}

TEST(ReferenceDetector, CrossedEdgesGiveOneEdgeEdgeContact) {
  const Body box(geometry::box_core(1, 1, 1), 0.05);
  const Real h = std::sqrt(0.5); // half diagonal: an edge-down box reaches h below its centre
  const Quat qa = quat_from_axis_angle({1, 0, 0}, std::numbers::pi / 4);
  const Quat qb = quat_from_axis_angle({0, 1, 0}, std::numbers::pi / 4);
  const auto d = detect_ref(box, at({0, 0, h + 0.5 + 0.07}), box, at({0, 0, 0}, qb));
  const auto x = detect_ref(box, at({0, 0, 2 * h + 0.07}, qa), box, at({0, 0, 0}, qb));
  ASSERT_EQ(x.contacts.size(), 1u);
  EXPECT_EQ(x.contacts[0].type, ContactType::EdgeEdge);
  EXPECT_NEAR(x.contacts[0].overlap, 0.03, 1e-14);
  EXPECT_NEAR(x.contacts[0].point.z, h + 0.035, 1e-14);
  // An upright box on an edge-up box: B's top edge spans A's bottom face; its end vertices lie
  // exactly below A's bottom edges: two vertex–edge contacts; no antiparallel faces, no face–face.
  ASSERT_EQ(d.contacts.size(), 2u);
  EXPECT_EQ(count_type(d, ContactType::VertexEdge), 2);
  for (const auto &c : d.contacts) {
    EXPECT_FALSE(c.face_face);
    EXPECT_NEAR(c.overlap, 0.03, 1e-14);
  }
}

TEST(ReferenceDetector, CapsulesCrossedAndParallel) {
  const Body cap(geometry::segment_core(1), 0.1);
  const Quat qz = quat_from_axis_angle({0, 0, 1}, std::numbers::pi / 2);
  const auto crossed = detect_ref(cap, at({0, 0, 0}), cap, at({0, 0, 0.15}, qz));
  ASSERT_EQ(crossed.contacts.size(), 1u);
  EXPECT_EQ(crossed.contacts[0].type, ContactType::EdgeEdge);
  EXPECT_NEAR(crossed.contacts[0].overlap, 0.05, 1e-14);
  // Parallel, shifted along the axis: parallel edges are left to the end vertices.
  const auto parallel = detect_ref(cap, at({0, 0, 0}), cap, at({0.3, 0, 0.15}));
  ASSERT_EQ(parallel.contacts.size(), 2u);
  EXPECT_EQ(count_type(parallel, ContactType::VertexEdge), 2);
  const auto aligned = detect_ref(cap, at({0, 0, 0}), cap, at({0, 0, 0.15}));
  ASSERT_EQ(aligned.contacts.size(), 2u);
  EXPECT_EQ(count_type(aligned, ContactType::VertexVertex), 2);
}

TEST(ReferenceDetector, SphereOnPlateFrontAndBack) {
  const Body plate(geometry::convex_hull({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}), 0.02);
  const Body s(geometry::point_core(), 0.1);
  for (const Real z : {0.1, -0.1}) {
    const auto d = detect_ref(s, at({0.1, 0.2, z}), plate, at({0, 0, 0}));
    ASSERT_EQ(d.contacts.size(), 1u) << z;
    EXPECT_EQ(d.contacts[0].type, ContactType::VertexFace);
    EXPECT_NEAR(d.contacts[0].overlap, 0.02, 1e-14);
    EXPECT_NEAR(d.contacts[0].normal.z, z > 0 ? -1 : 1, 1e-14);
  }
  const auto edge = detect_ref(s, at({-0.5 - 0.05, 0.2, 0}), plate, at({0, 0, 0}));
  ASSERT_EQ(edge.contacts.size(), 1u);
  EXPECT_EQ(edge.contacts[0].type, ContactType::VertexEdge);
}

TEST(ReferenceDetector, InterpenetratingCoresAreReported) {
  const Body box(geometry::box_core(1, 1, 1), 0.05);
  const Body s(geometry::point_core(), 0.2);
  const Body cap(geometry::segment_core(1), 0.1);
  EXPECT_EQ(detect_ref(box, at({0, 0, 0}), box, at({0, 0, 0})).status, DetectStatus::CoresIntersect);
  EXPECT_EQ(detect_ref(box, at({0.9, 0.1, 0}), box, at({0, 0, 0})).status, DetectStatus::CoresIntersect);
  EXPECT_EQ(detect_ref(s, at({0.1, 0.1, 0.1}), box, at({0, 0, 0})).status, DetectStatus::CoresIntersect);
  EXPECT_EQ(detect_ref(cap, at({0, 0, 0}), box, at({0, 0, 0})).status, DetectStatus::CoresIntersect);
  EXPECT_EQ(detect_ref(s, at({0, 0, 0}), s, at({0, 0, 0})).status, DetectStatus::CoresIntersect);
  EXPECT_EQ(detect_ref(s, at({0.1, 0, 0}), cap, at({0, 0, 0})).status, DetectStatus::CoresIntersect);
}

TEST(ReferenceDetector, ContactsDoNotDependOnTranslationOrScale) {
  const Body box(geometry::box_core(1, 1, 1), 0.05);
  const Quat yaw = quat_from_axis_angle({0, 0, 1}, 0.3);
  const auto d0 = detect_ref(box, at({0.2, 0.1, 1.08}, yaw), box, at({0, 0, 0}));
  const Vec3 shift{12.5, -3.25, 7};
  const auto d1 = detect_ref(box, at(Vec3{0.2, 0.1, 1.08} + shift, yaw), box, at(shift));
  const auto d2 = detect_ref(box, {{0.4, 0.2, 2.16}, yaw, 2}, box, {{0, 0, 0}, Quat::identity(), 2});
  ASSERT_EQ(d0.contacts.size(), d1.contacts.size());
  ASSERT_EQ(d0.contacts.size(), d2.contacts.size());
  for (size_t k = 0; k < d0.contacts.size(); ++k) {
    EXPECT_EQ(d0.contacts[k].id_a, d1.contacts[k].id_a);
    EXPECT_NEAR(d0.contacts[k].overlap, d1.contacts[k].overlap, 1e-12);
    EXPECT_NEAR(2 * d0.contacts[k].overlap, d2.contacts[k].overlap, 1e-12);
    EXPECT_NEAR(d0.contacts[k].lever_a.x, d1.contacts[k].lever_a.x, 1e-12);
  }
}

} // namespace
