#pragma once
// Translation by velocity Verlet (central difference), split around the force computation:
//   first half:  v ← v + (h/2) F/m,  x ← x + h v
//   second half: v ← v + (h/2) F/m   (F at the new positions)
// Second order, time-reversible; exact for a constant force. Kernels: pure, host/device.

#include "polydem/core/vec3.hpp"

namespace polydem::integration {

POLYDEM_HD inline void translate_first_half(Vec3 &x, Vec3 &v, const Vec3 &force, Real mass, Real h) {
  v += (Real(0.5) * h / mass) * force;
  x += h * v;
}

POLYDEM_HD inline void translate_second_half(Vec3 &v, const Vec3 &force, Real mass, Real h) {
  v += (Real(0.5) * h / mass) * force;
}

} // namespace polydem::integration
