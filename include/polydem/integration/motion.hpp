#pragma once
// How a body moves, kept in the low bits of ParticleStore::flags, and the per-body kernels of
// the velocity-Verlet step for each kind (translation.hpp, rotation.hpp):
//   free      integrated from force and torque;
//   fixed     never moves (v = ω = 0), however large the force on it;
//   velocity  prescribed: x ← x + h v, q ← rot(ω h) q with constant v and ω;
//   axis      translates along the unit axis a only (v and the force projected on a), no rotation.
// The force on non-free bodies is still assembled: it is what a prescribed body measures.

#include <cstdint>

#include "polydem/integration/rotation.hpp"
#include "polydem/integration/translation.hpp"

namespace polydem::integration {

enum class Motion : std::uint32_t { Free = 0, Fixed = 1, Velocity = 2, Axis = 3 };
inline constexpr std::uint32_t kMotionMask = 3;

POLYDEM_HD inline Motion motion_of(std::uint32_t flags) { return static_cast<Motion>(flags & kMotionMask); }
POLYDEM_HD inline std::uint32_t with_motion(std::uint32_t flags, Motion m) {
  return (flags & ~kMotionMask) | static_cast<std::uint32_t>(m);
}

/// One body's state for the step kernels.
struct BodyState {
  Vec3 &x, &v, &omega;
  Quat &q;
};

/// First half of the step for a body of mass m and principal moments I under force F and torque τ
/// (world frame); `axis` is used by Motion::Axis only.
POLYDEM_HD inline void step_first_half(Motion motion, BodyState b, const Vec3 &force, const Vec3 &torque, Real mass,
                                       const Vec3 &inertia, const Vec3 &axis, Real h) {
  switch (motion) {
  case Motion::Free: {
    translate_first_half(b.x, b.v, force, mass, h);
    RotorState r{b.q, {inertia.x, inertia.y, inertia.z}};
    const Vec3 w_body = rotate_inv(b.q, b.omega);
    r.pi = {inertia.x * w_body.x, inertia.y * w_body.y, inertia.z * w_body.z};
    torque_half_kick(r, torque, h);
    free_rotor_step(r, inertia, h);
    b.q = r.q;
    b.omega = angular_velocity_world(r, inertia);
    return;
  }
  case Motion::Fixed:
    return;
  case Motion::Velocity: {
    b.x += h * b.v;
    const Real w = norm(b.omega);
    if (w > 0) b.q = normalized(quat_from_axis_angle(b.omega / w, w * h) * b.q);
    return;
  }
  case Motion::Axis:
    translate_first_half(b.x, b.v, dot(force, axis) * axis, mass, h);
    return;
  }
}

/// Second half: the velocities' half kick with the new force and torque.
POLYDEM_HD inline void step_second_half(Motion motion, BodyState b, const Vec3 &force, const Vec3 &torque, Real mass,
                                        const Vec3 &inertia, const Vec3 &axis, Real h) {
  if (motion == Motion::Axis) translate_second_half(b.v, dot(force, axis) * axis, mass, h);
  if (motion != Motion::Free) return;
  translate_second_half(b.v, force, mass, h);
  RotorState r{b.q, {0, 0, 0}};
  const Vec3 w_body = rotate_inv(b.q, b.omega);
  r.pi = {inertia.x * w_body.x, inertia.y * w_body.y, inertia.z * w_body.z};
  torque_half_kick(r, torque, h);
  b.omega = angular_velocity_world(r, inertia);
}

} // namespace polydem::integration
