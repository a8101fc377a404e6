// Oblique sphere–wall impacts in gross sliding against rigid-body impulse theory (Maw, Barnes &
// Sawyer 1976; Johnson, Contact Mechanics §11.5; Brach, Mechanical Impact Dynamics §4). A solid
// sphere (mass m, radius R, I = (2/5) m R²: the point core dilated by R is an exact ball, asserted
// below) hits the floor z = 0 (normal n = +z) with velocity v = v_t t̂ − v_n n (v_t, v_n > 0) and no
// spin. The normal impulse is J_n = m (1 + e) v_n (e the restitution, test_restitution.cpp). While
// the contact point slips along +t̂, Coulomb friction on the sphere is −μ F_n t̂ at the contact
// point −R n, so the tangential impulse is J_t = μ J_n and
//   v_n' = e v_n                         (rebound, along +n)
//   v_t' = v_t − μ (1 + e) v_n
//   ω'   = (J_t R / I) (n × t̂) = (5/2) μ (1 + e) v_n / R · (n × t̂)   (n × t̂ = +ŷ for t̂ = +x̂)
// The slip speed u = v_t − R ω_y of the contact point falls by (J_t/m)(1 + m R²/I) =
// (7/2) μ (1 + e) v_n, so sliding throughout needs v_t > (7/2) μ (1 + e) v_n (asserted every
// step). Tolerance: 1 % of each predicted change (v_n', v_t − v_t', ω'). The model departs from
// the rigid theory by (a) the lever arm to the contact point inside the overlap instead of R
// (δ/R ≤ 3e-3 here), (b) the time step, and (c) a stick phase at first touch: the tangential
// spring F_t += K_t Δt u has no damping, while the restitution damping makes dF_n/dt ∝ δ^{−3/4}
// unbounded at first touch, so for a short while |F_t| < μ F_n. Its lost share of μ J_n grows
// with the damping and μ and shrinks with v_t/v_n (measured: 1.2 % at μ = 0.6, e = 0.2,
// v_t/v_n = 7.5; 0.2 % at v_t/v_n = 25; 0.1–0.2 % in the other cases). The cases keep v_t/v_n
// large enough for (a)–(c) to stay ≲ 0.3 %, so 1 % fails on a wrong friction cap, impulse,
// lever, sign or inertia.

#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

#include "world_builders.hpp"

using namespace polydem;
using namespace polydem::verification;

namespace {

constexpr Real kRadius = 0.01;

struct Case {
  Real mu, e, v_n, v_t;
};

struct Outcome {
  Vec3 v, omega;
};

Outcome impact(const Case &c) {
  sim::World w;
  w.add_material(granite(c.mu, c.e));
  w.add_shape(sphere(kRadius));
  w.add_body({0, 0, 1, {0, 0, kRadius + 1e-6}, Quat::identity(), {c.v_t, 0, -c.v_n}});
  w.add_wall({"floor", {{0, 0, 0}, {0, 0, 1}, 0}, {0, 0, 0}, 0});
  w.set_options(options(2e-8, 1e-3));
  w.start();
  const Real mass = w.store().mass[0];
  const Vec3 inertia = w.store().inertia[0];
  const Real solid = 0.4 * mass * kRadius * kRadius; // the exact ball: I = (2/5) m R²
  EXPECT_NEAR(inertia.x, solid, 1e-12 * solid);
  EXPECT_NEAR(inertia.y, solid, 1e-12 * solid);
  EXPECT_NEAR(inertia.z, solid, 1e-12 * solid);
  bool touched = false, sliding = true;
  for (int s = 0; s < 200000; ++s) {
    w.step();
    if (w.contacts() > 0) {
      touched = true;
      // Slip velocity of the contact point (−R n) along x̂ stays positive: gross sliding throughout.
      const Real slip = w.store().v[0].x - kRadius * w.store().omega[0].y;
      sliding = sliding && slip > 0;
    } else if (touched) {
      break;
    }
  }
  EXPECT_TRUE(touched);
  EXPECT_TRUE(sliding);
  EXPECT_EQ(w.contacts(), 0);
  return {w.store().v[0], w.store().omega[0]};
}

void check(const Case &c) {
  const Outcome o = impact(c);
  const Real j = c.mu * (1 + c.e) * c.v_n; // J_t / m
  const Real vn = c.e * c.v_n, vt = c.v_t - j, wy = 2.5 * j / kRadius;
  ::testing::Test::RecordProperty(
      fmt::format("mu{}_e{}", c.mu, c.e),
      fmt::format("v_n' {:.6g} (theory {:.6g}), v_t' {:.6g} ({:.6g}), omega_y' {:.6g} ({:.6g})", o.v.z, vn, o.v.x, vt,
                  o.omega.y, wy));
  EXPECT_NEAR(o.v.z, vn, 0.01 * vn);
  // 1 % of the tangential change, the quantity friction produces (v_t' itself is dominated by v_t).
  EXPECT_NEAR(c.v_t - o.v.x, j, 0.01 * j);
  EXPECT_NEAR(o.omega.y, wy, 0.01 * wy);
  EXPECT_NEAR(o.v.y, 0, 1e-9 * c.v_t);
  EXPECT_NEAR(o.omega.x, 0, 1e-9 * wy);
  EXPECT_NEAR(o.omega.z, 0, 1e-9 * wy);
}

} // namespace

TEST(ObliqueImpactVerification, SlidingSphereWallMatchesImpulseTheory) {
  check({0.3, 0.5, 0.5, 2.0}); // (7/2) μ (1 + e) v_n = 0.79 m/s < v_t
}

TEST(ObliqueImpactVerification, SlidingLowFrictionElasticMatchesImpulseTheory) {
  check({0.1, 0.9, 1.0, 2.0}); // 0.67 m/s < v_t
}

TEST(ObliqueImpactVerification, SlidingHighFrictionInelasticMatchesImpulseTheory) {
  check({0.6, 0.2, 0.2, 5.0}); // 0.50 m/s < v_t
}
