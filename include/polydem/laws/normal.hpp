#pragma once
// Normal contact law (Hertz), per feature contact. SI units.
//   F_n = k_H √R_c δ^{3/2},   k_H = 2√2 G / (3 (1 − ν))            [N]
// G shear modulus (Pa), ν Poisson's ratio, δ overlap (m), R_c the contact's radius (m). For two
// equal spheres of radius R, R_c = R reproduces the classical Hertz law F = (4/3) E* √R* δ^{3/2}
// (E* = G/(1 − ν), R* = R/2). Which R_c each feature contact type uses is the force assembly's
// choice (docs/theory.md). Kernels: pure, host/device.

#include <cmath>

#include "polydem/core/config.hpp"

namespace polydem::laws {

/// k_H = 2√2 G / (3 (1 − ν))  [Pa]
POLYDEM_HD inline Real hertz_modulus(Real shear_modulus, Real poisson) {
  return Real(2) * std::sqrt(Real(2)) * shear_modulus / (Real(3) * (Real(1) - poisson));
}

/// F_n = k_H √R_c δ^{3/2} for δ > 0, else 0  [N]
POLYDEM_HD inline Real hertz_force(Real k_hertz, Real contact_radius, Real overlap) {
  return overlap > 0 ? k_hertz * std::sqrt(contact_radius) * overlap * std::sqrt(overlap) : Real(0);
}

/// dF_n/dδ = (3/2) k_H √(R_c δ)  [N/m]: the normal contact stiffness at overlap δ.
POLYDEM_HD inline Real hertz_stiffness(Real k_hertz, Real contact_radius, Real overlap) {
  return overlap > 0 ? Real(1.5) * k_hertz * std::sqrt(contact_radius * overlap) : Real(0);
}

} // namespace polydem::laws
