// Energy and momentum of a frictionless (μ = 0), elastic (e = 1: no damping) gas of 500
// sphero-polyhedra — 490 Voronoi stones of 20 mm equivalent diameter (the 8 most compact of 16
// shapes) and 10 sphero-bricks 14 × 10 × 8 mm (r = 1 mm) — with random orientations, velocities
// (0.5 m/s) and spins (20 rad/s), in a fully periodic box at packing fraction 0.12 (granite,
// Δt = 0.5 µs; a collision lasts ~180 steps; ~500 feature contacts form in the 1e5 steps).
// Closed forms / invariants:
//   • total linear momentum P = Σ m v: every pair force enters both bodies with opposite signs and
//     there is no external force, so P is conserved to round-off: |P(t) − P(0)| ≤ 1e-12 Σ m|v|.
//   • total energy E = Σ ½ m v² + Σ ½ ω·Iω + U, U the elastic energy of the contacts,
//     U = Σ (2/5) K δ^{5/2} (K = k_H √R_c; face–face Σ_k w_k (2/5) K δ_k^{5/2} with the patch's
//     R_c; World::elastic_energy()). The undamped Hertz force is −dU/dδ at fixed R_c, so velocity
//     Verlet with the symplectic rotor conserves E up to a bounded error while R_c and the set of
//     contacts stay put. Angular momentum is not conserved in a periodic box and is not tested.
// The force law is discontinuous where a contact changes feature type mid-collision: R_c changes
// at fixed δ (vertex–face 2ρ ↔ vertex–edge √2ρ ↔ edge–edge 2ρ, the curvature of the dilated
// surface jumps between plane and cylinder), so U jumps by ~16 % of its value. (A second kind —
// a feature pair within the detector's tolerance α of a normal-cone boundary reported besides
// the exact closest pair — is gone since the detectors drop contacts accepted only through α
// outside face–face contacts; it gave a drift of 7.3e-4.) Steps where the features of a pair's
// contacts change while the pair stays in contact are flagged (from World::feature_keys(), not
// the history, which keys a pair touching at one point by the pair) and their energy changes
// summed as "jumps". Tolerances:
//   • E itself drifts by ≤ 1e-4 E₀ over the 1e5 steps (the engine's target; measured 7.8e-5,
//     of which −7.8e-5 from the jumps in 14 steps);
//   • E less the jumps drifts by ≤ 1e-5 E₀ (a contact's onset or end inside a step leaves an
//     error ~U(v Δt) ~ 1e-8 E₀; ~1e3 of them random-walk to ~1e-7, measured 4e-7); no unflagged
//     step changes E by more than 1e-6 E₀ (onset at δ₁ ≤ 2 m/s · Δt: U(δ₁) ≤ 6e-7 E₀; measured
//     8e-8); P as above (measured 6e-17); ≥ 300 contacts form (measured 490). An inconsistent
//     force and U, a missing half kick or a torque error shows as changes ~U ~ 1e-3 E₀ within
//     collisions and fails these bounds (U scaled by 1.25 gives unflagged steps of 1e-5 E₀).
// World::elastic_energy() itself is checked against (2/5) K δ^{5/2} for a sphere pair and a
// face–face contact (ElasticEnergyMatchesHertzPotential, 1e-9 relative).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include <fmt/format.h>

#include "polydem/core/timer.hpp"
#include "random_pose.hpp"
#include "world_builders.hpp"

using namespace polydem;
using namespace polydem::verification;

