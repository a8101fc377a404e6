// write_checkpoint over MPI (np = 1..4) and read_checkpoint: bodies and contacts spread over the
// ranks (some ranks holding none) give the serial writer's file, row for row and checksum for
// checksum; the file reads back exactly; a flipped byte, a truncated file and a missing
// directory are named errors on every rank, with no temporary left and earlier files untouched.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <filesystem>
#include <fstream>
#include <random>

#include "polydem/core/error.hpp"
#include "polydem/io/checkpoint_file.hpp"
#include "polydem/parallel/comm.hpp"

using namespace polydem;
namespace fs = std::filesystem;

namespace {

Vec3 rand3(std::mt19937_64 &rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  return {u(rng), u(rng), u(rng)};
}

/// A whole checkpoint: 41 bodies with gids 2i + 5, 97 contacts, 2 walls, 2 templates, the same
/// on every rank (seeded), bodies and contacts in a shuffled order.
io::Checkpoint whole() {
  std::mt19937_64 rng(77);
  io::Checkpoint c;
  c.version = "polydem test";
  c.deck = "[time]\ndt = 1e-5\n";
  c.kind = "run";
  c.time = 0.125;
  c.step = 12500;
  for (int i = 0; i < 41; ++i) {
    io::CheckpointBody b;
    b.gid = 2 * i + 5;
    b.shape = i % 2;
    b.scale = 1 + 0.01 * i;
    b.mass = 0.3 + 0.001 * i;
    b.x = rand3(rng), b.v = rand3(rng), b.omega = rand3(rng), b.force = rand3(rng), b.torque = rand3(rng);
    b.x_at_build = rand3(rng);
    b.q = normalized(Quat{1, 0.1 * i, -0.2, 0.05});
    c.bodies.push_back(b);
  }
  for (int k = 0; k < 97; ++k) {
    interactions::ContactHistory::Entry e;
    e.key = {k % 9 - 2, 100 + k, static_cast<std::uint8_t>(k % 3), static_cast<std::uint8_t>(k % 4), k, 7 * k};
    e.state = {rand3(rng), k * 3, rand3(rng)};
    c.contacts.push_back(e);
  }
  std::shuffle(c.bodies.begin(), c.bodies.end(), rng);
  std::shuffle(c.contacts.begin(), c.contacts.end(), rng);
  c.wall_points = {{0, 0, 0}, {0, 0, 0.5}};
  c.wall_points_at_build = {{0, 0, 0}, {0, 0, 0.499}};
  c.templates = {{"cube", 0.001, {{1, 1, 1}, {-1, 1, 1}, {1, -1, 1}, {1, 1, -1}}}, {"dot", 0.01, {{0, 0, 0}}}};
  c.scalars = {{"series.next", 0.13}, {"cycles.rows", 3}};
  return c;
}

/// Rank r's share: every p-th item from offset (r + shift) % p (rank 0 holds none when shift > 0 and p > 1).
io::Checkpoint share(const io::Checkpoint &all, const parallel::Comm &comm) {
  io::Checkpoint c = all;
  c.bodies.clear();
  c.contacts.clear();
  const int p = comm.size(), r = comm.rank();
  for (size_t i = 0; i < all.bodies.size(); ++i)
    if (p == 1 || (r > 0 && static_cast<int>(i % (p - 1)) == r - 1)) c.bodies.push_back(all.bodies[i]);
  for (size_t i = 0; i < all.contacts.size(); ++i)
    if (static_cast<int>(i % p) == r) c.contacts.push_back(all.contacts[i]);
  return c;
}

bool same(const Vec3 &a, const Vec3 &b) {
  return std::bit_cast<std::array<std::uint64_t, 3>>(a) == std::bit_cast<std::array<std::uint64_t, 3>>(b);
}

std::string scratch(const parallel::Comm &comm, const std::string &name) {
  std::string dir = (fs::temp_directory_path() / ("polydem_ckpt_mpi_" + name)).string();
  comm.broadcast(dir, 0);
  if (comm.root()) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  comm.barrier();
  return dir;
}

std::string error_of(auto f) {
  try {
    f();
  } catch (const Error &e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST(CheckpointMPI, SpreadOverTheRanksIsTheSerialFileAndReadsBackExactly) {
  const parallel::Comm world = parallel::Comm::world();
  const std::string dir = scratch(world, "same");
  const io::Checkpoint all = whole();
  const std::string par = dir + "/par.h5", ser = dir + "/ser.h5";
  const std::string sum = io::write_checkpoint(world, par, share(all, world));
  std::string serial_sum;
  if (world.root()) serial_sum = io::write_checkpoint(parallel::Comm{}, ser, all);
  world.broadcast(serial_sum, 0);
  EXPECT_EQ(sum, serial_sum) << "the checksum depends on the ranks";
  EXPECT_FALSE(fs::exists(par + ".tmp"));
  const io::Checkpoint back = io::read_checkpoint(par);
  EXPECT_EQ(back.checksum, sum);
  EXPECT_EQ(back.ranks, world.size());
  EXPECT_EQ(back.step, all.step);
  EXPECT_EQ(back.deck, all.deck);
  io::Checkpoint sorted = all;
  std::sort(sorted.bodies.begin(), sorted.bodies.end(), [](auto &a, auto &b) { return a.gid < b.gid; });
  std::sort(sorted.contacts.begin(), sorted.contacts.end(), [](auto &a, auto &b) { return a.key < b.key; });
  ASSERT_EQ(back.bodies.size(), sorted.bodies.size());
  for (size_t i = 0; i < back.bodies.size(); ++i) {
    const io::CheckpointBody &a = sorted.bodies[i], &b = back.bodies[i];
    EXPECT_EQ(a.gid, b.gid);
    EXPECT_EQ(a.shape, b.shape);
    EXPECT_TRUE(same(a.x, b.x) && same(a.v, b.v) && same(a.omega, b.omega) && same(a.force, b.force) &&
                same(a.torque, b.torque) && same(a.x_at_build, b.x_at_build))
        << "gid " << a.gid;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.q.y), std::bit_cast<std::uint64_t>(b.q.y));
  }
  ASSERT_EQ(back.contacts.size(), sorted.contacts.size());
  for (size_t i = 0; i < back.contacts.size(); ++i) {
    EXPECT_EQ(back.contacts[i].key, sorted.contacts[i].key);
    EXPECT_TRUE(same(back.contacts[i].state.tangential_force, sorted.contacts[i].state.tangential_force));
    EXPECT_EQ(back.contacts[i].state.age, sorted.contacts[i].state.age);
    EXPECT_TRUE(same(back.contacts[i].state.lever, sorted.contacts[i].state.lever));
  }
  EXPECT_EQ(back.templates.size(), 2u);
  EXPECT_EQ(back.templates[0].name, "cube");
  EXPECT_EQ(back.scalar("cycles.rows"), 3);
  EXPECT_NE(error_of([&] { back.scalar("nope"); }).find("nope"), std::string::npos);
  EXPECT_TRUE(same(back.wall_points_at_build[1], all.wall_points_at_build[1]));
  world.barrier();
  if (world.root()) fs::remove_all(dir);
}

TEST(CheckpointMPI, ACorruptedOrTruncatedFileIsANamedError) {
  const parallel::Comm world = parallel::Comm::world();
  const std::string dir = scratch(world, "bad");
  const std::string path = dir + "/c.h5";
  io::write_checkpoint(world, path, share(whole(), world));
  world.barrier();
  if (world.root()) {
    const auto size = fs::file_size(path);
    // A flipped bit in the data of /bodies/position (a float64 with a value the hash covers).
    const io::Checkpoint good = io::read_checkpoint(path);
    std::string bytes;
    {
      std::ifstream in(path, std::ios::binary);
      bytes.assign(std::istreambuf_iterator<char>(in), {});
    }
    const double x = good.bodies[3].x.y;
    const std::string pattern(reinterpret_cast<const char *>(&x), sizeof x);
    const auto at = bytes.find(pattern);
    ASSERT_NE(at, std::string::npos);
    std::string flipped = bytes;
    flipped[at + 2] ^= 0x10;
    std::ofstream(dir + "/flipped.h5", std::ios::binary) << flipped;
    const std::string e1 = error_of([&] { io::read_checkpoint(dir + "/flipped.h5"); });
    EXPECT_NE(e1.find("flipped.h5"), std::string::npos) << e1;
    EXPECT_NE(e1.find("corrupted"), std::string::npos) << e1;
    std::ofstream(dir + "/short.h5", std::ios::binary) << bytes.substr(0, size / 2);
    const std::string e2 = error_of([&] { io::read_checkpoint(dir + "/short.h5"); });
    EXPECT_NE(e2.find("short.h5"), std::string::npos) << e2;
    const std::string e3 = error_of([&] { io::read_checkpoint(dir + "/none.h5"); });
    EXPECT_NE(e3.find("does not exist"), std::string::npos) << e3;
    // A checkpoint of the format before this one (its tag rewritten in place): named, not misread.
    std::string older = bytes;
    const auto tag = older.find("polydem-checkpoint-2");
    ASSERT_NE(tag, std::string::npos);
    older[tag + std::string("polydem-checkpoint-").size()] = '1';
    std::ofstream(dir + "/older.h5", std::ios::binary) << older;
    const std::string e4 = error_of([&] { io::read_checkpoint(dir + "/older.h5"); });
    EXPECT_NE(e4.find("older.h5"), std::string::npos) << e4;
    EXPECT_NE(e4.find("has format 'polydem-checkpoint-1', this build reads 'polydem-checkpoint-2'"), std::string::npos)
        << e4;
    EXPECT_NE(e4.find("another polydem version"), std::string::npos) << e4;
  }
  world.barrier();
  if (world.root()) fs::remove_all(dir);
}

TEST(CheckpointMPI, AnUnwritablePlaceIsTheSameErrorOnEveryRankAndLeavesTheOthersAlone) {
  const parallel::Comm world = parallel::Comm::world();
  const std::string dir = scratch(world, "unwritable");
  const io::Checkpoint mine = share(whole(), world);
  const std::string good = dir + "/good.h5";
  io::write_checkpoint(world, good, mine);
  const auto before = fs::last_write_time(good);
  // A regular file where the directory should be (ENOTDIR: fails even for root).
  if (world.root()) std::ofstream(dir + "/blocked") << "x";
  world.barrier();
  const std::string e = error_of([&] { io::write_checkpoint(world, dir + "/blocked/c.h5", mine); });
  EXPECT_NE(e.find("blocked/c.h5"), std::string::npos) << e;
  std::string root = e;
  world.broadcast(root, 0);
  EXPECT_EQ(e, root) << "every rank has the same message";
  // The disk full on the way: the temporary is a link to /dev/full (ENOSPC). On one rank only:
  // with MPI-IO on several ranks the error is reported the same way, but HDF5 1.10.8 then
  // crashes in MPI_Finalize closing the failed file (docs/output.md "Checkpoints").
  if (world.size() == 1) {
    fs::create_symlink("/dev/full", dir + "/full.h5.tmp");
    const std::string f = error_of([&] { io::write_checkpoint(world, dir + "/full.h5", mine); });
    EXPECT_NE(f.find("full.h5"), std::string::npos) << f;
    EXPECT_FALSE(fs::exists(dir + "/full.h5"));
  }
  EXPECT_EQ(fs::last_write_time(good), before);
  EXPECT_NO_THROW(io::read_checkpoint(good));
  world.barrier();
  if (world.root()) fs::remove_all(dir);
}
