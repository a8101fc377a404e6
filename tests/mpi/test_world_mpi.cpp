// Decomposition invariance (DESIGN.md §4): the World on all the ranks of MPI_COMM_WORLD gives,
// bit for bit, the trajectory of a serial World run on each rank beside it — for a settling
// pile with periodic x and y (bodies migrate and meet across ranks and through periodic images),
// with both partitioners, repartitioning mid-way, and with a big loaded body over the pile (its
// bed force is reduced across the ranks). Run at np = 1, 2, 3, 4 (label mpi).

#include <gtest/gtest.h>

#include <bit>
#include <memory>
#include <random>

#include "polydem/geometry/factories.hpp"
#include "polydem/geometry/voronoi.hpp"
#include "polydem/parallel/comm.hpp"
#include "polydem/sim/setup.hpp"
#include "polydem/sim/world.hpp"

using namespace polydem;

namespace {

bool same(Real a, Real b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool same(const Vec3 &a, const Vec3 &b) { return same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z); }
bool same(const Quat &a, const Quat &b) { return same(a.w, b.w) && same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z); }

constexpr Real kD = 0.02; // stone equivalent diameter (m)

struct Scene {
  bool sleeper = false;
  Box box{{0, 0, 0}, {0.24, 0.16, 0.6}, {true, true, false}};
};

/// A lattice of Voronoi stones falling onto a floor under strong gravity, optionally under a big
/// axis-z plate spanning the periodic x length and pressed down by a load.
std::unique_ptr<sim::World> make_world(const Scene &sc, const parallel::Comm &comm, sim::DomainOptions dom, Real dt) {
  auto w = std::make_unique<sim::World>();
  w->add_material({"soft granite", 2600, 2e8, 0.25, 0.5, 0.5}); // soft: long steps, a short test
  geometry::VoronoiOptions vo;
  vo.seed = 3;
  vo.count = 6;
  for (const geometry::ShapeTemplate &unit : geometry::voronoi_shapes(vo)) {
    geometry::ConvexCore core = unit.core;
    for (Vec3 &v : core.vertices) v = kD * v;
    w->add_shape(geometry::make_template(unit.name, core, kD * unit.radius));
  }
  std::mt19937 rng(11);
  std::uniform_real_distribution<Real> u(-1, 1);
  int k = 0;
  for (int iz = 0; iz < 10; ++iz)
    for (int iy = 0; iy < 4; ++iy)
      for (int ix = 0; ix < 6; ++ix) {
        sim::BodyInit b;
        b.shape = k++ % 6;
        b.x = {0.02 + 0.04 * ix + 0.002 * u(rng), 0.02 + 0.04 * iy, 0.025 + 0.04 * iz};
        b.q = normalized(Quat{1 + u(rng), u(rng), u(rng), u(rng)});
        b.v = {0.3 * u(rng), 0.3 * u(rng), -1.5 + 0.5 * u(rng)};
        b.omega = {20 * u(rng), 20 * u(rng), 20 * u(rng)};
        w->add_body(b);
      }
  if (sc.sleeper) {
    const geometry::ShapeTemplate plate =
        geometry::make_template("plate", geometry::box_core(sc.box.length().x + 0.1, 0.06, 0.02), 0.003);
    const int s = w->add_shape(plate);
    sim::BodyInit b;
    b.shape = s;
    b.x = {0.12, 0.08, 0.45};
    b.q = quat_from_rotation(w->shape(s).to_input.rotation);
    b.motion = integration::Motion::Axis;
    b.axis = {0, 0, 1};
    b.big = true;
    const Gid g = w->add_body(b);
    w->set_load(g, [](Real t) { return Vec3{0, 0, -2 - 200 * t}; });
  }
  w->add_wall({"floor", {{0, 0, 0}, {0, 0, 1}, 0}, {0, 0, 0}, 0});
  sim::Options o;
  o.dt = dt;
  o.skin = 2e-3;
  o.box = sc.box;
  o.gravity = {0, 0, -30};
  o.comm = comm;
  o.domain = dom;
  w->set_options(o);
  return w;
}

