// sim::World: storage-order independence (the canonical force order, bitwise), a pair across a
// periodic boundary against its mirror image and the same pair inside the box, momentum, the
// set-up error paths, Unstable diagnostics, and the motion kinds (fixed, velocity, axis).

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

using namespace polydem;
using integration::Motion;

namespace {

/// Restitution 1 by default: no damping, whose β(e) takes ~0.1 s to find at start().
laws::Material granite(Real friction = 0.5, Real restitution = 1) {
  return {"granite", 2600, 2e10, 0.25, friction, restitution};
}

geometry::ShapeTemplate sphere(Real r) { return geometry::make_template("sphere", geometry::point_core(), r); }

/// Voronoi stones of equivalent diameter `diameter`.
std::vector<geometry::ShapeTemplate> stones(int count, Real diameter) {
  geometry::VoronoiOptions opt;
  opt.seed = 9;
  opt.count = count;
  std::vector<geometry::ShapeTemplate> out;
  int k = 0;
  for (const geometry::ShapeTemplate &unit : geometry::voronoi_shapes(opt)) {
    geometry::ConvexCore core = unit.core;
    for (Vec3 &v : core.vertices) v = diameter * v;
    out.push_back(geometry::make_template(fmt::format("stone{}", k++), core, diameter * unit.radius));
  }
  return out;
}

sim::Options options(Real dt, Real skin, Box box, Vec3 gravity = {0, 0, 0}) {
  sim::Options o;
  o.dt = dt;
  o.skin = skin;
  o.box = box;
  o.gravity = gravity;
  return o;
}

bool same_bits(Real a, Real b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool same_bits(const Vec3 &a, const Vec3 &b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}
bool same_bits(const Quat &a, const Quat &b) {
  return same_bits(a.w, b.w) && same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

std::string message_of(const std::function<void()> &f) {
  try {
    f();
  } catch (const Error &e) {
    return e.what();
  }
  return "";
}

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
