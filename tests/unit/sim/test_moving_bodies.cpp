// Moving walls and prescribed bodies against the impact of an infinitely heavy body: a sphere
// at rest (no gravity) struck by a wall or a box moving at u leaves at (1 + e) u (restitution e of
// the Hertzian impact, relative speed u, the striker's velocity unchanged); the wall's reported
// force is the opposite of the sphere's. Tolerance 1e-3 (the restitution law is exact to ~5e-4).

#include <gtest/gtest.h>

#include "polydem/geometry/factories.hpp"
#include "polydem/geometry/shape_template.hpp"
#include "polydem/sim/world.hpp"

using namespace polydem;

namespace {

constexpr Real kRadius = 0.01, kU = 0.2;

sim::World &prepare(sim::World &w, Real e) {
  w.add_material({"granite", 2600, 2e10, 0.25, 0.0, e});
  w.add_shape(geometry::make_template("ball", geometry::point_core(), kRadius));
  w.add_shape(geometry::make_template("plate", geometry::box_core(0.1, 0.1, 0.02), 0.001));
  w.add_body({0, 0, 1, {0, 0, 0.1}, Quat::identity(), {0, 0, 0}, {0, 0, 0}});
  return w;
}

sim::Options options() {
  sim::Options o;
  o.dt = 2e-7;
  o.skin = 1e-3;
  o.box = {{-1, -1, -1}, {1, 1, 1}, {false, false, false}};
  return o;
}

/// Steps until the sphere has been hit and left; returns the largest |wall force + sphere force|.
Real run_until_free(sim::World &w) {
  bool touched = false;
  Real imbalance = 0;
  for (int s = 0; s < 400000; ++s) {
    w.step();
    if (w.contacts() > 0) {
      touched = true;
      if (!w.walls().empty()) imbalance = std::max(imbalance, norm(w.wall_force(0) + w.store().force[0]));
    } else if (touched) {
      break;
    }
  }
  EXPECT_TRUE(touched);
  return imbalance;
}

} // namespace

TEST(MovingBodies, MovingWallLaunchesASphereAtOnePlusEU) {
  for (const Real e : {1.0, 0.5}) {
    sim::World w;
    prepare(w, e);
    // The floor z = 0.1 − r − 1e-4 rises at u.
    w.add_wall({"piston", {{0, 0, 0.1 - kRadius - 1e-4}, {0, 0, 1}, 0}, {0, 0, kU}, 0});
    w.set_options(options());
    w.start();
    const Real imbalance = run_until_free(w);
    EXPECT_NEAR(w.store().v[0].z, (1 + e) * kU, 1e-3 * (1 + e) * kU) << "e = " << e;
    EXPECT_LE(imbalance, 1e-9);
    EXPECT_NEAR(w.walls()[0].plane.point.z, 0.1 - kRadius - 1e-4 + kU * w.time(), 1e-12);
  }
}

TEST(MovingBodies, PrescribedBoxLaunchesASphereAtOnePlusEU) {
  for (const Real e : {1.0, 0.5}) {
    sim::World w;
    prepare(w, e);
    // A plate below the sphere (its top face 1e-4 under the sphere), moving up at u.
    sim::BodyInit plate;
    plate.shape = 1;
    plate.x = {0, 0, 0.1 - kRadius - 1e-4 - 0.011};
    plate.v = {0, 0, kU};
    plate.motion = integration::Motion::Velocity;
    w.add_body(plate);
    w.set_options(options());
    w.start();
    run_until_free(w);
    EXPECT_NEAR(w.store().v[0].z, (1 + e) * kU, 1e-3 * (1 + e) * kU) << "e = " << e;
    EXPECT_EQ(w.store().v[1].z, kU); // the prescribed body keeps its velocity
  }
}