Real time_step(const Scene &sc) {
  const auto probe = make_world(sc, parallel::Comm{}, {}, 1);
  return 0.3 * sim::critical_time_step(*probe).critical;
}

/// Runs the serial and the parallel World side by side and compares every body every `every` steps.
void expect_same_trajectory(const Scene &sc, sim::DomainOptions dom, int steps, int every) {
  const parallel::Comm world = parallel::Comm::world();
  const Real dt = time_step(sc);
  auto serial = make_world(sc, parallel::Comm{}, dom, dt), par = make_world(sc, world, dom, dt);
  serial->start();
  par->start();
  if (world.size() > 1) {
    // The test has teeth: each rank owns a share, and bodies are met across ranks.
    EXPECT_LT(par->store().n_owned(), serial->store().n_owned());
    EXPECT_GT(world.sum(std::int64_t{par->store().n_ghosts()}), 0);
  }
  int migrated = 0;
  for (int s = 1; s <= steps; ++s) {
    const std::int64_t before = par->store().n_owned();
    serial->step();
    par->step();
    migrated += par->store().n_owned() != before;
    if (s % every && s != steps) continue;
    const std::vector<particles::Particle> a = serial->gather(), b = par->gather();
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i].gid, b[i].gid);
      ASSERT_TRUE(same(a[i].x, b[i].x) && same(a[i].q, b[i].q) && same(a[i].v, b[i].v) &&
                  same(a[i].omega, b[i].omega) && same(a[i].force, b[i].force) && same(a[i].torque, b[i].torque))
          << "step " << s << ", gid " << a[i].gid << ": x.z " << a[i].x.z << " vs " << b[i].x.z << ", F.z "
          << a[i].force.z << " vs " << b[i].force.z << " (rank " << world.rank() << " of " << world.size() << ")";
    }
    EXPECT_EQ(serial->contacts(), par->contacts()) << "step " << s;
    EXPECT_TRUE(same(serial->kinetic_translational(), par->kinetic_translational())) << "step " << s;
    EXPECT_TRUE(same(serial->kinetic_rotational(), par->kinetic_rotational())) << "step " << s;
    EXPECT_TRUE(same(serial->elastic_energy(), par->elastic_energy())) << "step " << s;
    EXPECT_TRUE(same(serial->wall_force(0), par->wall_force(0))) << "step " << s;
    const sim::ContactCensus c1 = serial->census(), c2 = par->census();
    EXPECT_EQ(c1.vertex_face, c2.vertex_face);
    EXPECT_EQ(c1.face_face, c2.face_face);
    EXPECT_TRUE(same(c1.coordination, c2.coordination));
  }
  EXPECT_GT(serial->contacts(), 50) << "the pile must be in contact";
  EXPECT_EQ(par->bodies(), serial->bodies());
  if (world.size() > 1) {
    EXPECT_GT(world.sum(std::int64_t{migrated}), 0) << "no body changed rank";
  }
  // The contact histories, gathered, are the serial run's.
  using Entry = interactions::ContactHistory::Entry;
  std::vector<Entry> mine;
  for (int k = 0; k < par->history().size(); ++k)
    mine.push_back({par->history().keys()[k], par->history().states()[k]});
  std::vector<Entry> all = world.allgather<Entry>(mine);
  std::sort(all.begin(), all.end(), [](const Entry &x, const Entry &y) { return x.key < y.key; });
  ASSERT_EQ(static_cast<int>(all.size()), serial->history().size());
  for (size_t k = 0; k < all.size(); ++k) {
    EXPECT_EQ(all[k].key, serial->history().keys()[k]);
    EXPECT_TRUE(same(all[k].state.tangential_force, serial->history().states()[k].tangential_force));
    EXPECT_EQ(all[k].state.age, serial->history().states()[k].age);
  }
}

} // namespace

