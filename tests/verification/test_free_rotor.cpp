// A torque-free asymmetric rigid body (a sphero-box with three different edges, one particle, no
// gravity, no contacts) against Euler's equations solved in closed form (Landau & Lifshitz,
// Mechanics §37). Principal moments I₁ < I₂ < I₃, energy E = ½ Σ I_i ω_i², angular momentum
// M² = Σ I_i² ω_i² (body frame). For M² > 2 E I₂ the polhode circles the I₃ axis and
//   ω₁ = √((2EI₃ − M²)/(I₁(I₃ − I₁))) cn τ,  ω₂ = √((2EI₃ − M²)/(I₂(I₃ − I₂))) sn τ,
//   ω₃ = √((M² − 2EI₁)/(I₃(I₃ − I₁))) dn τ,
//   τ = ω_p t,  ω_p = √((I₃ − I₂)(M² − 2EI₁)/(I₁I₂I₃)),  k² = (I₂ − I₁)(2EI₃ − M²)/((I₃ − I₂)(M² − 2EI₁));
// for M² < 2 E I₂ exchange the indices 1 and 3. sn τ has period 4K(k): a body spun near its
// intermediate axis flips that axis over and back (Dzhanibekov) with period
//   T = 4 K(k) / ω_p        (K the complete elliptic integral of the first kind).
// Tolerances and why:
//   • world angular momentum L = R(q) I R(q)ᵀ ω: every sub-flow of the splitting (rotation.hpp) is
//     a rotation about a body axis that leaves R(q) π unchanged exactly, so L moves by round-off
//     only. The World keeps ω in the world frame and converts it to π and back twice a step; that
//     round trip drifts by ~4e-16 per step (measured; with π kept as the state the drift is
//     ~1e-15 in total), so the bound is 1e-15 per step: ‖L(t) − L(0)‖ ≤ 1e-15 · steps · |L|
//     (1.4e-10 for the 1.4e5 steps here; measured 5e-11).
//   • energy: the splitting is symplectic, its energy error is bounded and O(h²): max relative
//     error ≤ 1e-6 at h ω = 1e-3 (measured 1.7e-8), and halving h divides it by 4 (3 to 5).
//   • flip period: within 1 % of 4K(k)/ω_p, as asked of the engine (the scheme's O(h²) period
//     error is far smaller: measured 1e-8).
//   • rotation about principal axis 1 or 3 (both stable) stays steady: ω(t) = ω(0) and
//     q(t) = rot(ω̂, |ω| t) q(0) up to the same round-off, ≤ 1e-15 per step in ω (1e-10 after
//     1e5 steps) and its integral in the angle (≤ 1e-8 rad after 100 rad).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <fmt/format.h>

#include "random_pose.hpp"
#include "world_builders.hpp"

using namespace polydem;
using namespace polydem::verification;

namespace {

/// One free sphero-box: core 10 × 20 × 30 mm, dilation 2 mm.
std::unique_ptr<sim::World> make_rotor(const Quat &q, const Vec3 &omega_body, Real dt) {
  auto w = std::make_unique<sim::World>();
  w->add_material(granite());
  w->add_shape(geometry::make_template("brick", geometry::box_core(0.01, 0.02, 0.03), 0.002));
  sim::BodyInit b;
  b.q = q;
  b.omega = rotate(q, omega_body);
  w->add_body(b);
  w->set_options(options(dt, 1e-3));
  w->start();
  return w;
}

Vec3 body_omega(const sim::World &w) { return rotate_inv(w.store().q[0], w.store().omega[0]); }

Vec3 world_momentum(const sim::World &w) {
  const Vec3 in = w.store().inertia[0], wb = body_omega(w);
  return rotate(w.store().q[0], {in.x * wb.x, in.y * wb.y, in.z * wb.z});
}

Real energy(const Vec3 &in, const Vec3 &wb) {
  return Real(0.5) * (in.x * wb.x * wb.x + in.y * wb.y * wb.y + in.z * wb.z * wb.z);
}

/// The closed-form period 4K(k)/ω_p of the body-frame motion (Landau & Lifshitz §37).
Real flip_period(const Vec3 &in, const Vec3 &wb) {
  Real i1 = in.x, i2 = in.y, i3 = in.z;
  const Real e2 = 2 * energy(in, wb);
  const Real m2 = norm2(Vec3{i1 * wb.x, i2 * wb.y, i3 * wb.z});
  if (m2 < e2 * i2) std::swap(i1, i3); // the polhode circles the I₁ axis: exchange 1 and 3
  const Real wp = std::sqrt((i3 - i2) * (m2 - e2 * i1) / (i1 * i2 * i3));
  const Real k2 = (i2 - i1) * (e2 * i3 - m2) / ((i3 - i2) * (m2 - e2 * i1));
  return 4 * std::comp_ellint_1(std::sqrt(k2)) / wp;
}

struct FlipRun {
  std::vector<Real> crossings; ///< times ω₂ crossed 0 downwards (s)
  Real max_energy_error = 0;   ///< relative
  Real max_momentum_error = 0; ///< ‖L − L₀‖/|L₀|
};

FlipRun run_flips(const Quat &q, const Vec3 &wb0, Real dt, Real duration) {
  auto w = make_rotor(q, wb0, dt);
  const Vec3 in = w->store().inertia[0];
  const Real e0 = energy(in, body_omega(*w));
  const Vec3 l0 = world_momentum(*w);
  FlipRun r;
  Real prev = body_omega(*w).y;
  const long steps = std::lround(duration / dt);
  for (long s = 0; s < steps; ++s) {
    w->step();
    const Vec3 wb = body_omega(*w);
    r.max_energy_error = std::max(r.max_energy_error, std::abs(energy(in, wb) - e0) / e0);
    r.max_momentum_error = std::max(r.max_momentum_error, norm(world_momentum(*w) - l0) / norm(l0));
    if (prev > 0 && wb.y <= 0) r.crossings.push_back(w->time() - dt * wb.y / (wb.y - prev)); // linear
    prev = wb.y;
  }
  return r;
}

} // namespace

