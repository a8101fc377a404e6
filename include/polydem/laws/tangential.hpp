#pragma once
// Tangential contact law, per feature contact: an incremental force with Mindlin's
// force-dependent stiffness and a Coulomb limit. SI units.
//   K_t = 2 [3 G² (1 − ν) |F_n| R_c]^{1/3} / (2 − ν)                              [N/m]
//   F_t ← R(F_t) − K_t Δt v_t,   then |F_t| ≤ μ |F_n|   (optionally with a dashpot, below)
// R(F_t) turns the stored force into the current tangent plane (⊥ n) keeping its magnitude; v_t
// is the tangential relative velocity at the contact point. The *force* is updated, never a
// stored displacement times a changing K_t (DESIGN.md §1). For like spheres K_t / (dF_n/dδ) =
// 2(1 − ν)/(2 − ν), Mindlin's ratio.

#include <cmath>

#include "polydem/core/vec3.hpp"

namespace polydem::laws {

/// K_t = 8 G* (3 |F_n| R_c / (8 E*))^{1/3}  [N/m], with the pair's effective moduli (material.hpp).
POLYDEM_HD inline Real mindlin_stiffness_effective(Real g_star, Real e_star, Real normal_force, Real contact_radius) {
  const Real fn = normal_force < 0 ? -normal_force : normal_force;
  return Real(8) * g_star * std::cbrt(Real(3) * fn * contact_radius / (Real(8) * e_star));
}

/// K_t for like materials  [N/m]
POLYDEM_HD inline Real mindlin_stiffness(Real shear_modulus, Real poisson, Real normal_force, Real contact_radius) {
  const Real fn = normal_force < 0 ? -normal_force : normal_force;
  return Real(2) * std::cbrt(Real(3) * shear_modulus * shear_modulus * (Real(1) - poisson) * fn * contact_radius) /
         (Real(2) - poisson);
}

struct TangentialUpdate {
  Vec3 force;   ///< the new tangential force on body A (N), ⊥ n: spring plus dashpot, capped
  Vec3 stored;  ///< the spring force to keep for the next step (N): the capped force when sliding
  bool sliding; ///< the Coulomb limit was reached
};

/// One step of the incremental tangential force; n the unit contact normal (either sign), v_t the
/// slip velocity of A on B. An optional dashpot c_t (N·s/m) acts with the spring while sticking:
///   F = R(F_s) − K_t Δt v_t − c_t v_t,  capped at μ|F_n| (then the spring keeps the capped F).
POLYDEM_HD inline TangentialUpdate update_tangential(const Vec3 &force, const Vec3 &n, const Vec3 &v_t, Real k_t,
                                                     Real dt, Real mu, Real normal_force, Real damping = 0) {
  // Into the new tangent plane, magnitude kept (the contact frame rotated with the bodies).
  const Real magnitude = norm(force);
  Vec3 f = force - dot(force, n) * n;
  const Real projected = norm(f);
  f = projected > 0 ? (magnitude / projected) * f : Vec3{0, 0, 0};
  const Vec3 slip = v_t - dot(v_t, n) * n;
  f -= (k_t * dt) * slip;
  const Vec3 total = f - damping * slip;
  const Real limit = mu * (normal_force < 0 ? -normal_force : normal_force), now = norm(total);
  if (now > limit) {
    const Vec3 capped = (limit / now) * total;
    return {capped, capped, true};
  }
  return {total, f, false};
}

} // namespace polydem::laws
