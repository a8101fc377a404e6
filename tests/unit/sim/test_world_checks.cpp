// sim::World: the set-up error paths, Unstable diagnostics, and the motion kinds (fixed,
// velocity, axis).

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "polydem/bench/pose_pairs.hpp"
#include "polydem/contact/packed_core.hpp"
#include "polydem/geometry/factories.hpp"
#include "polydem/sim/setup.hpp"
#include "polydem/sim/world.hpp"
#include "world_test_util.hpp"

using namespace polydem;
using integration::Motion;

namespace {

using namespace polydem::test;

// ---------------------------------------------------------------------------------------------------
// Error paths

sim::World &ready_world(sim::World &w) {
  w.add_material(granite());
  w.add_shape(sphere(0.01));
  w.add_body({0, 0, 1, {0, 0, 0}, Quat::identity(), {0, 0, 0}, {0, 0, 0}});
  return w;
}

TEST(WorldErrors, SetUpCallsAreCheckedAndLockedAfterStart) {
  sim::World w;
  ready_world(w);
  const Box box{{-1, -1, -1}, {1, 1, 1}, {}};
  EXPECT_THROW(w.step(), Error);
  EXPECT_THROW(w.start(), Error); // no options yet
  EXPECT_NE(message_of([&] { w.set_options(options(0, 1e-3, box)); }).find("time step must be > 0"), std::string::npos);
  EXPECT_THROW(w.set_options(options(-1e-6, 1e-3, box)), Error);
  EXPECT_THROW(w.set_options(options(std::nan(""), 1e-3, box)), Error);
  EXPECT_THROW(w.set_options(options(std::numeric_limits<Real>::infinity(), 1e-3, box)), Error);
  EXPECT_NE(message_of([&] { w.set_options(options(1e-6, 0, box)); }).find("skin"), std::string::npos);
  EXPECT_NE(message_of([&] { w.add_body({5, 0, 1, {0.5, 0, 0}}); }).find("no shape 5"), std::string::npos);
  EXPECT_NE(message_of([&] { w.add_body({0, 3, 1, {0.5, 0, 0}}); }).find("no material 3"), std::string::npos);
  EXPECT_THROW(w.add_body({0, 0, 0, {0.5, 0, 0}}), Error);  // scale 0
  EXPECT_THROW(w.add_body({0, 0, -1, {0.5, 0, 0}}), Error); // scale < 0
  sim::BodyInit dup;
  dup.gid = 0; // gid 0 exists
  EXPECT_THROW(w.add_body(dup), Error);
  sim::BodyInit axis;
  axis.motion = Motion::Axis;
  axis.axis = {0, 0, 0};
  axis.x = {0.5, 0.5, 0.5};
  EXPECT_THROW(w.add_body(axis), Error);
  EXPECT_THROW(w.add_shape(geometry::make_template("cube", geometry::box_core(1, 1, 1), 0)), Error); // radius 0
  EXPECT_THROW(w.add_wall({"bad", {{0, 0, 0}, {0, 0, 0}, 0}, {0, 0, 0}, 0}), Error);
  EXPECT_THROW(w.set_pair_law(0, 4, 0.3, 0.5), Error);
  w.set_options(options(1e-6, 1e-3, box));
  w.start();
  EXPECT_THROW(w.start(), Error);
  EXPECT_NE(message_of([&] { w.add_body({0, 0, 1, {0.5, 0, 0}}); }).find("add_body after start"), std::string::npos);
  EXPECT_THROW(w.add_material(granite()), Error);
  EXPECT_THROW(w.add_wall({"floor", {{0, 0, -0.5}, {0, 0, 1}, 0}, {0, 0, 0}, 0}), Error);
  EXPECT_THROW(w.set_options(options(1e-6, 1e-3, box)), Error);
  EXPECT_EQ(w.store().n_owned(), 1);
  EXPECT_NO_THROW(w.step());
}

TEST(WorldErrors, PeriodicBoxShorterThanTwiceTheInteractionRangeIsRejected) {
  sim::World w;
  ready_world(w);
  // Interaction range 2·0.01 + skin = 0.021 m: a periodic axis must be ≥ 0.042 m.
  w.set_options(options(1e-6, 1e-3, {{-0.02, -1, -1}, {0.02, 1, 1}, {true, false, false}}));
  const std::string msg = message_of([&] { w.start(); });
  EXPECT_NE(msg.find("periodic axis x"), std::string::npos) << msg;
}

// ---------------------------------------------------------------------------------------------------
// Unstable

TEST(WorldUnstable, AbsurdTimeStepThrowsNamingBothGidsAndTheStep) {
  const Real r = 0.01, gap = 1e-3;
  const auto make = [&](Real dt, Real speed) {
    auto w = std::make_unique<sim::World>();
    w->add_material(granite());
    w->add_shape(sphere(r));
    sim::BodyInit a, b;
    a.x = {-r - gap / 2, 0, 0};
    a.v = {speed, 0, 0};
    a.gid = 12;
    b.x = {r + gap / 2, 0, 0};
    b.v = {-speed, 0, 0};
    b.gid = 37;
    w->add_body(a);
    w->add_body(b);
    w->set_options(options(dt, 1e-3, {{-1, -1, -1}, {1, 1, 1}, {}}));
    return w;
  };
  const Real dt = 100 * sim::critical_time_step(*make(1, 0)).critical;
  // In one step the gap closes and the spheres overlap by 1.5 r (beyond the dilation radius).
  const auto w = make(dt, (gap + 1.5 * r) / (2 * dt));
  w->start();
  try {
    w->step();
    FAIL() << "no Unstable";
  } catch (const sim::Unstable &e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("step 1 "), std::string::npos) << msg;
    EXPECT_NE(msg.find("gid 12 and 37"), std::string::npos) << msg;
    EXPECT_NE(msg.find("reduce the time step"), std::string::npos) << msg;
  }
  EXPECT_EQ(w->steps(), 1);
  // With the critical step's fraction the same approach is resolved (the check is not trigger-happy).
  const auto ok = make(0.2 * dt / 100, 2.0);
  ok->start();
  Real max_ratio = 0;
  for (int s = 0; s < 600; ++s) {
    ok->step();
    max_ratio = std::max(max_ratio, ok->max_overlap_ratio());
  }
  EXPECT_GT(max_ratio, 0);
  EXPECT_LT(max_ratio, 1);
}

