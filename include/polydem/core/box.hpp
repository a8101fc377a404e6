#pragma once
// Box: the simulation domain [lo, hi) per axis; periodic axes wrap with period L = hi − lo.

#include <array>
#include <cstdint>

#include "polydem/core/vec3.hpp"

namespace polydem {

struct Box {
  Vec3 lo{0, 0, 0}, hi{1, 1, 1};
  std::array<bool, 3> periodic{false, false, false};

  POLYDEM_HD Vec3 length() const { return hi - lo; }
  /// k·L on the periodic axes (0 elsewhere): the shift of periodic image k.
  POLYDEM_HD Vec3 shift(const std::array<std::int8_t, 3> &k) const {
    const Vec3 l = length();
    return {periodic[0] ? k[0] * l.x : Real(0), periodic[1] ? k[1] * l.y : Real(0), periodic[2] ? k[2] * l.z : Real(0)};
  }
};

} // namespace polydem
