// Bodies at rest on a floor (statics: on a plane under gravity a body has an equilibrium with zero
// velocity and a fixed set of contacts; Coulomb friction holds a tangential load F ≤ μ N).
//  - Settling: a sphero-cube (core edge 20 mm, r = 2 mm) and a Voronoi stone (equivalent diameter
//    30 mm, r = 1.5 mm), granite, e = 0.3, μ = 0.5, come to rest on the floor z = 0. After settling
//    the kinetic energy (translational + rotational) must be below 1e-10 m g r (r the dilation
//    radius: the energy of lifting the body by 1e-10 r; the e = 0.3 damping removes ~90 % of the
//    energy per oscillation, periods ~1 ms, so a body that settles at all falls far below it), the
//    speed of every point of the body (|v| + |ω| R_b, R_b the bounding radius) stays below
//    √(2 · 1e-10 g r) over the last 5e4 steps (no jitter), and the history's contact keys are the
//    same over those steps (no contact flickers on and off).
//    Three drops: the cube tilted about y while sliding along x and spinning about y (it lands on
//    an edge, rocks onto its face and slides to rest); the stone 1 μm onto its largest face over
//    which its mass centre stands (it rocks to its slightly tilted equilibrium); the stone dropped
//    tumbling from 3 mm (bounces, rolls, twists; observed after 0.75 s, rest reached by ~0.6 s).
//    The tumbling cube is the hard case: a symmetric body's twist about the face normal couples to
//    no other mode, so only the corner springs' dashpot (c_t = β √(m* K_t), pair_forces.cpp)
//    brings it to rest (without it a ~0.014 rad/s twist oscillation never decayed).
//  - Spin-down: a cube spinning at ω₀ = 2 rad/s about the normal of the face it rests on. The
//    corner springs slip at their Coulomb limits μ F_n,k, and uniform overlap gives F_n,k =
//    w_k m g = m g / 4 at the corners, a/√2 from the centre (a the core edge), so the twisting
//    moment is μ m g a/√2 and α = μ m g a / (√2 I_zz), stopping at ω₀/α. The rate, fitted while
//    ω > 0.1 ω₀ after the first millisecond, within 1 %. (Uniform pressure over the face would
//    give the lever (a/6)(√2 + asinh 1) = 0.383 a instead of 0.707 a: lumping the friction at the
//    corners overstates twisting friction 1.85× for a square.)
//  - Friction threshold: a sphero-cube resting on the floor under a constant horizontal force F
//    through its mass centre, applied as the horizontal part of gravity, g = (F/m, 0, −g): a
//    uniform body force, exactly a push through the mass centre, and the normal load stays m g.
//    For F = 0.9 and 0.99 μ m g it stays put: the unloaded tangential spring lets it slip first
//    (a few μm at 0.99, where the spring's overshoot passes the cap), then, after 2e4 settling steps,
//    its displacement over 5e4 more stays below 1e-3 r and its mean position drifts by < 1e-12 m
//    (as in test_incline.cpp; measured ≤ 3e-17 m). For F = 1.01 and 1.1 μ m g it slides with
//    a = F/m − μ g: the velocity's least-squares slope over 0.01–0.05 s matches within 1 % (at
//    1.01 the margin over the threshold is itself 1 % of the load, so a cap off by 1 % fails
//    either way; measured 0.04905 and 0.4905 m/s², theory the same to rounding).
// Every bound holds with orders of magnitude to spare; they are set where the physics says a
// resting body must be, not at the measured values.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <fmt/format.h>

#include "polydem/laws/normal.hpp"
#include "world_builders.hpp"

using namespace polydem;
using namespace polydem::verification;

