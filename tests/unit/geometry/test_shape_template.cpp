// Shape templates: the principal frame (centroid at 0, diagonal inertia with ascending moments,
// right-handed), the transform back to the input frame, and input validation.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "expect_math.hpp"
#include "polydem/core/error.hpp"
#include "polydem/geometry/factories.hpp"
#include "polydem/geometry/hull.hpp"
#include "polydem/geometry/shape_template.hpp"
#include "random_pose.hpp"

namespace polydem::geometry {
namespace {

using test::Rng;

using test::expect_mat_near;
using test::max_abs;

Real determinant(const Mat3 &m) {
  return m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) - m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
         m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
}

ConvexCore moved_core(ConvexCore core, Rng &rng) {
  transform_core(core, {rotation_matrix(test::random_rotation(rng)), test::random_in_ball(rng, 2)});
  return core;
}

ConvexCore random_hull(Rng &rng) {
  std::vector<Vec3> p;
  for (int i = 0; i < 15; ++i) {
    const Vec3 x = test::random_in_ball(rng, 1);
    p.push_back({1.3 * x.x, 0.8 * x.y, 0.4 * x.z});
  }
  return moved_core(convex_hull(p), rng);
}

// All the promises of a template built from `core` (in the input frame) and `radius`.
void expect_valid_template(const ConvexCore &core, Real radius) {
  const MassProperties input = dilated_mass_properties(core, radius);
  const ShapeTemplate t = make_template("shape", core, radius);
  const Real size = std::sqrt(input.inertia(0, 0) / input.volume), scale = max_abs(input.inertia);
  EXPECT_EQ(t.name, "shape");
  EXPECT_EQ(t.radius, radius);
  // The core really is in its principal frame: recomputing from it gives centroid 0, diagonal inertia.
  const MassProperties again = dilated_mass_properties(t.core, radius);
  EXPECT_NEAR(norm(again.centroid), 0, 1e-12 * size);
  const Vec3 &m = t.principal_moments;
  expect_mat_near(again.inertia, {{{m.x, 0, 0}, {0, m.y, 0}, {0, 0, m.z}}}, 1e-12 * scale);
  expect_mat_near(t.mass.inertia, {{{m.x, 0, 0}, {0, m.y, 0}, {0, 0, m.z}}}, 0);
  EXPECT_LE(m.x, m.y);
  EXPECT_LE(m.y, m.z);
  EXPECT_NEAR(t.mass.volume, input.volume, 1e-12 * input.volume);
  EXPECT_NEAR(t.mass.surface_area, input.surface_area, 1e-12 * input.surface_area);
  // A proper rotation that maps the template back onto the input.
  const Mat3 &q = t.to_input.rotation;
  EXPECT_NEAR(determinant(q), 1, 1e-12);
  expect_mat_near(q * transpose(q), Mat3::identity(), 1e-12);
  ASSERT_EQ(t.core.num_vertices(), core.num_vertices());
  Real r_max = 0;
  for (int v = 0; v < core.num_vertices(); ++v) {
    EXPECT_NEAR(norm(t.to_input.apply(t.core.vertices[v]) - core.vertices[v]), 0, 1e-12 * (1 + size));
    r_max = std::max(r_max, norm(t.core.vertices[v]));
  }
  EXPECT_NEAR(t.bounding_radius, r_max + radius, 1e-15 * t.bounding_radius);
  EXPECT_EQ(check_core(t.core), "");
  const MassProperties back = input_frame_mass_properties(t);
  EXPECT_NEAR(norm(back.centroid - input.centroid), 0, 1e-12 * (1 + size));
  expect_mat_near(back.inertia, input.inertia, 1e-12 * scale);
}

TEST(ShapeTemplatePropertyTest, PrincipalFrameOfMovedFactoryCores) {
  Rng rng(42);
  expect_valid_template(moved_core(box_core(1, 0.6, 0.3), rng), 0.1);
  expect_valid_template(moved_core(tetrahedron_core(1), rng), 0.2);
  expect_valid_template(moved_core(segment_core(1.5), rng), 0.3);
  expect_valid_template(moved_core(point_core(), rng), 0.5);
  expect_valid_template(moved_core(icosahedron_core(0.5), rng), 0);
}

TEST(ShapeTemplatePropertyTest, PrincipalFrameOfRandomHullsAndPolygons) {
  Rng rng(7);
  for (int i = 0; i < 5; ++i) expect_valid_template(random_hull(rng), 0.05 * i);
  const ConvexCore plate = convex_hull({{0, 0, 0}, {1.2, 0.1, 0}, {1.0, 0.7, 0}, {0.1, 0.5, 0}, {0.5, -0.2, 0}});
  expect_valid_template(moved_core(plate, rng), 0.1);
}

// A box a > b > c: the smallest moment is about the longest axis, so the principal x axis is ±x.
TEST(ShapeTemplateVerificationTest, BoxAxesAreOrderedByMoment) {
  const Real a = 1.0, b = 0.6, c = 0.3;
  const ShapeTemplate t = make_template("box", box_core(a, b, c), 0);
  const Real v = a * b * c;
  EXPECT_NEAR(t.principal_moments.x, v * (b * b + c * c) / 12, 1e-14);
  EXPECT_NEAR(t.principal_moments.y, v * (a * a + c * c) / 12, 1e-14);
  EXPECT_NEAR(t.principal_moments.z, v * (a * a + b * b) / 12, 1e-14);
  EXPECT_NEAR(std::abs(t.to_input.rotation(0, 0)), 1, 1e-12);
  EXPECT_NEAR(t.bounding_radius, std::sqrt(a * a + b * b + c * c) / 2, 1e-14);
}

void expect_error_naming(const ConvexCore &core, Real radius, const std::string &what) {
  try {
    make_template("bad", core, radius);
    ADD_FAILURE() << "no error for radius " << radius;
  } catch (const Error &e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
    EXPECT_NE(msg.find("'bad'"), std::string::npos) << msg;
  }
}

TEST(ShapeTemplateErrorTest, RejectsBadRadiusAndZeroVolume) {
  expect_error_naming(box_core(1, 1, 1), -0.25, "-0.25");
  expect_error_naming(box_core(1, 1, 1), std::numeric_limits<Real>::quiet_NaN(), "nan");
  expect_error_naming(box_core(1, 1, 1), std::numeric_limits<Real>::infinity(), "inf");
  expect_error_naming(point_core(), 0, "zero volume");
  expect_error_naming(segment_core(1), 0, "zero volume");
  ConvexCore broken = box_core(1, 1, 1);
  broken.face_normals[0] = -broken.face_normals[0];
  expect_error_naming(broken, 0.1, "invalid core");
}

} // namespace
} // namespace polydem::geometry
