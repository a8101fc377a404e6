#pragma once
// Vec3: a POD 3-vector usable on host and device. No constructors beyond aggregates, so
// arrays of Vec3 can be memcpy'd to a GPU and packed into MPI/HDF5 buffers as 3 Reals.

#include <cmath>

#include "polydem/core/config.hpp"

namespace polydem {

struct Vec3 {
  Real x, y, z;

  POLYDEM_HD constexpr Real operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  POLYDEM_HD constexpr Vec3 &operator+=(const Vec3 &o) {
    x += o.x;
    y += o.y;
    z += o.z;
    return *this;
  }
  POLYDEM_HD constexpr Vec3 &operator-=(const Vec3 &o) {
    x -= o.x;
    y -= o.y;
    z -= o.z;
    return *this;
  }
  POLYDEM_HD constexpr Vec3 &operator*=(Real s) {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
};

POLYDEM_HD constexpr Vec3 operator+(const Vec3 &a, const Vec3 &b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
POLYDEM_HD constexpr Vec3 operator-(const Vec3 &a, const Vec3 &b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
POLYDEM_HD constexpr Vec3 operator-(const Vec3 &a) { return {-a.x, -a.y, -a.z}; }
POLYDEM_HD constexpr Vec3 operator*(Real s, const Vec3 &a) { return {s * a.x, s * a.y, s * a.z}; }
POLYDEM_HD constexpr Vec3 operator*(const Vec3 &a, Real s) { return {s * a.x, s * a.y, s * a.z}; }
POLYDEM_HD constexpr Vec3 operator/(const Vec3 &a, Real s) { return {a.x / s, a.y / s, a.z / s}; }
POLYDEM_HD constexpr bool operator==(const Vec3 &a, const Vec3 &b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

POLYDEM_HD constexpr Real dot(const Vec3 &a, const Vec3 &b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
POLYDEM_HD constexpr Vec3 cross(const Vec3 &a, const Vec3 &b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
POLYDEM_HD constexpr Real norm2(const Vec3 &a) { return dot(a, a); }
POLYDEM_HD inline Real norm(const Vec3 &a) { return std::sqrt(dot(a, a)); }
/// a / |a|; the zero vector stays zero.
POLYDEM_HD inline Vec3 normalized(const Vec3 &a) {
  const Real n = norm(a);
  return n > Real(0) ? a / n : a;
}

} // namespace polydem
