#pragma once
// Normal damping with a coefficient of restitution e that holds for Hertzian impacts at every
// impact speed. The damped normal force, never pulling:
//   F = max(0, K δ^{3/2} + β √(m K) δ^{1/4} δ̇),   K = k_H √R_c                       [N]
// m the pair's effective mass (kg), δ̇ the overlap rate (m/s, > 0 approaching). With
// δ = δ* x, t = (δ*/v₀) s and δ* = (m v₀²/K)^{2/5} the impact becomes x'' = −max(0, x^{3/2} +
// β x^{1/4} x'), x(0) = 0, x'(0) = 1: free of v₀, m and K, so e depends on β alone. β(e) is
// found once per material pair by integrating that equation (restitution_damping()).

#include <cmath>

#include "polydem/core/config.hpp"

namespace polydem::laws {

/// The restitution of the dimensionless impact with damping β ≥ 0 (RK4, to ~3e-7).
Real impact_restitution(Real beta);

/// β such that impact_restitution(β) = e, for e in (0, 1]; throws polydem::Error otherwise.
/// ~0.1 s of work; the last (e, β) is kept per thread, so asking again for the same e is free.
Real restitution_damping(Real restitution);

/// The damped Hertz normal force  [N]  (0 when it would pull or without overlap).
POLYDEM_HD inline Real damped_hertz_force(Real k_hertz, Real contact_radius, Real beta, Real mass, Real overlap,
                                          Real overlap_rate) {
  if (!(overlap > 0)) return 0;
  const Real k = k_hertz * std::sqrt(contact_radius);
  const Real f =
      k * overlap * std::sqrt(overlap) + beta * std::sqrt(mass * k) * std::sqrt(std::sqrt(overlap)) * overlap_rate;
  return f > 0 ? f : Real(0);
}

} // namespace polydem::laws
