#pragma once
// RigidTransform: x -> R x + t, R a proper rotation (row-major Mat3).

#include "polydem/core/mat3.hpp"

namespace polydem::geometry {

struct RigidTransform {
  Mat3 rotation = Mat3::identity();
  Vec3 translation{0, 0, 0};

  Vec3 apply(const Vec3 &x) const { return rotation * x + translation; }
  Vec3 apply_direction(const Vec3 &d) const { return rotation * d; }
  RigidTransform inverse() const {
    const Mat3 rt = transpose(rotation);
    return {rt, -(rt * translation)};
  }
};

} // namespace polydem::geometry