namespace {

constexpr Real kG = 9.81, kMu = 0.5, kDt = 1e-6;

struct Drop {
  Quat q;
  Vec3 x, v, omega;
};

struct Settled {
  Real energy_ratio = 0, max_point_speed = 0, speed_bound = 0;
  int contacts = 0;
  bool keys_constant = true;
};

void build_drop(sim::World &w, const geometry::ShapeTemplate &t, const Drop &d) {
  w.add_material(granite(kMu, 0.3));
  w.add_shape(t);
  w.add_body({0, 0, 1, d.x, d.q, d.v, d.omega});
  w.add_wall({"floor", {{0, 0, 0}, {0, 0, 1}, 0}, {0, 0, 0}, 0});
  w.set_options(options(kDt, 1e-3, {0, 0, -kG}));
  w.start();
}

/// Runs `steps` steps and observes the last `window`.
Settled settle(sim::World &w, int steps, int window) {
  Settled out;
  const auto &st = w.store();
  const Real radius = w.shape(st.shape[0]).radius * st.scale[0];
  const Real bounding = w.shape(st.shape[0]).bounding_radius * st.scale[0];
  std::vector<interactions::ContactKey> keys;
  for (int s = 1; s <= steps; ++s) {
    w.step();
    if (s <= steps - window) continue;
    if (s == steps - window + 1) keys = w.history().keys();
    out.keys_constant = out.keys_constant && w.history().keys() == keys;
    out.max_point_speed = std::max(out.max_point_speed, norm(st.v[0]) + norm(st.omega[0]) * bounding);
  }
  out.energy_ratio = (w.kinetic_translational() + w.kinetic_rotational()) / (st.mass[0] * kG * radius);
  out.speed_bound = std::sqrt(2 * 1e-10 * kG * radius);
  out.contacts = static_cast<int>(keys.size());
  return out;
}

void check_rest(const Settled &s) {
  ::testing::Test::RecordProperty("kinetic_over_mgr", fmt::format("{:.3g}", s.energy_ratio));
  ::testing::Test::RecordProperty("max_point_speed",
                                  fmt::format("{:.3g} (bound {:.3g})", s.max_point_speed, s.speed_bound));
  ::testing::Test::RecordProperty("contacts", s.contacts);
  EXPECT_LT(s.energy_ratio, 1e-10);
  EXPECT_LT(s.max_point_speed, s.speed_bound);
  EXPECT_TRUE(s.keys_constant);
  EXPECT_GE(s.contacts, 1);
}

/// Twice the signed area of the triangle (a, b, p) seen along n.
Real turn(const Vec3 &a, const Vec3 &b, const Vec3 &p, const Vec3 &n) { return dot(cross(b - a, p - a), n); }

/// The largest core face over which the mass centre (the origin) stands, turned to face down,
/// `gap` above the floor.
Drop face_down(const geometry::ShapeTemplate &t, Real gap) {
  const geometry::ConvexCore &c = t.core;
  int best = -1;
  Real best_area = 0, best_height = 0;
  for (int f = 0; f < c.num_faces(); ++f) {
    const Vec3 n = c.face_normals[f], v0 = c.vertices[c.face_vertices[c.face_offsets[f]]];
    const Vec3 foot = dot(n, v0) * n; // the origin projected on the face's plane
    Real area = 0;
    bool inside = true;
    for (int k = c.face_offsets[f]; k < c.face_offsets[f + 1]; ++k) {
      const int next = k + 1 < c.face_offsets[f + 1] ? k + 1 : c.face_offsets[f];
      const Vec3 a = c.vertices[c.face_vertices[k]], b = c.vertices[c.face_vertices[next]];
      area += 0.5 * turn(v0, a, b, n);
      inside = inside && turn(a, b, foot, n) > 0;
    }
    if (inside && area > best_area) best = f, best_area = area, best_height = dot(n, v0);
  }
  EXPECT_GE(best, 0);
  const Vec3 n = c.face_normals[best], down{0, 0, -1};
  const Real angle = std::acos(std::clamp(dot(n, down), Real(-1), Real(1)));
  const Vec3 axis = norm(cross(n, down)) > 1e-12 ? normalized(cross(n, down)) : Vec3{1, 0, 0};
  return {quat_from_axis_angle(axis, angle), {0, 0, best_height + t.radius + gap}, {0, 0, 0}, {0, 0, 0}};
}

Drop tumbling(const geometry::ShapeTemplate &t) {
  return {quat_from_axis_angle(normalized(Vec3{1, 2, 0.5}), 0.7),
          {0, 0, t.bounding_radius + 0.003},
          {0.05, 0, 0},
          {3, -2, 1}};
}

// --- Friction threshold ---------------------------------------------------------------------------

constexpr Real kEdge = 0.02, kRadius = 0.002;

/// A sphero-cube face-down on the floor at the static overlap of m g, pushed by F = ratio μ m g.
void build_pushed(sim::World &w, Real ratio, Vec3 omega = {0, 0, 0}) {
  w.add_material(granite(kMu, 0.3));
  w.add_shape(cube(kEdge, kRadius));
  const Real a = kEdge, r = kRadius, pi = std::numbers::pi_v<Real>;
  const Real mass = granite().density * (a * a * a + 6 * a * a * r + 3 * pi * a * r * r + 4 * pi * r * r * r / 3);
  const Real k =
      laws::hertz_modulus(granite().shear_modulus, granite().poisson) * std::sqrt(std::max(2 * r, a / std::sqrt(pi)));
  w.add_body({0, 0, 1, {0, 0, a / 2 + r - std::pow(mass * kG / k, Real(2) / 3)}, Quat::identity(), {0, 0, 0}, omega});
  w.add_wall({"floor", {{0, 0, 0}, {0, 0, 1}, 0}, {0, 0, 0}, 0});
  w.set_options(options(2e-6, 1e-3, {ratio * kMu * kG, 0, -kG}, {{-2, -2, -2}, {2, 2, 2}, {}}));
  w.start();
  EXPECT_NEAR(w.store().mass[0], mass, 1e-9 * mass);
}

/// Least-squares slope of y(t).
Real fit_slope(const std::vector<Real> &t, const std::vector<Real> &y) {
  const auto n = static_cast<Real>(t.size());
  Real st = 0, sy = 0, stt = 0, sty = 0;
  for (size_t k = 0; k < t.size(); ++k) st += t[k], sy += y[k], stt += t[k] * t[k], sty += t[k] * y[k];
  return (n * sty - st * sy) / (n * stt - st * st);
}

void check_holds(Real ratio) {
  sim::World w;
  build_pushed(w, ratio);
  constexpr int kSettle = 20000, kSteps = 70000, kWindow = 10000;
  Real x0 = 0, max_dev = 0, first_mean = 0, last_mean = 0;
  for (int step = 1; step <= kSteps; ++step) {
    w.step();
    ASSERT_EQ(w.contacts(), 1) << "step " << step;
    const Real x = w.store().x[0].x;
    if (step == kSettle) x0 = x;
    if (step > kSettle) max_dev = std::max(max_dev, std::abs(x - x0));
    if (step > kSettle && step <= kSettle + kWindow) first_mean += x / kWindow;
    if (step > kSteps - kWindow) last_mean += x / kWindow;
  }
  ::testing::Test::RecordProperty(fmt::format("max_displacement_m_at_{}", ratio), fmt::format("{:.4g}", max_dev));
  ::testing::Test::RecordProperty(fmt::format("mean_drift_m_at_{}", ratio),
                                  fmt::format("{:.4g}", last_mean - first_mean));
  EXPECT_LT(max_dev, 1e-3 * kRadius);
  EXPECT_NEAR(last_mean, first_mean, 1e-12);
}

void check_slides(Real ratio) {
  sim::World w;
  build_pushed(w, ratio);
  std::vector<Real> t, v;
  while (w.time() < 0.05) {
    w.step();
    ASSERT_EQ(w.contacts(), 1) << "t = " << w.time();
    if (w.time() >= 0.01) t.push_back(w.time()), v.push_back(w.store().v[0].x);
  }
  const Real measured = fit_slope(t, v), theory = (ratio - 1) * kMu * kG;
  ::testing::Test::RecordProperty(fmt::format("acceleration_at_{}", ratio),
                                  fmt::format("{:.8g} (theory {:.8g})", measured, theory));
  EXPECT_NEAR(measured, theory, 0.01 * theory);
}

} // namespace

