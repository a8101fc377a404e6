#include "polydem/laws/material.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "polydem/core/error.hpp"
#include "polydem/laws/damping.hpp"

namespace polydem::laws {

void validate(const Material &m) {
  const auto check = [&](bool ok, const char *key, Real value, const char *expected) {
    POLYDEM_VERIFY(ok, fmt::format("material '{}': {} = {} is invalid, expected {}", m.name, key, value, expected));
  };
  check(std::isfinite(m.density) && m.density > 0, "density", m.density, "> 0 (kg/m^3)");
  check(std::isfinite(m.shear_modulus) && m.shear_modulus > 0, "G", m.shear_modulus, "> 0 (Pa)");
  check(m.poisson > -1 && m.poisson < 0.5, "nu", m.poisson, "in (-1, 0.5)");
  check(std::isfinite(m.friction) && m.friction >= 0, "mu", m.friction, ">= 0");
  check(m.restitution > 0 && m.restitution <= 1, "e", m.restitution, "in (0, 1]");
}

PairLaw mix(const Material &a, const Material &b) {
  validate(a);
  validate(b);
  const auto young = [](const Material &m) { return 2 * m.shear_modulus * (1 + m.poisson); };
  PairLaw p;
  p.e_star = 1 / ((1 - a.poisson * a.poisson) / young(a) + (1 - b.poisson * b.poisson) / young(b));
  p.g_star = 1 / ((2 - a.poisson) / a.shear_modulus + (2 - b.poisson) / b.shear_modulus);
  p.k_hertz = 2 * std::sqrt(Real(2)) / 3 * p.e_star;
  p.friction = std::min(a.friction, b.friction);
  p.restitution = std::sqrt(a.restitution * b.restitution);
  p.beta = restitution_damping(p.restitution);
  return p;
}

} // namespace polydem::laws