namespace {

constexpr Real kDiameter = 0.02; ///< stones' equivalent diameter (m)
constexpr int kStoneShapes = 8;

struct Gas {
  int particles = 500, boxes = 10; ///< of which sphero-boxes
  Real packing = 0.12;             ///< solid volume fraction
  Real speed = 0.5, spin = 20;     ///< m/s, rad/s
  Real dt = 5e-7, skin = 2e-3;
  Real parallel_tol = 1e-2; ///< the detector's angular tolerance α (rad)
  std::uint64_t seed = 1;
};

std::unique_ptr<sim::World> make_gas(const Gas &g) {
  auto w = std::make_unique<sim::World>();
  w->add_material(granite(0, 1));
  // The kStoneShapes most compact (smallest bounding radius) of twice as many Voronoi stones.
  geometry::VoronoiOptions vo;
  vo.seed = 7;
  vo.count = 2 * kStoneShapes;
  std::vector<geometry::ShapeTemplate> stones = geometry::voronoi_shapes(vo);
  std::stable_sort(stones.begin(), stones.end(),
                   [](const auto &a, const auto &b) { return a.bounding_radius < b.bounding_radius; });
  stones.resize(kStoneShapes);
  Real reach = 0;
  for (const geometry::ShapeTemplate &t : stones) {
    geometry::ConvexCore core = t.core;
    for (Vec3 &p : core.vertices) p = kDiameter * p;
    reach = std::max(
        reach, w->shape(w->add_shape(geometry::make_template("stone", core, kDiameter * t.radius))).bounding_radius);
  }
  const int box_shape = w->add_shape(geometry::make_template("brick", geometry::box_core(0.014, 0.010, 0.008), 1e-3));
  reach = std::max(reach, w->shape(box_shape).bounding_radius);
  std::vector<int> shapes;
  Real volume = 0;
  for (int k = 0; k < g.particles; ++k) {
    const int s = k % (g.particles / g.boxes) == 0 ? box_shape : k % kStoneShapes; // boxes spread out
    shapes.push_back(s);
    volume += w->shape(s).mass.volume;
  }
  const Real side = std::cbrt(volume / g.packing);
  const int per_side = static_cast<int>(std::ceil(std::cbrt(Real(g.particles))));
  const Real spacing = side / per_side;
  POLYDEM_VERIFY(spacing > 2 * reach, fmt::format("lattice spacing {} below 2 x bounding radius {}", spacing, reach));
  test::Rng rng(g.seed);
  Vec3 p_sum{0, 0, 0};
  Real mass = 0;
  std::vector<sim::BodyInit> bodies;
  for (int k = 0; k < g.particles; ++k) {
    sim::BodyInit b;
    b.shape = shapes[k];
    b.x = {spacing * (Real(0.5) + k % per_side), spacing * (Real(0.5) + (k / per_side) % per_side),
           spacing * (Real(0.5) + k / (per_side * per_side))};
    b.q = test::random_rotation(rng);
    b.v = g.speed * test::random_unit(rng);
    b.omega = g.spin * test::random_unit(rng);
    const Real m = w->shape(b.shape).mass.volume; // density is uniform
    p_sum += m * b.v;
    mass += m;
    bodies.push_back(b);
  }
  for (sim::BodyInit &b : bodies) {
    b.v -= p_sum / mass; // zero total momentum
    w->add_body(b);
  }
  sim::Options o = options(g.dt, g.skin, {0, 0, 0}, {{0, 0, 0}, {side, side, side}, {true, true, true}});
  o.parallel_tol = g.parallel_tol;
  w->set_options(o);
  w->start();
  return w;
}

Real total_energy(const sim::World &w) {
  return w.kinetic_translational() + w.kinetic_rotational() + w.elastic_energy();
}

Vec3 momentum(const sim::World &w) {
  Vec3 p{0, 0, 0};
  for (int i = 0; i < w.store().n_owned(); ++i) p += w.store().mass[i] * w.store().v[i];
  return p;
}

Real momentum_scale(const sim::World &w) {
  Real s = 0;
  for (int i = 0; i < w.store().n_owned(); ++i) s += w.store().mass[i] * norm(w.store().v[i]);
  return s;
}

/// True when some pair had contacts before and after the step but not the same ones (keys sorted).
bool contact_set_changed(const std::vector<interactions::ContactKey> &before,
                         const std::vector<interactions::ContactKey> &after) {
  const auto pair_of = [](const interactions::ContactKey &k) { return std::pair(k.gid_a, k.gid_b); };
  std::size_t i = 0, j = 0;
  while (i < before.size() && j < after.size()) {
    const auto pb = pair_of(before[i]), pa = pair_of(after[j]);
    if (pb < pa) {
      while (i < before.size() && pair_of(before[i]) == pb) ++i;
    } else if (pa < pb) {
      while (j < after.size() && pair_of(after[j]) == pa) ++j;
    } else {
      for (; i < before.size() && j < after.size() && pair_of(before[i]) == pb && pair_of(after[j]) == pb; ++i, ++j)
        if (!(before[i] == after[j])) return true;
      if ((i < before.size() && pair_of(before[i]) == pb) || (j < after.size() && pair_of(after[j]) == pb)) return true;
    }
  }
  return false;
}

struct Record {
  Real drift = 0;           ///< max |E − E₀| / E₀
  Real smooth_drift = 0;    ///< max |E − E₀ − jumps| / E₀
  Real max_smooth_step = 0; ///< max |ΔE| / E₀ over unflagged steps
  Real jumps = 0;           ///< Σ ΔE / E₀ over flagged steps
  int flagged = 0;          ///< steps where a pair's contact set changed in contact
  long formed = 0;          ///< feature contacts that formed
  Real momentum = 0;        ///< max |P − P₀| / Σ m|v|
  double seconds = 0;
};

Record run_gas(const Gas &g, long steps) {
  Stopwatch clock;
  auto w = make_gas(g);
  const Real e0 = total_energy(*w), p_scale = momentum_scale(*w);
  const Vec3 p0 = momentum(*w);
  Record r;
  Real e_prev = e0;
  std::vector<interactions::ContactKey> keys = w->feature_keys();
  for (long s = 1; s <= steps; ++s) {
    w->step();
    const Real e = total_energy(*w), de = (e - e_prev) / e0;
    e_prev = e;
    if (contact_set_changed(keys, w->feature_keys())) {
      r.jumps += de;
      ++r.flagged;
    } else {
      r.max_smooth_step = std::max(r.max_smooth_step, std::abs(de));
    }
    keys = w->feature_keys();
    for (const interactions::ContactState &c : w->history().states()) r.formed += c.age == 1;
    r.drift = std::max(r.drift, std::abs(e - e0) / e0);
    r.smooth_drift = std::max(r.smooth_drift, std::abs((e - e0) / e0 - r.jumps));
    r.momentum = std::max(r.momentum, norm(momentum(*w) - p0) / p_scale);
  }
  r.seconds = clock.lap();
  ::testing::Test::RecordProperty(
      "measured",
      fmt::format("drift {:.3g}, smooth drift {:.3g}, max smooth step {:.3g}, jumps {:.3g} in {} steps, "
                  "{} contacts formed, momentum {:.3g}, {:.1f} s",
                  r.drift, r.smooth_drift, r.max_smooth_step, r.jumps, r.flagged, r.formed, r.momentum, r.seconds));
  return r;
}

} // namespace

