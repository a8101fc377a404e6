// Elastic Hertz impacts against the closed form (Johnson, Contact Mechanics §11.4): for
// F = K δ^{3/2} (K = k_H √R_c), effective mass m and approach speed v₀,
//   δ_max = (5 m v₀² / (4 K))^{2/5},   F_max = K δ_max^{3/2},
//   t_c = 2 (δ_max / v₀) ∫₀¹ (1 − x^{5/2})^{−1/2} dx = (4/5) B(2/5, 1/2) δ_max / v₀.
// Sphere–sphere (R_c = R, m = M/2) and sphere–wall (R_c = 2R, m = M); tolerance 1 %.

#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

#include "polydem/laws/normal.hpp"
#include "world_builders.hpp"

using namespace polydem;
using namespace polydem::verification;

namespace {

struct Measured {
  Real max_overlap = 0, max_force = 0, contact_time = 0, rebound_speed = 0;
};

Real beta_fn(Real a, Real b) { return std::tgamma(a) * std::tgamma(b) / std::tgamma(a + b); }

struct Theory {
  Real max_overlap, max_force, contact_time;
};

Theory theory(Real k, Real m, Real v0) {
  const Real d = std::pow(5 * m * v0 * v0 / (4 * k), 0.4);
  return {d, k * std::pow(d, 1.5), 0.8 * beta_fn(0.4, 0.5) * d / v0};
}

/// Runs until the bodies separate; particle 0 is the one observed (approaching along +x or −z).
Measured run(sim::World &w, Real radius, int other, bool wall) {
  Measured m;
  bool touched = false;
  int steps_in_contact = 0;
  for (int s = 0; s < 200000; ++s) {
    w.step();
    const auto &st = w.store();
    // δ = r − z on the floor z = 0; δ = 2r − |x₁ − x₀| between two spheres.
    const Real overlap = wall ? radius - st.x[0].z : 2 * radius - norm(st.x[other] - st.x[0]);
    if (w.contacts() > 0) {
      touched = true;
      ++steps_in_contact;
      m.max_overlap = std::max(m.max_overlap, overlap);
      m.max_force = std::max(m.max_force, norm(st.force[0]));
    } else if (touched) {
      m.rebound_speed = norm(st.v[0]);
      break;
    }
  }
  m.contact_time = steps_in_contact * w.options().dt;
  ::testing::Test::RecordProperty("measured", fmt::format("{:.6g} {:.6g} {:.6g} {:.6g}", m.max_overlap, m.max_force,
                                                          m.contact_time, m.rebound_speed));
  return m;
}

} // namespace

TEST(HertzImpactVerification, SphereSphereMatchesClosedForm) {
  const Real r = 0.01, v0 = 0.5;
  sim::World w;
  w.add_material(granite());
  w.add_shape(sphere(r));
  w.add_body({0, 0, 1, {-r - 1e-5, 0, 0}, Quat::identity(), {v0 / 2, 0, 0}});
  w.add_body({0, 0, 1, {r + 1e-5, 0, 0}, Quat::identity(), {-v0 / 2, 0, 0}});
  w.set_options(options(2e-8, 1e-3));
  w.start();
  const Real mass = w.store().mass[0];
  const Real k = w.pair_law(0, 0).k_hertz * std::sqrt(r); // R_c = R
  const Theory th = theory(k, mass / 2, v0);
  const Measured m = run(w, r, 1, false);
  ::testing::Test::RecordProperty("theory",
                                  fmt::format("{:.6g} {:.6g} {:.6g}", th.max_overlap, th.max_force, th.contact_time));
  EXPECT_NEAR(m.max_overlap, th.max_overlap, 0.01 * th.max_overlap);
  EXPECT_NEAR(m.max_force, th.max_force, 0.01 * th.max_force);
  EXPECT_NEAR(m.contact_time, th.contact_time, 0.01 * th.contact_time);
  EXPECT_NEAR(m.rebound_speed, v0 / 2, 0.01 * v0 / 2); // elastic
}

TEST(HertzImpactVerification, SphereWallMatchesClosedForm) {
  const Real r = 0.01, v0 = 0.5;
  sim::World w;
  w.add_material(granite());
  w.add_shape(sphere(r));
  w.add_body({0, 0, 1, {0, 0, r + 1e-5}, Quat::identity(), {0, 0, -v0}});
  w.add_wall({"floor", {{0, 0, 0}, {0, 0, 1}, 0}, {0, 0, 0}, 0});
  w.set_options(options(2e-8, 1e-3));
  w.start();
  const Real mass = w.store().mass[0];
  const Real k = w.pair_law(0, 0).k_hertz * std::sqrt(2 * r); // R_c = 2R
  const Theory th = theory(k, mass, v0);
  const Measured m = run(w, r, 0, true);
  EXPECT_NEAR(m.max_overlap, th.max_overlap, 0.01 * th.max_overlap);
  EXPECT_NEAR(m.max_force, th.max_force, 0.01 * th.max_force);
  EXPECT_NEAR(m.contact_time, th.contact_time, 0.01 * th.contact_time);
  EXPECT_NEAR(m.rebound_speed, v0, 0.01 * v0);
}