TEST(FreeRotorVerification, IntermediateAxisFlipMatchesEllipticPeriod) {
  test::Rng rng(11);
  const Quat q = test::random_rotation(rng);
  const Vec3 wb0{0.1, 10, 0.05}; // rad/s: 1 % off the intermediate axis
  auto probe = make_rotor(q, wb0, 1e-4);
  const Vec3 in = probe->store().inertia[0];
  ASSERT_LT(in.x, in.y);
  ASSERT_LT(in.y, in.z);
  const Real period = flip_period(in, wb0);
  const FlipRun r = run_flips(q, wb0, 1e-4, 2.4 * period);
  ASSERT_EQ(r.crossings.size(), 3u) << "expected a flip back every period, starting after ~T/4";
  const Real measured = (r.crossings.back() - r.crossings.front()) / static_cast<Real>(r.crossings.size() - 1);
  ::testing::Test::RecordProperty("period", fmt::format("measured {:.9g} s, closed form {:.9g} s", measured, period));
  ::testing::Test::RecordProperty(
      "errors", fmt::format("energy {:.3g}, momentum {:.3g}", r.max_energy_error, r.max_momentum_error));
  EXPECT_NEAR(measured, period, 0.01 * period);
  EXPECT_LE(r.max_momentum_error, 1e-15 * 2.4 * period / 1e-4);
  EXPECT_LE(r.max_energy_error, 1e-6);
  // The energy error is the splitting's, O(h²): halving h divides it by ~4.
  const FlipRun half = run_flips(q, wb0, 0.5e-4, 1.2 * period);
  const FlipRun full = run_flips(q, wb0, 1e-4, 1.2 * period);
  const Real ratio = full.max_energy_error / half.max_energy_error;
  ::testing::Test::RecordProperty("energy_error_ratio", fmt::format("{:.4g}", ratio));
  EXPECT_GT(ratio, 3);
  EXPECT_LT(ratio, 5);
}

TEST(FreeRotorVerification, RotationAboutStablePrincipalAxisStaysSteady) {
  test::Rng rng(5);
  for (int axis : {0, 2}) {
    const Quat q0 = test::random_rotation(rng);
    Vec3 wb{0, 0, 0};
    (axis == 0 ? wb.x : wb.z) = 10; // rad/s
    auto w = make_rotor(q0, wb, 1e-4);
    const Vec3 omega0 = w->store().omega[0];
    const Real rate = norm(omega0);
    Real max_omega = 0, max_q = 0;
    for (int s = 0; s < 100000; ++s) {
      w->step();
      max_omega = std::max(max_omega, norm(w->store().omega[0] - omega0) / rate);
      // q(t) = rot(ω̂, |ω| t) q₀ (q and −q are one rotation).
      const Quat want = quat_from_axis_angle(omega0 / rate, rate * static_cast<Real>(s + 1) * 1e-4) * q0,
                 got = w->store().q[0];
      const Real sign = want.w * got.w + want.x * got.x + want.y * got.y + want.z * got.z < 0 ? -1 : 1;
      const Real d = std::hypot(std::hypot(want.w - sign * got.w, want.x - sign * got.x),
                                std::hypot(want.y - sign * got.y, want.z - sign * got.z));
      max_q = std::max(max_q, d);
    }
    ::testing::Test::RecordProperty(fmt::format("axis{}", axis + 1),
                                    fmt::format("omega {:.3g}, orientation {:.3g}", max_omega, max_q));
    EXPECT_LE(max_omega, 1e-10) << "axis " << axis + 1;
    EXPECT_LE(max_q, 1e-8) << "axis " << axis + 1;
    EXPECT_EQ(w->store().x[0], (Vec3{0, 0, 0})) << "no force: the centre stays put";
  }
}