TEST(EnergyConservationVerification, PeriodicGasConservesEnergyAndMomentum) {
  const Record r = run_gas(Gas{}, 100000);
  EXPECT_GE(r.formed, 300) << "the gas must collide";
  EXPECT_LE(r.drift, 1e-4) << "jumps at contact-set changes: " << r.jumps << " in " << r.flagged << " steps";
  EXPECT_LE(r.smooth_drift, 1e-5);
  EXPECT_LE(r.max_smooth_step, 1e-6);
  EXPECT_LE(r.momentum, 1e-12);
}

// World::elastic_energy() against U = (2/5) K δ^{5/2}: two spheres (R_c = R) and a sphero-cube
// face down on a wall (face–face, R_c = √(A/π) with A = a², Σ w_k = 1); 1e-9 relative (δ from
// coordinates, see test_face_face.cpp).
TEST(EnergyConservationVerification, ElasticEnergyMatchesHertzPotential) {
  const Real r = 0.01, overlap = 2e-5, k_hertz = laws::mix(granite(), granite()).k_hertz;
  sim::World spheres;
  spheres.add_material(granite());
  spheres.add_shape(sphere(r));
  spheres.add_body({0, 0, 1, {0, 0, 0}});
  spheres.add_body({0, 0, 1, {2 * r - overlap, 0, 0}});
  spheres.set_options(options(1e-6, 1e-3));
  spheres.start();
  const Real u_spheres = Real(0.4) * k_hertz * std::sqrt(r) * std::pow(overlap, Real(2.5));
  EXPECT_NEAR(spheres.elastic_energy(), u_spheres, 1e-9 * u_spheres);

  const Real a = 0.02, rho = 1e-3;
  sim::World block;
  block.add_material(granite());
  block.add_shape(cube(a, rho));
  block.add_body({0, 0, 1, {0, 0, a / 2 + rho - overlap}, quat_from_axis_angle({0, 0, 1}, 0.3)});
  block.add_wall({"floor", {{0, 0, 0}, {0, 0, 1}, 0}, {0, 0, 0}, 0});
  block.set_options(options(1e-6, 1e-3));
  block.start();
  const Real u_block =
      Real(0.4) * k_hertz * std::sqrt(a / std::sqrt(std::numbers::pi_v<Real>)) * std::pow(overlap, Real(2.5));
  EXPECT_NEAR(block.elastic_energy(), u_block, 1e-9 * u_block);
}