TEST(WorldMPI, SettlingPileIsBitwiseTheSerialRunWithMetis) {
  expect_same_trajectory({}, {domain::Partitioner::Metis, 1.2, 1000}, 2000, 250);
}

TEST(WorldMPI, SettlingPileIsBitwiseTheSerialRunWithBisectionRepartitioningOften) {
  sim::DomainOptions dom{domain::Partitioner::Bisection, 1.0, 50};
  expect_same_trajectory({}, dom, 2000, 250);
}

TEST(WorldMPI, LoadedBigBodyOverThePileIsBitwiseTheSerialRun) {
  Scene sc;
  sc.sleeper = true;
  expect_same_trajectory(sc, {domain::Partitioner::Metis, 1.2, 1000}, 2000, 250);
}

TEST(WorldMPI, BodyStateComesFromItsOwnerOnEveryRank) {
  const parallel::Comm world = parallel::Comm::world();
  Scene sc;
  sc.sleeper = true;
  auto w = make_world(sc, world, {}, time_step(sc));
  w->start();
  for (int s = 0; s < 20; ++s) w->step();
  const sim::World::BodyState b = w->body(240);
  EXPECT_EQ(b.body.gid, 240);
  EXPECT_TRUE(same(b.load.z, -2 - 200 * w->time())) << b.load.z;
  EXPECT_THROW(w->body(100000), Error);
}

TEST(WorldMPI, AnErrorOnOneRankIsThrownOnEveryRank) {
  const parallel::Comm world = parallel::Comm::world();
  Scene sc;
  auto w = make_world(sc, world, {}, 50 * time_step(sc)); // far too large a step: the pile blows up
  w->start();
  std::string msg;
  try {
    for (int s = 0; s < 2000; ++s) w->step();
  } catch (const sim::Unstable &e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("unstable"), std::string::npos) << msg;
  // Every rank has the same message, naming the rank that found it when there are several.
  std::string root = msg;
  world.broadcast(root, 0);
  EXPECT_EQ(msg, root);
  if (world.size() > 1) {
    EXPECT_EQ(msg.rfind("rank ", 0), 0u) << msg;
  }
}

namespace {

/// The whole World's dynamic state from every rank's share (collective).
sim::DynamicState gather_state(const sim::World &w) {
  sim::DynamicState s = w.local_state();
  const parallel::Comm &c = w.comm();
  s.bodies = c.allgather<sim::DynamicState::Body>(s.bodies);
  std::sort(s.bodies.begin(), s.bodies.end(), [](const auto &a, const auto &b) { return a.gid < b.gid; });
  s.contacts = c.allgather<interactions::ContactHistory::Entry>(s.contacts);
  std::sort(s.contacts.begin(), s.contacts.end(), [](const auto &a, const auto &b) { return a.key < b.key; });
  return s;
}

/// A serial run stopped at step `at`, its state restarted on every rank of MPI_COMM_WORLD, and
/// the parallel state taken at `at` restarted serially: both continue as the uninterrupted run.
void expect_exact_restart(const Scene &sc, int at, int steps) {
  const parallel::Comm world = parallel::Comm::world();
  const Real dt = time_step(sc);
  auto ref = make_world(sc, parallel::Comm{}, {}, dt), par = make_world(sc, world, {}, dt);
  ref->start();
  par->start();
  for (int s = 0; s < at; ++s) ref->step(), par->step();
  const sim::DynamicState serial_state = ref->local_state(), par_state = gather_state(*par);
  ASSERT_EQ(serial_state.bodies.size(), par_state.bodies.size());
  ASSERT_EQ(serial_state.contacts.size(), par_state.contacts.size());
  ASSERT_GT(serial_state.contacts.size(), 20u) << "restart in contact";
  auto from_serial = make_world(sc, world, {}, dt), from_par = make_world(sc, parallel::Comm{}, {}, dt);
  from_serial->restart(serial_state); // 1 → P ranks
  from_par->restart(par_state);       // P → 1
  for (int s = at; s < steps; ++s) ref->step(), from_serial->step(), from_par->step();
  const std::vector<particles::Particle> a = ref->gather(), b = from_serial->gather(), c = from_par->gather();
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), c.size());
  int rebuilds_after = 0;
  for (size_t i = 0; i < a.size(); ++i)
    for (const particles::Particle *p : {&b[i], &c[i]})
      ASSERT_TRUE(same(a[i].x, p->x) && same(a[i].q, p->q) && same(a[i].v, p->v) && same(a[i].omega, p->omega) &&
                  same(a[i].force, p->force) && same(a[i].torque, p->torque))
          << "gid " << a[i].gid << " after a restart at step " << at << ": x.z " << a[i].x.z << " vs " << p->x.z;
  rebuilds_after = static_cast<int>(ref->neighbour_builds());
  EXPECT_GT(rebuilds_after, 2);
  EXPECT_TRUE(same(ref->elastic_energy(), from_serial->elastic_energy()));
  EXPECT_TRUE(same(ref->time(), from_par->time()));
  EXPECT_EQ(ref->steps(), from_serial->steps());
  EXPECT_EQ(ref->history().size(), static_cast<int>(gather_state(*from_serial).contacts.size()));
}

} // namespace

