#pragma once
// Critical time steps of an explicit DEM run (s).
//   Rayleigh:  Δt_R = π R √(ρ/G) / (0.1631 ν + 0.8766)       (R the smallest particle radius)
//   Hertz:     the period of small oscillations about an overlap δ: 2π √(m / k(δ)),
//              k(δ) = dF_n/dδ = (3/2) k_H √(R_c δ); a stable explicit step is a fraction of it.
// The Rayleigh step is the common DEM bound (time for a Rayleigh wave to cross a particle).

#include <cmath>
#include <numbers>

#include "polydem/core/config.hpp"

namespace polydem::laws {

POLYDEM_HD inline Real rayleigh_time_step(Real radius, Real density, Real shear_modulus, Real poisson) {
  return std::numbers::pi_v<Real> * radius * std::sqrt(density / shear_modulus) /
         (Real(0.1631) * poisson + Real(0.8766));
}

/// 2π √(m / k) with k the Hertz contact stiffness at overlap δ (the oscillation period, s).
POLYDEM_HD inline Real hertz_oscillation_period(Real mass, Real k_hertz, Real contact_radius, Real overlap) {
  const Real k = Real(1.5) * k_hertz * std::sqrt(contact_radius * overlap);
  return Real(2) * std::numbers::pi_v<Real> * std::sqrt(mass / k);
}

} // namespace polydem::laws
