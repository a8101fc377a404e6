#include "polydem/scenario/gradation.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "polydem/core/error.hpp"
#include "polydem/core/keyed_random.hpp"

namespace polydem::scenario {

void validate(const Gradation &g) {
  const size_t n = g.sieve.size();
  POLYDEM_VERIFY(n >= 2 && g.passing.size() == n,
                 fmt::format("gradation: expected at least 2 sieves with one passing fraction each, got {} sieves "
                             "and {} fractions",
                             n, g.passing.size()));
  for (size_t k = 0; k < n; ++k) {
    POLYDEM_VERIFY(g.sieve[k] > 0 && std::isfinite(g.sieve[k]),
                   fmt::format("gradation: sieve {} is {} m; sizes must be > 0", k, g.sieve[k]));
    POLYDEM_VERIFY(k == 0 || g.sieve[k] > g.sieve[k - 1],
                   fmt::format("gradation: sieve sizes must increase; sieve {} ({} m) is not above {} m", k, g.sieve[k],
                               g.sieve[k - 1]));
    POLYDEM_VERIFY(g.passing[k] >= 0 && g.passing[k] <= 1 && (k == 0 || g.passing[k] >= g.passing[k - 1]),
                   fmt::format("gradation: passing fractions must rise within [0, 1]; at sieve {} ({} m) got {}", k,
                               g.sieve[k], g.passing[k]));
  }
  POLYDEM_VERIFY(g.passing.front() == 0 && g.passing.back() == 1,
                 fmt::format("gradation: the first sieve must pass 0 and the last 1 (all of the sample), got {} and {}",
                             g.passing.front(), g.passing.back()));
}

Real passing_at(const Gradation &g, Real d) {
  if (d <= g.sieve.front()) return 0;
  if (d >= g.sieve.back()) return 1;
  const size_t k = static_cast<size_t>(std::upper_bound(g.sieve.begin(), g.sieve.end(), d) - g.sieve.begin());
  const Real a = std::log(g.sieve[k - 1]), b = std::log(g.sieve[k]);
  return g.passing[k - 1] + (g.passing[k] - g.passing[k - 1]) * (std::log(d) - a) / (b - a);
}

std::vector<Real> sample_sizes(const Gradation &g, int n, std::uint64_t seed) {
  validate(g);
  POLYDEM_VERIFY(n >= 0, fmt::format("gradation: particle count must be >= 0, got {}", n));
  // The number cumulative on a log grid: dN = dP / d³ (trapezoids in P).
  constexpr int kGrid = 4096;
  const Real lo = std::log(g.sieve.front()), hi = std::log(g.sieve.back());
  std::vector<Real> d(kGrid + 1), cum(kGrid + 1, 0);
  for (int k = 0; k <= kGrid; ++k) d[k] = std::exp(lo + (hi - lo) * k / kGrid);
  for (int k = 1; k <= kGrid; ++k) {
    const Real dp = passing_at(g, d[k]) - passing_at(g, d[k - 1]);
    const Real mid = std::sqrt(d[k] * d[k - 1]);
    cum[k] = cum[k - 1] + dp / (mid * mid * mid);
  }
  std::vector<Real> sizes(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Real u = keyed_uniforms(seed, i, Purpose::Size)[0] * cum.back();
    const int k = std::clamp(static_cast<int>(std::upper_bound(cum.begin(), cum.end(), u) - cum.begin()), 1, kGrid);
    const Real f = cum[k] > cum[k - 1] ? (u - cum[k - 1]) / (cum[k] - cum[k - 1]) : 0;
    sizes[i] = std::exp(std::log(d[k - 1]) + f * (std::log(d[k]) - std::log(d[k - 1])));
  }
  return sizes;
}

std::vector<Real> achieved_passing(const Gradation &g, std::span<const Real> sizes, std::span<const Real> masses) {
  POLYDEM_VERIFY(sizes.size() == masses.size(), "achieved_passing: sizes and masses differ in length");
  Real total = 0;
  for (const Real m : masses) total += m;
  std::vector<Real> out;
  for (const Real s : g.sieve) {
    Real finer = 0;
    for (size_t i = 0; i < sizes.size(); ++i) finer += sizes[i] < s ? masses[i] : 0;
    out.push_back(total > 0 ? finer / total : 0);
  }
  return out;
}

} // namespace polydem::scenario