TEST(WorldMPI, RestartFromAStateTakenOnAnyRanksContinuesBitwise) { expect_exact_restart({}, 1201, 2000); }

TEST(WorldMPI, RestartWithALoadedBigBodyContinuesBitwise) {
  Scene sc;
  sc.sleeper = true;
  expect_exact_restart(sc, 901, 1600);
}

TEST(WorldMPI, FirstPartitionIsRedoneOnceThePairsCostsAreKnown) {
  // Two equal heaps of stones, one tight (its stones touch and list many feature pairs), one
  // loose (none near another), in no gravity: the first partition counts bodies only and splits
  // them evenly; the first neighbour-list build after start sees the tight heap's pairs and
  // repartitions, although rebalance_every has not passed.
  const parallel::Comm world = parallel::Comm::world();
  if (world.size() == 1) GTEST_SKIP() << "one rank: nothing to partition";
  sim::World w;
  w.add_material({"soft granite", 2600, 2e8, 0.25, 0.5, 0.5});
  w.add_shape(geometry::make_template("cube", geometry::box_core(0.016, 0.016, 0.016), 0.002));
  std::mt19937 rng(5);
  std::uniform_real_distribution<Real> u(-1, 1);
  for (const auto &[x0, spacing] : {std::pair{0.03, 0.0195}, std::pair{0.33, 0.05}})
    for (int iz = 0; iz < 4; ++iz)
      for (int iy = 0; iy < 4; ++iy)
        for (int ix = 0; ix < 4; ++ix) {
          sim::BodyInit b;
          b.x = {x0 + spacing * ix, 0.03 + spacing * iy, 0.05 + spacing * iz};
          b.v = {0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng)};
          w.add_body(b);
        }
  sim::Options o;
  o.skin = 2e-3;
  o.box = Box{{0, 0, 0}, {0.6, 0.25, 0.3}, {true, true, false}};
  o.comm = world;
  o.domain = {domain::Partitioner::Metis, 1.05, 1000000000};
  o.dt = 1;
  w.set_options(o);
  o.dt = 0.3 * sim::critical_time_step(w).critical;
  w.set_options(o);
  w.start();
  EXPECT_EQ(w.partitions(), 1);
  while (w.neighbour_builds() < 2) w.step();
  EXPECT_GT(w.contacts(), 20) << "the tight heap must touch";
  EXPECT_EQ(w.partitions(), 2) << "the first build with the pairs' costs repartitions";
  for (int s = 0; s < 200; ++s) w.step();
  EXPECT_EQ(w.partitions(), 2) << "then rebalance_every holds";
}
