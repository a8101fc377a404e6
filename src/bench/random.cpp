#include "polydem/bench/random.hpp"

#include <cmath>
#include <numbers>

namespace polydem::bench {

Real uniform(Rng &rng, Real lo, Real hi) { return std::uniform_real_distribution<Real>(lo, hi)(rng); }

Vec3 random_unit(Rng &rng) {
  const Real z = uniform(rng, -1, 1), phi = uniform(rng, 0, 2 * std::numbers::pi);
  const Real s = std::sqrt(1 - z * z);
  return {s * std::cos(phi), s * std::sin(phi), z};
}

Quat random_rotation(Rng &rng) {
  const Real u1 = uniform(rng, 0, 1), u2 = uniform(rng, 0, 2 * std::numbers::pi),
             u3 = uniform(rng, 0, 2 * std::numbers::pi);
  const Real a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return {a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3)};
}

Vec3 random_in_ball(Rng &rng, Real radius) { return (radius * std::cbrt(uniform(rng, 0, 1))) * random_unit(rng); }

} // namespace polydem::bench
