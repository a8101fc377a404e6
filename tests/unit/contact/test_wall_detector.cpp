// Particle–wall contacts: spheres, resting and tilted cubes, lying capsules; counted once.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "contact_test_util.hpp"
#include "polydem/contact/wall_detector.hpp"

using namespace polydem;
using namespace polydem::contact;
using polydem::test::Body;

namespace {

std::vector<FeatureContact> on_wall(const Body &b, const Pose &p, const Wall &w, DetectStatus *status = nullptr) {
  std::vector<FeatureContact> buf(kMaxPairContacts);
  ContactBuffer out{buf.data(), kMaxPairContacts};
  detect_wall(b.view(), p, w, DetectorOptions(), out);
  if (status) *status = out.status;
  buf.resize(out.count);
  return buf;
}

const Wall kFloor{{0, 0, 0}, {0, 0, 1}, 0};

TEST(WallDetector, SphereTouchesOnceWithTheRightOverlapAndPoint) {
  const Body s(geometry::point_core(), 0.1);
  const auto c = on_wall(s, {{0.3, 0.2, 0.08}, Quat::identity(), 1}, kFloor);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].overlap, 0.02, 1e-15);
  EXPECT_NEAR(c[0].normal.z, -1, 1e-15);
  EXPECT_NEAR(c[0].point.z, -0.01, 1e-15); // midway through the overlap
  EXPECT_NEAR(c[0].lever_b.x, 0.3, 1e-15);
  EXPECT_TRUE(on_wall(s, {{0, 0, 0.11}, Quat::identity(), 1}, kFloor).empty());
}

TEST(WallDetector, RestingCubeGivesOneFaceFaceContactWhateverItsYaw) {
  const Body cube(geometry::box_core(1, 1, 1), 0.05);
  for (const Real yaw : {0.0, 0.3, 1.1}) {
    const auto c = on_wall(cube, {{0, 0, 0.54}, quat_from_axis_angle({0, 0, 1}, yaw), 1}, kFloor);
    ASSERT_EQ(c.size(), 4u) << yaw;
    for (const auto &k : c) {
      EXPECT_TRUE(k.face_face);
      EXPECT_NEAR(k.overlap, 0.01, 1e-14);
    }
  }
}

TEST(WallDetector, TiltedCubeTouchesWithItsLowestCornerOnly) {
  const Body cube(geometry::box_core(1, 1, 1), 0.05);
  const Quat tilt = quat_from_axis_angle(normalized(Vec3{1, 1, 0}), 0.3);
  Real lowest = 1e9;
  for (int i = 0; i < 8; ++i) lowest = std::min(lowest, rotate(tilt, cube.view().vertices[i]).z);
  const auto c = on_wall(cube, {{0, 0, -lowest + 0.03}, tilt, 1}, kFloor);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].overlap, 0.02, 1e-14);
  EXPECT_FALSE(c[0].face_face);
}

TEST(WallDetector, LyingCapsuleGivesItsTwoEndsAndAWallRadiusCounts) {
  const Body cap(geometry::segment_core(1), 0.1);
  const Wall padded{{0, 0, 0}, {0, 0, 1}, 0.02};
  const auto c = on_wall(cap, {{0, 0, 0.11}, Quat::identity(), 1}, padded);
  ASSERT_EQ(c.size(), 2u);
  for (const auto &k : c) EXPECT_NEAR(k.overlap, 0.01, 1e-15);
  DetectStatus status;
  EXPECT_TRUE(on_wall(cap, {{0, 0, -0.01}, Quat::identity(), 1}, padded, &status).empty());
  EXPECT_EQ(status, DetectStatus::CoresIntersect);
}

} // namespace
