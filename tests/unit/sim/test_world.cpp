// sim::World: storage-order independence (the canonical force order, bitwise), a pair across a
// periodic boundary against its mirror image and the same pair inside the box, momentum.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "polydem/bench/pose_pairs.hpp"
#include "polydem/contact/detector.hpp"
#include "polydem/contact/packed_core.hpp"
#include "polydem/contact/wall_detector.hpp"
#include "polydem/geometry/factories.hpp"
#include "polydem/geometry/voronoi.hpp"
#include "polydem/sim/setup.hpp"
#include "polydem/sim/world.hpp"
#include "random_pose.hpp"
#include "world_test_util.hpp"

using namespace polydem;
using integration::Motion;

namespace {

using namespace polydem::test;

// ---------------------------------------------------------------------------------------------------
// Storage-order independence

struct Stones {
  std::vector<geometry::ShapeTemplate> shapes;
  std::vector<sim::BodyInit> bodies; ///< body k has gid k
  Box box;
};

/// 30 stones deposited in a box periodic in x and y over a floor: each the lowest of 40 candidates
/// placed from 20 µm into to 100 µm away from an earlier stone (or the floor), overlaps with the
/// others at most 25 µm. They move down at 40·z m/s (the pile is squeezed onto the floor) plus
/// random velocities and spins: they collide at once and keep several contacts each.
Stones make_stones() {
  Stones s;
  s.shapes = stones(6, 0.02);
  s.box = {{0, 0, 0}, {0.09, 0.09, 0.3}, {true, true, false}};
  std::vector<contact::PackedCore> packed;
  for (const auto &t : s.shapes) packed.emplace_back(t.core, t.radius);
  constexpr Real kMaxOverlap = 2.5e-5; // initial overlaps up to 25 µm (ρ = 1 mm): mild repulsion
  const contact::DetectorOptions det;
  contact::FeatureContact buf[contact::kMaxPairContacts];
  contact::ContactBuffer out{buf, contact::kMaxPairContacts, 0, contact::DetectStatus::Ok};
  const Vec3 l = s.box.length();
  test::Rng rng(77);
  const auto touching = [&](int shape_a, const contact::Pose &pa, int shape_b, contact::Pose pb, Real margin) {
    Vec3 d = pb.x - pa.x; // nearest image in x, y
    d = {d.x - l.x * std::round(d.x / l.x), d.y - l.y * std::round(d.y / l.y), d.z};
    pb.x = pa.x + d;
    const Real reach = s.shapes[shape_a].bounding_radius + s.shapes[shape_b].bounding_radius + margin;
    if (norm(d) >= reach) return false;
    return bench::core_distance(packed[shape_a].view(), pa, packed[shape_b].view(), pb) <
           s.shapes[shape_a].radius + s.shapes[shape_b].radius + margin;
  };
  // A candidate pose for a new stone: on the floor, or next to a random earlier stone.
  const auto candidate = [&](int shape, const std::vector<contact::Pose> &poses, const std::vector<int> &shape_of,
                             contact::Pose &p) {
    const contact::CoreView view = packed[shape].view();
    p = {{0, 0, 0}, test::random_rotation(rng), 1};
    const Real gap = test::uniform(rng, -2e-5, 1e-4); // < 0: overlapping the parent
    if (poses.empty() || test::uniform(rng, 0, 1) < 0.1) {
      p.x = {test::uniform(rng, 0, l.x), test::uniform(rng, 0, l.y), 0.05};
      Real lo = 0, hi = 0.05; // the lowest height `gap` above the floor (a wall dilated by `gap`)
      for (int it = 0; it < 50; ++it) {
        p.x.z = 0.5 * (lo + hi);
        contact::detect_wall(view, p, {{0, 0, 0}, {0, 0, 1}, gap}, det, out);
        (out.count > 0 || out.status != contact::DetectStatus::Ok ? lo : hi) = p.x.z;
      }
      p.x.z = hi;
    } else {
      const int parent = static_cast<int>(test::uniform(rng, 0, static_cast<Real>(poses.size()) - 1e-9));
      const int ps = shape_of[parent];
      p = bench::place_at_distance(packed[ps].view(), poses[parent], view, p, {0, 0, 0}, test::random_unit(rng),
                                   s.shapes[ps].radius + s.shapes[shape].radius + gap,
                                   s.shapes[ps].bounding_radius + s.shapes[shape].bounding_radius);
      p.x = {p.x.x - l.x * std::floor(p.x.x / l.x), p.x.y - l.y * std::floor(p.x.y / l.y), p.x.z};
      if (p.x.x >= l.x || p.x.y >= l.y) return false;
    }
    contact::detect_wall(view, p, {{0, 0, 0}, {0, 0, 1}, -kMaxOverlap}, det, out);
    if (out.count > 0 || out.status != contact::DetectStatus::Ok) return false;
    for (size_t j = 0; j < poses.size(); ++j)
      if (touching(shape_of[j], poses[j], shape, p, -kMaxOverlap)) return false;
    return true;
  };
  // Deposition: of 40 candidates, the lowest; the pile is dense, each stone near several.
  std::vector<contact::Pose> poses;
  std::vector<int> shape_of;
  while (poses.size() < 30) {
    const int shape = static_cast<int>(poses.size() % s.shapes.size());
    contact::Pose best{{0, 0, 1e9}, Quat::identity(), 1}, p;
    for (int c = 0; c < 40; ++c)
      if (candidate(shape, poses, shape_of, p) && p.x.z < best.x.z) best = p;
    if (best.x.z > 0.2) continue;
    poses.push_back(best);
    shape_of.push_back(shape);
  }
  for (size_t k = 0; k < poses.size(); ++k) {
    sim::BodyInit b;
    b.shape = shape_of[k];
    b.x = poses[k].x;
    b.q = poses[k].q;
    b.v = Vec3{0, 0, -40 * b.x.z} + test::random_in_ball(rng, 0.5); // the pile is compressed onto the floor
    b.omega = test::random_in_ball(rng, 60);
    b.gid = static_cast<Gid>(k);
    s.bodies.push_back(b);
  }
  return s;
}

std::unique_ptr<sim::World> stone_world(const Stones &s, const std::vector<int> &order, Real dt) {
  auto w = std::make_unique<sim::World>();
  w->add_material(granite(0.5, 0.5));
  for (const auto &t : s.shapes) w->add_shape(t);
  for (const int k : order) w->add_body(s.bodies[k]);
  w->add_wall({"floor", {{0, 0, 0}, {0, 0, 1}, 0}, {0, 0, 0}, 0});
  w->set_options(options(dt, 2e-3, s.box, {0, 0, -3000})); // ~300 g: the pile packs within 500 steps
  return w;
}

TEST(WorldOrder, StateAfter500StepsIsBitwiseIndependentOfStorageOrder) {
  const Stones s = make_stones();
  std::vector<int> forward(s.bodies.size()), shuffled(s.bodies.size());
  std::iota(forward.begin(), forward.end(), 0);
  shuffled = forward;
  test::Rng rng(5);
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  std::reverse(shuffled.begin(), shuffled.begin() + 10);
  Real dt = 0;
  {
    const auto probe = stone_world(s, forward, 1);
    dt = 0.3 * sim::critical_time_step(*probe).critical;
  }
  auto a = stone_world(s, forward, dt), b = stone_world(s, shuffled, dt);
  a->start();
  b->start();
  int moved_index = 0;
  for (Gid g = 0; g < 30; ++g) moved_index += a->store().index_of(g) != b->store().index_of(g);
  ASSERT_GT(moved_index, 25) << "the two orders must give different local indices";

  int max_contacts = 0, wall_contacts = 0, across = 0, multi = 0;
  const Vec3 l = s.box.length();
  for (int step = 0; step < 500; ++step) {
    a->step();
    b->step();
    max_contacts = std::max(max_contacts, a->contacts());
    std::vector<int> per_body(30, 0);
    for (const auto &k : a->history().keys()) {
      if (k.gid_a < 0) {
        ++wall_contacts;
        continue;
      }
      ++per_body[k.gid_a];
      ++per_body[k.gid_b];
      const Vec3 d = a->store().x[a->store().index_of(k.gid_b)] - a->store().x[a->store().index_of(k.gid_a)];
      across += std::abs(d.x) > l.x / 2 || std::abs(d.y) > l.y / 2;
    }
    multi += *std::max_element(per_body.begin(), per_body.end()) >= 3;
  }
  // The comparison has teeth: many contacts, some through the periodic boundary, some on the
  // floor, and bodies with three or more contacts at once (where the summation order matters).
  EXPECT_GE(max_contacts, 15);
  EXPECT_GT(wall_contacts, 0);
  EXPECT_GT(across, 0);
  EXPECT_GT(multi, 50);

  const auto &sa = a->store(), &sb = b->store();
  ASSERT_EQ(sa.n_owned(), sb.n_owned());
  int differ = 0;
  for (Gid g = 0; g < 30; ++g) {
    const int i = sa.index_of(g), j = sb.index_of(g);
    ASSERT_GE(i, 0);
    ASSERT_GE(j, 0);
    const bool same = same_bits(sa.x[i], sb.x[j]) && same_bits(sa.q[i], sb.q[j]) && same_bits(sa.v[i], sb.v[j]) &&
                      same_bits(sa.omega[i], sb.omega[j]) && same_bits(sa.force[i], sb.force[j]) &&
                      same_bits(sa.torque[i], sb.torque[j]);
    differ += !same;
    EXPECT_TRUE(same) << "gid " << g << ": x " << sa.x[i].x << " vs " << sb.x[j].x << ", F " << sa.force[i].z << " vs "
                      << sb.force[j].z;
  }
  EXPECT_EQ(differ, 0);
  ASSERT_EQ(a->history().keys(), b->history().keys());
  for (int k = 0; k < a->history().size(); ++k) {
    EXPECT_TRUE(same_bits(a->history().states()[k].tangential_force, b->history().states()[k].tangential_force));
    EXPECT_EQ(a->history().states()[k].age, b->history().states()[k].age);
  }
  EXPECT_TRUE(same_bits(a->wall_force(0), b->wall_force(0)));
}

// ---------------------------------------------------------------------------------------------------
// A pair across a periodic boundary

struct PairState {
  Vec3 force[2], torque[2];
  int contacts;
};

/// Two boxes of unequal edges (symmetric under x → −x in their body frame), A at x_a and B at
/// x_b, in a box periodic along x; forces after start().
PairState box_pair(const Vec3 &xa, const Quat &qa, const Vec3 &va, const Vec3 &xb, const Quat &qb, const Vec3 &wb,
                   Vec3 *momentum = nullptr) {
  sim::World w;
  w.add_material(granite(0.5, 1));
  w.add_shape(geometry::make_template("box", geometry::box_core(0.02, 0.016, 0.012), 0.001));
  sim::BodyInit a, b;
  a.x = xa;
  a.q = qa;
  a.v = va;
  b.x = xb;
  b.q = qb;
  b.omega = wb;
  w.add_body(a);
  w.add_body(b);
  w.set_options(options(2e-7, 1e-3, {{0, 0, 0}, {0.1, 0.1, 0.1}, {true, false, false}}));
  w.start();
  PairState out;
  for (int k = 0; k < 2; ++k) {
    out.force[k] = w.store().force[k];
    out.torque[k] = w.store().torque[k];
  }
  out.contacts = w.contacts();
  if (momentum) { // run on: total momentum (no gravity, no walls) is conserved
    const auto total = [&] {
      Vec3 p{0, 0, 0};
      for (int k = 0; k < 2; ++k) p += w.store().mass[k] * w.store().v[k];
      return p;
    };
    const Vec3 p0 = total();
    Real scale = 0;
    int touching = 0;
    for (int s = 0; s < 300; ++s) {
      w.step();
      touching += w.contacts() > 0;
      scale = std::max(scale, w.store().mass[0] * norm(w.store().v[0]) + w.store().mass[1] * norm(w.store().v[1]));
      EXPECT_LE(norm(total() - p0), 1e-13 * scale) << "step " << s;
    }
    EXPECT_GT(touching, 50);
    *momentum = total() - p0;
  }
  return out;
}

/// x → L − x: positions mirror, orientations (w, x, −y, −z), velocities (−v_x, v_y, v_z),
/// angular velocities and torques (pseudovectors) (ω_x, −ω_y, −ω_z).
Vec3 mirror_x(const Vec3 &v) { return {-v.x, v.y, v.z}; }
Vec3 mirror_pseudo(const Vec3 &v) { return {v.x, -v.y, -v.z}; }
Quat mirror_q(const Quat &q) { return {q.w, q.x, -q.y, -q.z}; }

void expect_rel(const Vec3 &got, const Vec3 &want, Real tol, const char *what) {
  EXPECT_LE(norm(got - want), tol * norm(want)) << what << ": (" << got.x << ", " << got.y << ", " << got.z << ") vs ("
                                                << want.x << ", " << want.y << ", " << want.z << ")";
}

TEST(WorldPeriodic, PairAcrossTheBoundaryMatchesItsMirrorAndTheSamePairInside) {
  const geometry::ShapeTemplate t = geometry::make_template("box", geometry::box_core(0.02, 0.016, 0.012), 0.001);
  const contact::PackedCore packed(t.core, t.radius);
  test::Rng rng(31);
  const Real L = 0.1;
  for (int trial = 0; trial < 4; ++trial) {
    const Quat qa = test::random_rotation(rng), qb = test::random_rotation(rng);
    const Vec3 xa{0.094, 0.05, 0.05};
    const Vec3 u = normalized(Vec3{1, test::uniform(rng, -0.3, 0.3), test::uniform(rng, -0.3, 0.3)});
    const Real overlap = test::uniform(rng, 1e-4, 4e-4);
    const contact::Pose pb = bench::place_at_distance(packed.view(), {xa, qa, 1}, packed.view(), {{0, 0, 0}, qb, 1},
                                                      {0, 0, 0}, u, 2 * t.radius - overlap, 2 * t.bounding_radius);
    ASSERT_GT(pb.x.x, L) << "B must stand beyond the boundary";
    const Vec3 xb{pb.x.x - L, pb.x.y, pb.x.z}; // wrapped: the pair meets through the boundary
    const Vec3 va{test::uniform(rng, 0, 0.5), 0.1, -0.2}, wb = test::random_in_ball(rng, 30);

    const PairState across = box_pair(xa, qa, va, xb, qb, wb);
    ASSERT_GT(across.contacts, 0);
    // Mirror x → L − x: A near 0, B's image below 0.
    const PairState mirror = box_pair({L - xa.x, xa.y, xa.z}, mirror_q(qa), mirror_x(va), {L - xb.x, xb.y, xb.z},
                                      mirror_q(qb), mirror_pseudo(wb));
    ASSERT_EQ(mirror.contacts, across.contacts);
    for (int k = 0; k < 2; ++k) {
      expect_rel(mirror.force[k], mirror_x(across.force[k]), 1e-12, "mirrored force");
      expect_rel(mirror.torque[k], mirror_pseudo(across.torque[k]), 1e-12, "mirrored torque");
    }
    // Newton's third law, exactly.
    EXPECT_TRUE(same_bits(across.force[0], -across.force[1]));
    // The same pair moved inside the box (x shifted by −0.044): equal up to the shift's round-off.
    const Vec3 shift{-0.044, 0, 0};
    const PairState inside = box_pair(xa + shift, qa, va, pb.x + shift, qb, wb);
    ASSERT_EQ(inside.contacts, across.contacts);
    for (int k = 0; k < 2; ++k) {
      expect_rel(inside.force[k], across.force[k], 1e-8, "inside force");
      expect_rel(inside.torque[k], across.torque[k], 1e-8, "inside torque");
    }
  }
  // Momentum through a collision across the boundary (face to face: several corners).
  Real half_x = 0;
  for (const Vec3 &c : t.core.vertices) half_x = std::max(half_x, c.x);
  Vec3 dp;
  box_pair({0.094, 0.05, 0.05}, Quat::identity(), {0.5, 0, 0},
           {0.094 + 2 * (half_x + t.radius) - 1e-4 - L, 0.052, 0.049}, Quat::identity(), {0, 0, 3}, &dp);
}

} // namespace
