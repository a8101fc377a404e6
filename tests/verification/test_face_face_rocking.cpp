// An elastic (e = 1), frictionless (μ = 0) sphero-cube (core edge 20 mm, r = 2 mm, granite)
// rocking on a floor: set down face-down at rest on its static overlap with a spin ω₀ about x, it
// rocks from one bottom edge to the other. Nothing dissipates and nothing drives it, so its energy
// E = ½mv² + ½ω·Iω + m g z + U (U = World::elastic_energy()) must stay at E₀ up to the
// integrator's bounded error and the jumps of U where contacts change.
//
// It guards the face–face rule's continuity (docs/theory.md §10, label long, not in CI: 6 × 10⁶
// steps). The area rule that came before it weighted each corner by its share of the polygon's
// area, so when the lifting edge's corners left, the hinge corners' force jumped ~2.4× and back
// when they landed: no potential, and the rocking gained energy every cycle — measured
// (2026-12-15, dt = 2e-7 s, 0.4 s) with ω₀ = 0.2, 0.5, 1 rad/s (initial rotational energy 6.6e-9,
// 4.2e-8, 1.7e-7 J) gains of 2.2e-8, 5.2e-7, 2.2e-6 J, the cube ending up hopping. The pressure
// patch (the overlap polygon cut at δ = 0, its forces the exact gradient of its energy, blended
// into the corners' own laws by the faces' angle and the patch's share of the polygon) keeps the
// energy to 1e-14 / 1e-12 / 1e-11 J over the same 0.4 s. Bound: a gain below 10 % of the initial
// rotational energy.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "world_builders.hpp"

using namespace polydem;
using namespace polydem::verification;

namespace {

Real energy_gain(Real omega0, Real &initial_rotation) {
  sim::World w;
  w.add_material(granite(0.0, 1.0));
  w.add_shape(cube(0.02, 0.002));
  w.add_wall({"floor", {{0, 0, 0}, {0, 0, 1}, 0}, {0, 0, 0}, 0});
  w.set_options(options(2e-7, 1e-3, {0, 0, -9.81}, {{-1, -1, -1}, {1, 1, 1}, {}}));
  sim::BodyInit b{0, 0, 1, {0, 0, 0.012 - 1e-7}};
  b.omega = {omega0, 0, 0};
  w.add_body(b);
  w.start();
  const auto energy = [&] {
    return w.kinetic_translational() + w.kinetic_rotational() + w.elastic_energy() +
           w.store().mass[0] * 9.81 * w.store().x[0].z;
  };
  const Real e0 = energy();
  initial_rotation = w.kinetic_rotational();
  Real gain = 0;
  for (int s = 1; s <= 2000000; ++s) {
    w.step();
    if (s % 1000 == 0) gain = std::max(gain, energy() - e0);
  }
  return gain;
}

} // namespace

TEST(LongFaceFaceRocking, AnElasticCubeRockingOnAFloorGainsNoEnergy) {
  for (const Real omega0 : {0.2, 0.5, 1.0}) {
    Real rotation = 0;
    const Real gain = energy_gain(omega0, rotation);
    ::testing::Test::RecordProperty(fmt::format("gain_at_{}", omega0),
                                    fmt::format("{:.3g} J of {:.3g}", gain, rotation));
    EXPECT_LT(gain, 0.1 * rotation) << "omega0 " << omega0;
  }
}
