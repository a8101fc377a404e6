#pragma once
// Quat: unit quaternion (w, x, y, z) for orientations; rotate() maps body frame -> world frame.

#include "polydem/core/vec3.hpp"

namespace polydem {

struct Quat {
  Real w, x, y, z;
  POLYDEM_HD static constexpr Quat identity() { return {1, 0, 0, 0}; }
};

POLYDEM_HD POLYDEM_INLINE constexpr Quat operator*(const Quat &a, const Quat &b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
POLYDEM_HD POLYDEM_INLINE constexpr Quat conj(const Quat &q) { return {q.w, -q.x, -q.y, -q.z}; }
POLYDEM_HD inline Quat normalized(const Quat &q) {
  const Real n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}
/// Rotation by `angle` (rad) about the unit vector `axis`.
POLYDEM_HD inline Quat quat_from_axis_angle(const Vec3 &axis, Real angle) {
  const Real s = std::sin(Real(0.5) * angle);
  return {std::cos(Real(0.5) * angle), s * axis.x, s * axis.y, s * axis.z};
}
/// q v q*: body frame -> world frame.
POLYDEM_HD POLYDEM_INLINE constexpr Vec3 rotate(const Quat &q, const Vec3 &v) {
  const Vec3 u{q.x, q.y, q.z};
  const Vec3 t = Real(2) * cross(u, v);
  return v + q.w * t + cross(u, t);
}
/// q* v q: world frame -> body frame.
POLYDEM_HD POLYDEM_INLINE constexpr Vec3 rotate_inv(const Quat &q, const Vec3 &v) { return rotate(conj(q), v); }

} // namespace polydem
