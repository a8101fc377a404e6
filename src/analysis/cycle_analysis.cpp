#include "polydem/analysis/cycle_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "polydem/core/error.hpp"

namespace polydem::analysis {

CycleAnalyzer::CycleAnalyzer(Real t0, Real frequency, Real f_min, Real f_max)
    : t0_(t0), period_(1 / frequency), f_lo_(f_min + Real(0.1) * (f_max - f_min)),
      f_hi_(f_max - Real(0.1) * (f_max - f_min)) {
  POLYDEM_VERIFY(frequency > 0 && std::isfinite(frequency),
                 fmt::format("cycle analysis: the load frequency must be > 0, got {}", frequency));
  POLYDEM_VERIFY(f_max > f_min, fmt::format("cycle analysis: F_max ({}) must exceed F_min ({})", f_max, f_min));
}

void CycleAnalyzer::start_cycle(int n, Real u_start) {
  cycle_ = n;
  current_ = CycleResult{};
  current_.cycle = n;
  current_.t_start = t0_ + n * period_;
  current_.t_end = t0_ + (n + 1) * period_;
  current_.peak = current_.trough = u_start;
  sums_ = Sums{};
  u_ref_ = u_start;
}

std::optional<CycleResult> CycleAnalyzer::add(Real t, Real force, Real u) {
  std::optional<CycleResult> done;
  const int n = t < t0_ ? -1 : static_cast<int>(std::floor((t - t0_) / period_));
  if (n > cycle_) {
    // A cycle boundary t_b lies in (prev_t, t]: u there by linear interpolation.
    const Real t_b = t0_ + n * period_;
    const Real u_b = have_prev_ && t > prev_t_ ? prev_u_ + (u - prev_u_) * (t_b - prev_t_) / (t - prev_t_) : u;
    if (cycle_ >= 0) {
      CycleResult &c = current_;
      c.permanent = u_b;
      c.peak = std::max(c.peak, u_b);
      c.trough = std::min(c.trough, u_b);
      const Sums &s = sums_;
      c.loading_samples = s.n;
      const Real var = s.uu - s.u * s.u / s.n, cov = s.uf - s.u * s.f / s.n;
      c.stiffness = s.n >= 2 && var > 0 ? cov / var : std::numeric_limits<Real>::quiet_NaN();
      done = c;
    }
    start_cycle(n, u_b);
  }
  if (cycle_ >= 0) {
    current_.peak = std::max(current_.peak, u);
    current_.trough = std::min(current_.trough, u);
    const bool loading = t - current_.t_start < Real(0.5) * period_;
    if (loading && force >= f_lo_ && force <= f_hi_) {
      const Real du = u - u_ref_;
      sums_.n += 1;
      sums_.u += du;
      sums_.f += force;
      sums_.uu += du * du;
      sums_.uf += du * force;
    }
  }
  have_prev_ = true;
  prev_t_ = t;
  prev_u_ = u;
  return done;
}

std::vector<Real> CycleAnalyzer::state() const {
  const CycleResult &c = current_;
  return {Real(have_prev_), prev_t_,     prev_u_,     Real(cycle_), Real(c.cycle), c.t_start,
          c.t_end,          c.permanent, c.stiffness, c.peak,       c.trough,      Real(c.loading_samples),
          Real(sums_.n),    sums_.u,     sums_.f,     sums_.uu,     sums_.uf,      u_ref_};
}

void CycleAnalyzer::restore(const std::vector<Real> &s) {
  POLYDEM_VERIFY(s.size() == 18, fmt::format("cycle analysis: a state of {} numbers, expected 18", s.size()));
  have_prev_ = s[0] != 0;
  prev_t_ = s[1];
  prev_u_ = s[2];
  cycle_ = static_cast<int>(s[3]);
  current_ = {static_cast<int>(s[4]), s[5], s[6], s[7], s[8], s[9], s[10], static_cast<int>(s[11])};
  sums_ = {static_cast<int>(s[12]), s[13], s[14], s[15], s[16]};
  u_ref_ = s[17];
}

} // namespace polydem::analysis
