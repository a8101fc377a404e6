#pragma once
// Particle sizes that follow a sieve gradation (ballast: EN 13450, TB/T 2140; issue 4). A
// gradation is a table of sieve sizes s_k (m, increasing) and the mass fraction passing each,
// P_k (increasing, from 0 at the first sieve to 1 at the last). Between sieves P is linear in
// log s (the semi-log plot of a grading curve). A particle's size d is the size the sieve sees.
//
// Sampling N sizes: for bodies of one shape scaled by d, mass ∝ d³, so the number density of d is
//   n(d) ∝ (dP/dd) / d³,
// drawn by inverting its cumulative on a fine log grid, with one keyed Philox draw per particle
// (seed, index): reproducible and independent of N's other draws.

#include <cstdint>
#include <span>
#include <vector>

#include "polydem/core/config.hpp"

namespace polydem::scenario {

struct Gradation {
  std::vector<Real> sieve;   ///< sieve sizes (m), strictly increasing
  std::vector<Real> passing; ///< mass fraction passing each sieve, non-decreasing, 0 first and 1 last
};

/// Throws polydem::Error naming the first violation.
void validate(const Gradation &g);

/// P(d): the mass fraction of a graded sample finer than d (0 below the first sieve, 1 above the last).
Real passing_at(const Gradation &g, Real d);

/// n sizes (m) whose mass distribution follows g (sizes of one shape; mass ∝ d³).
std::vector<Real> sample_sizes(const Gradation &g, int n, std::uint64_t seed);

/// The achieved gradation: for each sieve of g, the mass fraction of the particles with size
/// below it.
std::vector<Real> achieved_passing(const Gradation &g, std::span<const Real> sizes, std::span<const Real> masses);

} // namespace polydem::scenario