TEST(StaticRestVerification, SpheroCubeSettlesToRest) {
  sim::World w;
  const geometry::ShapeTemplate t = cube(kEdge, kRadius);
  build_drop(w, t, {quat_from_axis_angle({0, 1, 0}, 0.3), {0, 0, t.bounding_radius + 0.003}, {0.05, 0, 0}, {0, 3, 0}});
  check_rest(settle(w, 400000, 50000));
}

TEST(StaticRestVerification, VoronoiStoneSettlesToRest) {
  sim::World w;
  const geometry::ShapeTemplate t = stone(2, 0.03);
  build_drop(w, t, face_down(t, 1e-6));
  check_rest(settle(w, 400000, 50000));
}

TEST(StaticRestVerification, VoronoiStoneSettlesToRestAfterTumbling) {
  sim::World w;
  const geometry::ShapeTemplate t = stone(2, 0.03);
  build_drop(w, t, tumbling(t));
  check_rest(settle(w, 800000, 50000));
}

// Ends in an undamped twist oscillation (see the header); enable once face–face twist is damped.
TEST(StaticRestVerification, SpheroCubeSettlesToRestAfterTumbling) {
  sim::World w;
  const geometry::ShapeTemplate t = cube(kEdge, kRadius);
  build_drop(w, t, tumbling(t));
  check_rest(settle(w, 800000, 50000));
}

TEST(StaticRestVerification, SpinningCubeDeceleratesAtCornerFrictionRate) {
  sim::World w;
  build_pushed(w, 0, {0, 0, 2});
  const Real alpha = kMu * w.store().mass[0] * kG * kEdge / (std::sqrt(Real(2)) * w.store().inertia[0].z);
  std::vector<Real> t, spin;
  while (w.time() < 0.01) {
    w.step();
    if (w.time() > 1e-3 && w.store().omega[0].z > 0.2) t.push_back(w.time()), spin.push_back(w.store().omega[0].z);
  }
  ASSERT_GT(t.size(), 100u);
  const Real measured = -fit_slope(t, spin);
  ::testing::Test::RecordProperty("deceleration", fmt::format("{:.8g} (theory {:.8g})", measured, alpha));
  EXPECT_NEAR(measured, alpha, 0.01 * alpha);
  EXPECT_LT(std::abs(w.store().omega[0].z), 0.1); // stopped (up to the twist oscillation)
}

TEST(StaticRestVerification, CubeHoldsBelowFrictionThreshold) {
  for (const Real ratio : {0.9, 0.99}) {
    SCOPED_TRACE(fmt::format("F = {} mu m g", ratio));
    check_holds(ratio);
  }
}

TEST(StaticRestVerification, CubeSlidesAboveFrictionThreshold) {
  for (const Real ratio : {1.01, 1.1}) {
    SCOPED_TRACE(fmt::format("F = {} mu m g", ratio));
    check_slides(ratio);
  }
}