TEST(WorldUnstable, LeavingAnOpenDomainNamesTheGidAndStep) {
  sim::World w;
  w.add_material(granite());
  w.add_shape(sphere(0.01));
  sim::BodyInit a;
  a.x = {0, 0, 0};
  a.v = {0, 0, 7};
  a.gid = 5;
  w.add_body(a);
  w.set_options(options(1e-3, 1e-3, {{-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, {}}));
  w.start();
  std::string msg;
  try {
    for (int s = 0; s < 1000; ++s) w.step();
  } catch (const sim::Unstable &e) {
    msg = e.what();
  }
  ASSERT_FALSE(msg.empty());
  EXPECT_EQ(w.steps(), 72); // 7 m/s · 1 ms = 7 mm per step: 0.504 m ≥ 0.5 m at step 72
  EXPECT_NE(msg.find("gid 5 left the domain at step 72"), std::string::npos) << msg;
}

// ---------------------------------------------------------------------------------------------------
// Motion kinds

struct MotionRun {
  Real dt = 0;
  Vec3 x0, x;
  Quat q0, q;
  Vec3 v, omega;
  Real max_force = 0; ///< on the prescribed body
  Vec3 free_v;
  int contact_steps = 0;
};

/// A free sphere thrown along `dir` at a prescribed box from 0.3 mm away: the box's state.
MotionRun prescribed_run(Motion motion, const Vec3 &v, const Vec3 &omega, const Vec3 &axis, const Vec3 &dir, int steps,
                         std::vector<Vec3> *xs = nullptr, std::vector<Quat> *qs = nullptr) {
  const geometry::ShapeTemplate box = geometry::make_template("box", geometry::box_core(0.03, 0.025, 0.02), 0.001);
  const geometry::ShapeTemplate ball = sphere(0.008);
  sim::World w;
  w.add_material(granite(0.5, 1));
  w.add_shape(box);
  w.add_shape(ball);
  sim::BodyInit body, thrown;
  body.shape = 0;
  body.x = {0.001, -0.002, 0.003};
  body.q = normalized(Quat{0.9, 0.1, -0.2, 0.3});
  body.v = v;
  body.omega = omega;
  body.motion = motion;
  body.axis = axis;
  const contact::PackedCore pa(box.core, box.radius), pb(ball.core, ball.radius);
  thrown.shape = 1;
  thrown.x =
      bench::place_at_distance(pa.view(), {body.x, body.q, 1}, pb.view(), {{0, 0, 0}, Quat::identity(), 1}, {0, 0, 0},
                               -dir, box.radius + ball.radius + 3e-4, box.bounding_radius + ball.bounding_radius)
          .x;
  thrown.v = 1.5 * dir;
  w.add_body(body);
  w.add_body(thrown);
  MotionRun r;
  r.dt = 0.2 * sim::critical_time_step(w).critical;
  w.set_options(options(r.dt, 1e-3, {{-1, -1, -1}, {1, 1, 1}, {}}));
  w.start();
  r.x0 = w.store().x[0];
  r.q0 = w.store().q[0];
  for (int s = 0; s < steps; ++s) {
    w.step();
    r.max_force = std::max(r.max_force, norm(w.store().force[0]));
    r.contact_steps += w.contacts() > 0;
    if (xs) xs->push_back(w.store().x[0]);
    if (qs) qs->push_back(w.store().q[0]);
  }
  r.x = w.store().x[0];
  r.q = w.store().q[0];
  r.v = w.store().v[0];
  r.omega = w.store().omega[0];
  r.free_v = w.store().v[1];
  return r;
}

TEST(WorldMotion, FixedBodyNeverMovesUnderContact) {
  const Vec3 dir = normalized(Vec3{1, 0.2, -0.1});
  const MotionRun r = prescribed_run(Motion::Fixed, {1, 2, 3}, {4, 5, 6}, {0, 0, 1}, dir, 600);
  ASSERT_GT(r.contact_steps, 5);
  EXPECT_GT(r.max_force, 1);        // the force on it is assembled (what a prescribed body measures)
  EXPECT_LT(dot(r.free_v, dir), 0); // the ball bounced back
  EXPECT_TRUE(same_bits(r.x, r.x0));
  EXPECT_TRUE(same_bits(r.q, r.q0));
  EXPECT_EQ(r.v, (Vec3{0, 0, 0})); // the v, ω given to a fixed body are dropped
  EXPECT_EQ(r.omega, (Vec3{0, 0, 0}));
}

TEST(WorldMotion, VelocityBodyMovesExactlyWithItsPrescribedVelocity) {
  const Vec3 v{0.3, -0.1, 0.05}, omega{2, -1, 4}, dir = normalized(Vec3{-0.1, 1, 0.1});
  std::vector<Vec3> xs;
  std::vector<Quat> qs;
  const MotionRun r = prescribed_run(Motion::Velocity, v, omega, {0, 0, 1}, dir, 600, &xs, &qs);
  ASSERT_GT(r.contact_steps, 5);
  EXPECT_GT(r.max_force, 1);
  EXPECT_TRUE(same_bits(r.v, v));
  EXPECT_TRUE(same_bits(r.omega, omega));
  // x ← x + Δt v and q ← rot(ω Δt) q each step (integration/motion.hpp), whatever the contact does.
  Vec3 x = r.x0;
  Quat q = r.q0;
  const Real w = norm(omega);
  for (size_t s = 0; s < xs.size(); ++s) {
    x += r.dt * v;
    q = normalized(quat_from_axis_angle(omega / w, w * r.dt) * q);
    ASSERT_TRUE(same_bits(xs[s], x)) << "step " << s;
    ASSERT_TRUE(same_bits(qs[s], q)) << "step " << s;
  }
}

TEST(WorldMotion, AxisBodyMovesOnlyAlongItsAxis) {
  // Axis z: x and y stay bitwise; an oblique axis: the displacement stays parallel to it.
  for (const Vec3 &axis : {Vec3{0, 0, 1}, normalized(Vec3{1, 1, 0.5})}) {
    const Vec3 dir = normalized(Vec3{0.6, -0.3, 0.75});
    const MotionRun r = prescribed_run(Motion::Axis, {0.2, 0.1, 0.05}, {1, 2, 3}, axis, dir, 600);
    ASSERT_GT(r.contact_steps, 5);
    const Vec3 dx = r.x - r.x0;
    EXPECT_GT(std::abs(dot(dx, axis)), 1e-4); // it moved (the initial v's axial part, then the hit)
    EXPECT_LE(norm(cross(dx, axis)), 1e-14 + 1e-12 * norm(dx));
    EXPECT_LE(norm(cross(r.v, axis)), 1e-12 * norm(r.v));
    EXPECT_TRUE(same_bits(r.q, r.q0)); // no rotation
    EXPECT_EQ(r.omega, (Vec3{0, 0, 0}));
    if (axis.z == 1) {
      EXPECT_TRUE(same_bits(r.x.x, r.x0.x));
      EXPECT_TRUE(same_bits(r.x.y, r.x0.y));
    }
  }
}

} // namespace
