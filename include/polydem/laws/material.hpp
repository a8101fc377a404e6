#pragma once
// Materials and the laws' parameters of a pair of them. Unlike materials mix as in Hertz–Mindlin
// theory (Johnson, Contact Mechanics §4, §7):
//   1/E* = (1 − ν₁²)/E₁ + (1 − ν₂²)/E₂,   1/G* = (2 − ν₁)/G₁ + (2 − ν₂)/G₂,   E = 2G(1 + ν)
// so that k_H = (2√2/3) E* (normal.hpp: for like materials E* = G/(1 − ν)) and
// K_t = 8 G* (3 |F_n| R_c / (8 E*))^{1/3} (tangential.hpp: for like materials this is
// 2 [3 G² (1 − ν) |F_n| R_c]^{1/3} / (2 − ν)). Friction: the smaller μ; restitution: √(e₁ e₂)
// (a deck may set a pair's values explicitly instead).

#include <string>

#include "polydem/core/config.hpp"

namespace polydem::laws {

struct Material {
  std::string name;
  Real density = 0;       ///< kg/m³
  Real shear_modulus = 0; ///< G, Pa
  Real poisson = 0;       ///< ν, in (−1, 0.5)
  Real friction = 0;      ///< μ ≥ 0
  Real restitution = 1;   ///< e in (0, 1]
};

/// Throws polydem::Error naming the material and the first invalid value.
void validate(const Material &m);

struct PairLaw {
  Real e_star = 0;  ///< effective Young's modulus E* (Pa)
  Real g_star = 0;  ///< effective shear modulus G* (Pa)
  Real k_hertz = 0; ///< (2√2/3) E* (Pa): F_n = k_H √R_c δ^{3/2}
  Real friction = 0;
  Real restitution = 1;
  Real beta = 0; ///< restitution damping (damping.hpp)
};

PairLaw mix(const Material &a, const Material &b);

} // namespace polydem::laws
