#pragma once
// Per-cycle analysis of a cyclically loaded sleeper, online (one sample per time step, O(1) memory).
// The load is harmonic between F_min and F_max at frequency f from the time t₀ on:
//   F(t) = F_min + (F_max − F_min) (1 − cos 2πf(t − t₀)) / 2,
// so cycle N (0, 1, 2, …) spans [t₀ + N/f, t₀ + (N + 1)/f), starting and ending at the minimum
// load, with the loading branch in its first half. For each completed cycle, from the samples
// (t, F, u) — u the sleeper's settlement (m, positive downwards):
//   permanent displacement  u_p(N) = u at the cycle's end t₀ + (N + 1)/f (linear between the
//                           samples around it): the settlement left at minimum load after it;
//   effective stiffness     M_e(N) = the least-squares slope dF/du over the loading-branch samples
//                           whose load lies in the middle 80 % of the range,
//                           F_min + 0.1 ΔF ≤ F ≤ F_max − 0.1 ΔF (the ends, where load reversal and
//                           the contact-set changes make the curve turn, are left out) (N/m);
//   peak and trough         the largest and smallest u of the cycle (m).

#include <optional>
#include <vector>

#include "polydem/core/config.hpp"

namespace polydem::analysis {

struct CycleResult {
  int cycle = 0;
  Real t_start = 0, t_end = 0; ///< s
  Real permanent = 0;          ///< u at the cycle's end, at minimum load (m)
  Real stiffness = 0;          ///< M_e (N/m); NaN with fewer than 2 loading samples
  Real peak = 0, trough = 0;   ///< max and min u over the cycle (m)
  int loading_samples = 0;     ///< samples in the fit
};

class CycleAnalyzer {
public:
  /// Throws polydem::Error unless f > 0 and F_max > F_min.
  CycleAnalyzer(Real t0, Real frequency, Real f_min, Real f_max);

  /// One sample, in increasing time; returns the cycle it completed, if any.
  std::optional<CycleResult> add(Real t, Real force, Real displacement);
  /// The accumulated state as numbers (a checkpoint's), and back into an analyzer constructed
  /// with the same arguments (throws polydem::Error on a state of the wrong length).
  std::vector<Real> state() const;
  void restore(const std::vector<Real> &s);

private:
  struct Sums {
    int n = 0;
    Real u = 0, f = 0, uu = 0, uf = 0;
  };
  void start_cycle(int n, Real u_start);
  Real t0_, period_, f_lo_, f_hi_;
  bool have_prev_ = false;
  Real prev_t_ = 0, prev_u_ = 0;
  int cycle_ = -1; ///< the cycle being accumulated (−1 before t₀)
  CycleResult current_;
  Sums sums_;
  Real u_ref_ = 0; ///< the cycle's start displacement: the fit is done about it (well-conditioned)
};

} // namespace polydem::analysis
