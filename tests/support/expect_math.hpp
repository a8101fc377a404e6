#pragma once
// Comparisons of small matrices and vectors in tests.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "polydem/core/mat3.hpp"

namespace polydem::test {

inline Real max_abs(const Mat3 &m) {
  Real s = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s = std::max(s, std::abs(m(i, j)));
  return s;
}

inline void expect_mat_near(const Mat3 &got, const Mat3 &want, Real tol) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(got(i, j), want(i, j), tol) << "(" << i << ", " << j << ")";
}

inline void expect_vec_near(const Vec3 &got, const Vec3 &want, Real tol) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(got.z, want.z, tol);
}

} // namespace polydem::test
