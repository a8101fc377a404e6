#pragma once
// Reproducible random vectors, rotations and scalars for benchmarks and property tests
// (std::mt19937_64, seeded by the caller). Not for the simulation: its randomness is keyed
// Random123 Philox (DESIGN.md §4).

#include <random>

#include "polydem/core/quat.hpp"

namespace polydem::bench {

using Rng = std::mt19937_64;

/// Uniform on [lo, hi).
Real uniform(Rng &rng, Real lo, Real hi);
/// Uniform on the unit sphere.
Vec3 random_unit(Rng &rng);
/// Uniform random rotation (Shoemake).
Quat random_rotation(Rng &rng);
/// Uniform in the ball of the given radius.
Vec3 random_in_ball(Rng &rng, Real radius);

} // namespace polydem::bench
