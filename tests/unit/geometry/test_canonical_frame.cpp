// Principal frames where moments are equal are chosen canonically: closest to the input axes.

#include <gtest/gtest.h>

#include "polydem/geometry/factories.hpp"
#include "polydem/geometry/hull.hpp"
#include "polydem/geometry/shape_template.hpp"

using namespace polydem;
using namespace polydem::geometry;

namespace {

void expect_identity(const Mat3 &r) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(r(i, j), i == j ? 1.0 : 0.0, 1e-12) << i << "," << j;
}

TEST(CanonicalFrame, CubeAndRegularSolidsKeepTheirInputAxes) {
  expect_identity(make_template("cube", box_core(1, 1, 1), 0.1).to_input.rotation);
  expect_identity(make_template("octa", octahedron_core(1), 0.1).to_input.rotation);
  expect_identity(make_template("sphere", point_core(), 0.5).to_input.rotation);
}

TEST(CanonicalFrame, BoxWithDistinctMomentsIsAxisAligned) {
  expect_identity(make_template("box", box_core(1, 0.7, 0.5), 0.05).to_input.rotation);
  // Input c < b < a along z, y, x reversed: moments order the axes, signs stay canonical.
  const Mat3 r = make_template("box", box_core(0.5, 0.7, 1), 0.05).to_input.rotation;
  EXPECT_NEAR(std::abs(r(2, 0)), 1.0, 1e-12); // smallest moment about the long (z) axis
  EXPECT_NEAR(std::abs(r(0, 2)), 1.0, 1e-12);
}

TEST(CanonicalFrame, SquarePrismKeepsItsSquareAxes) {
  // Square cross-section (x = y): the two equal moments' axes are taken along input x and y.
  const Mat3 r = make_template("prism", box_core(1, 1, 2), 0.05).to_input.rotation;
  EXPECT_NEAR(std::abs(r(2, 0)), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(r(0, 1)) + std::abs(r(1, 1)) + std::abs(r(2, 1)), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(r(0, 2)) + std::abs(r(1, 2)) + std::abs(r(2, 2)), 1.0, 1e-12);
}

} // namespace
