// Invariant (DESIGN.md §7): the fast detector (pruned, warm-started from per-pair caches) and the
// brute-force reference detector give the same feature contacts bit for bit, so a full run does
// not depend on which one is used. 200 Voronoi stones (8 shapes, equivalent diameter 20 mm, random
// orientations, velocities and spins; two staggered layers thrown at the floor) collide and
// settle under gravity on a floor wall, in a box periodic in x and y, with friction (μ = 0.5) and
// restitution damping (e = 0.5) on. The run is made twice — Options::reference_detector false and
// true — and every particle's x, q, v and ω is compared every 100 steps. Tolerance: none, the
// doubles must be bitwise equal (memcmp), as must the contact counts.
// The reference detector costs ~40 µs per near pair and step, so the CI-size test starts from the
// heap 0.1 s after the throw (reached with the fast detector; both compared runs start from that
// state with an empty contact history) and compares 800 steps with ~140 contacts standing and a
// few hundred forming; the `long` test compares 4000 steps from the throw itself. Either must see
// many contacts (checked), or the comparison would prove nothing.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "polydem/core/timer.hpp"
#include "random_pose.hpp"
#include "world_builders.hpp"

using namespace polydem;
using namespace polydem::verification;

namespace {

constexpr int kStones = 200, kShapes = 8, kEvery = 100;
constexpr Real kDiameter = 0.02; ///< equivalent diameter (m)

struct Trajectory {
  std::vector<Vec3> x, v, omega;
  std::vector<Quat> q;
  std::vector<int> contacts; ///< force-bearing contacts at each sample
  long formed = 0;           ///< contacts (history entries) that formed during the run
  double seconds = 0;
};

void sample(const sim::World &w, Trajectory &t) {
  const auto &s = w.store();
  for (int i = 0; i < s.n_owned(); ++i) {
    t.x.push_back(s.x[i]);
    t.q.push_back(s.q[i]);
    t.v.push_back(s.v[i]);
    t.omega.push_back(s.omega[i]);
  }
  t.contacts.push_back(w.contacts());
}

/// A soft rock (G = 100 MPa) so that a contact lasts ~40 steps of 10 µs at these speeds.
laws::Material soft_rock() { return {"soft rock", 2600, 1e8, 0.25, 0.5, 0.5}; }

std::vector<geometry::ShapeTemplate> stones() {
  geometry::VoronoiOptions vo;
  vo.seed = 7;
  vo.count = kShapes;
  std::vector<geometry::ShapeTemplate> out;
  for (const geometry::ShapeTemplate &t : geometry::voronoi_shapes(vo)) {
    geometry::ConvexCore core = t.core;
    for (Vec3 &p : core.vertices) p = kDiameter * p;
    out.push_back(geometry::make_template("stone", core, kDiameter * t.radius));
  }
  return out;
}

struct Scene {
  std::vector<geometry::ShapeTemplate> shapes;
  std::vector<sim::BodyInit> bodies;
  Box box;
};

std::unique_ptr<sim::World> make_world(const Scene &s, bool reference) {
  auto w = std::make_unique<sim::World>();
  w->add_material(soft_rock());
  for (const geometry::ShapeTemplate &t : s.shapes) w->add_shape(t);
  for (const sim::BodyInit &b : s.bodies) w->add_body(b);
  w->add_wall({"floor", {{0, 0, 0}, {0, 0, 1}, 0}, {0, 0, 0}, 0});
  sim::Options o = options(1e-5, 1e-3, {0, 0, -9.81}, s.box);
  o.reference_detector = reference;
  w->set_options(o);
  w->start();
  return w;
}

/// Two staggered 10 × 10 layers, spacing just above every stone's bounding diameter; the lower
/// layer is thrown at the floor at 0.5 m/s, the upper one at it at 1 m/s, every stone with a
/// random velocity of 0.5 m/s and spin of 20 rad/s besides.
Scene thrown_layers() {
  Scene s;
  s.shapes = stones();
  Real reach = 0; // the largest bounding radius
  for (const geometry::ShapeTemplate &t : s.shapes) reach = std::max(reach, t.bounding_radius);
  const Real spacing = Real(2.02) * reach, side = 10 * spacing;
  s.box = {{0, 0, 0}, {side, side, 1}, {true, true, false}};
  test::Rng rng(2024);
  for (int k = 0; k < kStones; ++k) {
    const int layer = k / 100, i = k % 10, j = (k / 10) % 10;
    const Real stagger = layer == 0 ? Real(0.25) : Real(0.75);
    sim::BodyInit b;
    b.shape = k % kShapes;
    b.x = {spacing * (stagger + i), spacing * (stagger + j), reach + Real(2e-4) + Real(0.68) * spacing * layer};
    b.q = test::random_rotation(rng);
    b.v = Real(0.5) * test::random_unit(rng) + Vec3{0, 0, layer == 0 ? Real(-0.5) : Real(-1)};
    b.omega = 20 * test::random_unit(rng);
    s.bodies.push_back(b);
  }
  return s;
}

/// The layers after `steps` steps (fast detector): a colliding, settling heap, taken up as the
/// initial state of the compared runs (their contact history starts empty, the same in both).
Scene heap_after(int steps) {
  Scene s = thrown_layers();
  auto w = make_world(s, false);
  for (int k = 0; k < steps; ++k) w->step();
  const auto &st = w->store();
  for (int i = 0; i < st.n_owned(); ++i) {
    sim::BodyInit &b = s.bodies[st.gid[i]];
    b.x = st.x[i];
    b.q = st.q[i];
    b.v = st.v[i];
    b.omega = st.omega[i];
  }
  return s;
}

Trajectory run(const Scene &setup, int steps, bool reference) {
  Stopwatch clock;
  auto w = make_world(setup, reference);
  Trajectory t;
  sample(*w, t);
  for (int s = 1; s <= steps; ++s) {
    w->step();
    const auto &states = w->history().states();
    t.formed += std::count_if(states.begin(), states.end(), [](const auto &c) { return c.age == 1; });
    if (s % kEvery == 0) sample(*w, t);
  }
  t.seconds = clock.lap();
  return t;
}

template <class T> bool same_bits(const std::vector<T> &a, const std::vector<T> &b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

/// The first sample and particle where two trajectories differ, for the failure message.
std::string first_difference(const Trajectory &a, const Trajectory &b) {
  for (std::size_t k = 0; k < a.x.size() && k < b.x.size(); ++k)
    if (std::memcmp(&a.x[k], &b.x[k], sizeof(Vec3)) || std::memcmp(&a.q[k], &b.q[k], sizeof(Quat)) ||
        std::memcmp(&a.v[k], &b.v[k], sizeof(Vec3)) || std::memcmp(&a.omega[k], &b.omega[k], sizeof(Vec3)))
      return fmt::format("step {}, particle {}: x ({}, {}, {}) vs ({}, {}, {})", (k / kStones) * kEvery, k % kStones,
                         a.x[k].x, a.x[k].y, a.x[k].z, b.x[k].x, b.x[k].y, b.x[k].z);
  return "none";
}

/// Runs the scene with both detectors and expects bitwise-identical trajectories with many contacts.
void expect_identical_runs(const Scene &scene, int steps, int min_contacts, long min_formed) {
  const Trajectory fast = run(scene, steps, false), ref = run(scene, steps, true);
  ::testing::Test::RecordProperty("seconds", fmt::format("fast {:.2f}, reference {:.2f}", fast.seconds, ref.seconds));
  ::testing::Test::RecordProperty(
      "contacts", fmt::format("per sample {}; formed during the run {}", fmt::join(fast.contacts, " "), fast.formed));
  EXPECT_GE(*std::max_element(fast.contacts.begin(), fast.contacts.end()), min_contacts);
  EXPECT_GE(fast.formed, min_formed);
  EXPECT_EQ(fast.contacts, ref.contacts);
  EXPECT_EQ(fast.formed, ref.formed);
  EXPECT_TRUE(same_bits(fast.x, ref.x)) << first_difference(fast, ref);
  EXPECT_TRUE(same_bits(fast.q, ref.q));
  EXPECT_TRUE(same_bits(fast.v, ref.v));
  EXPECT_TRUE(same_bits(fast.omega, ref.omega));
}

} // namespace

// CI size: the heap 0.1 s after the throw (~140 contacts), 800 steps with each detector.
TEST(DetectorEquivalenceVerification, FastAndReferenceRunsAreBitwiseIdentical) {
  expect_identical_runs(heap_after(10000), 800, 120, 200);
}

// Label long: from the throw itself, 4000 steps with each detector (contacts form from none).
TEST(LongDetectorEquivalenceVerification, ThrownLayersBitwiseIdentical) {
  expect_identical_runs(thrown_layers(), 4000, 40, 600);
}
