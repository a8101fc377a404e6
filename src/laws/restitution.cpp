// The dimensionless Hertzian impact with restitution damping (include/polydem/laws/damping.hpp):
//   x'' = −max(0, x^{3/2} + β x^{1/4} x'),  x(0) = 0, x'(0) = 1;
// the restitution is −x' when the bodies separate (x back to 0). Once the force has dropped to
// zero during restitution it stays zero (x' < 0 makes the damping term more negative while
// x^{3/2} shrinks), so the exit speed is x' at that moment.

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "polydem/core/error.hpp"
#include "polydem/laws/damping.hpp"

namespace polydem::laws {

namespace {

struct State {
  Real x, v;
};

Real force(Real beta, const State &s) {
  if (s.x <= 0) return 0;
  return std::max(Real(0), s.x * std::sqrt(s.x) + beta * std::sqrt(std::sqrt(s.x)) * s.v);
}

State rk4(Real beta, const State &s, Real h) {
  const auto acc = [&](const State &q) { return -force(beta, q); };
  const State k1{s.v, acc(s)};
  const State s2{s.x + 0.5 * h * k1.x, s.v + 0.5 * h * k1.v};
  const State k2{s2.v, acc(s2)};
  const State s3{s.x + 0.5 * h * k2.x, s.v + 0.5 * h * k2.v};
  const State k3{s3.v, acc(s3)};
  const State s4{s.x + h * k3.x, s.v + h * k3.v};
  const State k4{s4.v, acc(s4)};
  return {s.x + h / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x), s.v + h / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v)};
}

/// Exit speed with step h: integrate until the force vanishes while receding, or x returns to 0.
Real exit_speed(Real beta, Real h) {
  State s{0, 1};
  for (long step = 0; step < 100000000L; ++step) {
    const State next = rk4(beta, s, h);
    if (next.x <= 0) return -next.v; // contact over (the free flight below x = 0 keeps v)
    if (next.v < 0 && force(beta, next) == 0) return -next.v;
    if (next.v >= 0 && next.v < 1e-12 && force(beta, next) == 0) return 0; // fully damped, at rest
    s = next;
  }
  return 0;
}

} // namespace

Real impact_restitution(Real beta) {
  POLYDEM_VERIFY(beta >= 0 && std::isfinite(beta), fmt::format("impact_restitution: beta must be >= 0, got {}", beta));
  // The contact lasts ~3.2 time units: 32 000 RK4 steps. The x^{1/4} start and the kink where the
  // force clamps limit the accuracy: h = 1e-4 and 1e-5 differ by ≤ 3e-7 in e (β from 0 to 3).
  return exit_speed(beta, 1e-4);
}

Real restitution_damping(Real restitution) {
  POLYDEM_VERIFY(restitution > 0 && restitution <= 1,
                 fmt::format("coefficient of restitution e must be in (0, 1], got {}", restitution));
  if (restitution == 1) return 0;
  // ~0.1 s of RK4 impacts per call, and a World asks once per material pair, mostly with the same
  // e: the last answer is kept (per thread; the result depends on e alone).
  thread_local Real last_e = -1, last_beta = 0;
  if (restitution == last_e) return last_beta;
  Real lo = 0, hi = 1;
  while (impact_restitution(hi) > restitution) {
    lo = hi;
    hi *= 2;
    POLYDEM_VERIFY(hi < 1e6, fmt::format("no damping found for restitution {}", restitution));
  }
  for (int it = 0; it < 48; ++it) {
    const Real mid = 0.5 * (lo + hi);
    (impact_restitution(mid) > restitution ? lo : hi) = mid;
  }
  last_e = restitution;
  last_beta = 0.5 * (lo + hi);
  return last_beta;
}

} // namespace polydem::laws
