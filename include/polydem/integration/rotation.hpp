#pragma once
// Rigid-body rotation with quaternions and the principal inertia: the symplectic free-rotor
// splitting of Dullweber, Leimkuhler & McLachlan (1997). State: orientation q (body -> world)
// and the angular momentum π in the body (principal) frame; moments I = (I₁, I₂, I₃) (kg·m²).
// The free rotor's kinetic energy T = Σ π_i²/(2 I_i) splits into three exactly solvable flows,
// each a rotation of the body about its own axis i by θ = h π_i / I_i:
//   q ← q · rot_i(θ),   π ← rot_i(−θ) π          (world angular momentum R(q) π unchanged)
// composed symmetrically, 1(h/2) 2(h/2) 3(h) 2(h/2) 1(h/2): second order, time-reversible,
// symplectic. A torque enters as half kicks around it: π ← π + (h/2) τ_body (DESIGN.md §1).
// Kernels: pure, host/device, no allocation.

#include "polydem/core/mat3.hpp"

namespace polydem::integration {

struct RotorState {
  Quat q;  ///< orientation, body -> world (unit)
  Vec3 pi; ///< angular momentum in the body frame (kg·m²/s)
};

/// cos x and sin x; below |x| = 1e-2 (a DEM step turns a body by ~1e-4 rad) by their Taylor series
/// to x⁸ and x⁹, whose remainders (< 1e-22) lie far below round-off, else by the library.
POLYDEM_HD inline void cos_sin(Real x, Real &c, Real &s) {
  if (x < Real(1e-2) && x > Real(-1e-2)) {
    const Real x2 = x * x;
    // Horner in x² with the coefficients 1/n! as constants: products, no divisions (~35 per
    // rotor step were ~a third of the integration's time).
    c = 1 + x2 * (Real(-1) / 2 + x2 * (Real(1) / 24 + x2 * (Real(-1) / 720 + x2 * (Real(1) / 40320))));
    s = x * (1 + x2 * (Real(-1) / 6 + x2 * (Real(1) / 120 + x2 * (Real(-1) / 5040 + x2 * (Real(1) / 362880)))));
    return;
  }
  c = std::cos(x);
  s = std::sin(x);
}

/// Rotation of the body about its own principal axis `Axis` (0, 1, 2) by `angle` (rad). The axis
/// is a template argument: the rotor's five sub-rotations compile to straight-line code.
template <int Axis> POLYDEM_HD inline void rotate_about_body_axis(RotorState &s, Real angle) {
  static_assert(Axis >= 0 && Axis < 3);
  Real c, sn;
  cos_sin(Real(0.5) * angle, c, sn);
  // q ← q · (c + sn e_Axis): the quaternion product without its terms in zero (the same values).
  const Quat q = s.q;
  if constexpr (Axis == 0)
    s.q = {q.w * c - q.x * sn, q.w * sn + q.x * c, q.y * c + q.z * sn, q.z * c - q.y * sn};
  else if constexpr (Axis == 1)
    s.q = {q.w * c - q.y * sn, q.x * c - q.z * sn, q.w * sn + q.y * c, q.x * sn + q.z * c};
  else
    s.q = {q.w * c - q.z * sn, q.x * c + q.y * sn, q.y * c - q.x * sn, q.w * sn + q.z * c};
  // π ← rot_axis(−angle) π: components in the rotated body frame (double-angle forms of c, sn).
  const Real ca = c * c - sn * sn, sa = 2 * sn * c;
  Real p[3] = {s.pi.x, s.pi.y, s.pi.z};
  constexpr int i = (Axis + 1) % 3, j = (Axis + 2) % 3;
  const Real pi_i = p[i], pi_j = p[j];
  p[i] = ca * pi_i + sa * pi_j;
  p[j] = -sa * pi_i + ca * pi_j;
  s.pi = {p[0], p[1], p[2]};
}

/// One free-rotor step of length h (no torque); renormalises q.
POLYDEM_HD inline void free_rotor_step(RotorState &s, const Vec3 &inertia, Real h) {
  rotate_about_body_axis<0>(s, Real(0.5) * h * s.pi.x / inertia.x);
  rotate_about_body_axis<1>(s, Real(0.5) * h * s.pi.y / inertia.y);
  rotate_about_body_axis<2>(s, h * s.pi.z / inertia.z);
  rotate_about_body_axis<1>(s, Real(0.5) * h * s.pi.y / inertia.y);
  rotate_about_body_axis<0>(s, Real(0.5) * h * s.pi.x / inertia.x);
  s.q = normalized(s.q);
}

/// Half kick by a world-frame torque τ (N·m): π ← π + (h/2) R(q)ᵀ τ.
POLYDEM_HD inline void torque_half_kick(RotorState &s, const Vec3 &torque_world, Real h) {
  s.pi += (Real(0.5) * h) * rotate_inv(s.q, torque_world);
}

/// ω in the world frame (rad/s): R(q) (π_i / I_i).
POLYDEM_HD inline Vec3 angular_velocity_world(const RotorState &s, const Vec3 &inertia) {
  return rotate(s.q, {s.pi.x / inertia.x, s.pi.y / inertia.y, s.pi.z / inertia.z});
}

/// Rotational kinetic energy Σ π_i² / (2 I_i) (J).
POLYDEM_HD inline Real rotational_energy(const RotorState &s, const Vec3 &inertia) {
  return Real(0.5) * (s.pi.x * s.pi.x / inertia.x + s.pi.y * s.pi.y / inertia.y + s.pi.z * s.pi.z / inertia.z);
}

} // namespace polydem::integration
