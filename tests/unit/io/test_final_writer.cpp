// write_final: the owned particles of an unsorted store come back sorted by gid, exactly, with
// their types, shapes and units; attributes round-trip; a failure names the path and never
// leaves a half file or replaces a good one.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "h5_read.hpp"
#include "polydem/core/error.hpp"
#include "polydem/io/final_writer.hpp"
#include "scratch_dir_test.hpp"

using namespace polydem;
using namespace polydem::io;
using polydem::particles::Particle;
using polydem::particles::ParticleStore;
using polydem::test::H5Read;
namespace fs = std::filesystem;

namespace {

class FinalWriterTest : public polydem::test::ScratchDirTest {};

Particle make(Gid g) {
  Particle p;
  p.gid = g;
  p.shape = static_cast<int>(g % 5);
  p.scale = 1 + 0.01 * static_cast<Real>(g);
  p.mass = 2.5 / static_cast<Real>(g + 3);
  p.x = {static_cast<Real>(g) / 3, -static_cast<Real>(g) / 7, 0.1 * static_cast<Real>(g)};
  p.q = normalized(Quat{1, 0.1 * static_cast<Real>(g), 0.2, 0.3});
  p.v = {1.0 / (g + 1), 2.0 * g, -3.0 / 11};
  p.omega = {-1.0 / (g + 2), 0.5 * g, 1e-9 * g};
  p.force = {9, 9, 9}; // not written
  return p;
}

TEST_F(FinalWriterTest, UnsortedStoreIsWrittenSortedByGidExactly) {
  ParticleStore store;
  const std::vector<Gid> gids{17, 3, 250, 0, 42};
  for (Gid g : gids) store.add_owned(make(g));
  store.add_ghost(make(1000)); // ghosts are not written
  const std::string deck = "[run]\ndt = 1e-6\nname = \"fïnal\"\n";
  write_final(file("final.h5"), store, 0.125 + 1e-17, 123456789012, deck);

  EXPECT_FALSE(fs::exists(file("final.h5.tmp")));
  H5Read f(file("final.h5"));
  EXPECT_EQ(f.str_attr("/", "format"), "polydem-final-1");
  EXPECT_EQ(f.str_attr("/", "deck"), deck);
  EXPECT_EQ(f.f64_attr("/", "time"), 0.125 + 1e-17);
  EXPECT_EQ(f.i64_attr("/", "step"), 123456789012);

  const std::vector<Gid> sorted{0, 3, 17, 42, 250};
  const hsize_t n = sorted.size();
  const auto gid = f.i64("/particles/gid");
  EXPECT_EQ(gid.dims, std::vector<hsize_t>{n});
  EXPECT_EQ(gid.data, sorted);
  const auto shape = f.i32("/particles/shape_id");
  const auto scale = f.f64("/particles/scale"), mass = f.f64("/particles/mass");
  const auto x = f.f64("/particles/position"), q = f.f64("/particles/quaternion");
  const auto v = f.f64("/particles/velocity"), w = f.f64("/particles/angular_velocity");
  EXPECT_EQ(shape.dims, std::vector<hsize_t>{n});
  EXPECT_EQ(scale.dims, std::vector<hsize_t>{n});
  EXPECT_EQ(mass.dims, std::vector<hsize_t>{n});
  EXPECT_EQ(x.dims, (std::vector<hsize_t>{n, 3}));
  EXPECT_EQ(q.dims, (std::vector<hsize_t>{n, 4}));
  EXPECT_EQ(v.dims, (std::vector<hsize_t>{n, 3}));
  EXPECT_EQ(w.dims, (std::vector<hsize_t>{n, 3}));
  for (std::size_t i = 0; i < n; ++i) {
    const Particle p = make(sorted[i]);
    EXPECT_EQ(shape.data[i], p.shape);
    EXPECT_EQ(scale.data[i], p.scale);
    EXPECT_EQ(mass.data[i], p.mass);
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(x.data[3 * i + c], p.x[c]);
      EXPECT_EQ(v.data[3 * i + c], p.v[c]);
      EXPECT_EQ(w.data[3 * i + c], p.omega[c]);
    }
    EXPECT_EQ(q.data[4 * i + 0], p.q.w);
    EXPECT_EQ(q.data[4 * i + 1], p.q.x);
    EXPECT_EQ(q.data[4 * i + 2], p.q.y);
    EXPECT_EQ(q.data[4 * i + 3], p.q.z);
  }
  const std::pair<const char *, const char *> units[] = {
      {"/particles/gid", "1"},        {"/particles/shape_id", "1"},   {"/particles/position", "m"},
      {"/particles/quaternion", "1"}, {"/particles/velocity", "m/s"}, {"/particles/angular_velocity", "rad/s"},
      {"/particles/scale", "1"},      {"/particles/mass", "kg"}};
  for (const auto &[name, unit] : units) EXPECT_EQ(f.str_attr(name, "units"), unit) << name;
}

TEST_F(FinalWriterTest, EmptyStoreWritesEmptyDatasets) {
  ParticleStore store;
  write_final(file("final.h5"), store, 0, 0, "");
  H5Read f(file("final.h5"));
  EXPECT_EQ(f.i64("/particles/gid").dims, std::vector<hsize_t>{0});
  EXPECT_EQ(f.f64("/particles/position").dims, (std::vector<hsize_t>{0, 3}));
  EXPECT_EQ(f.str_attr("/", "deck"), "");
}

TEST_F(FinalWriterTest, MissingDirectoryIsAnErrorNamingThePath) {
  const std::string path = file("no/such/dir/final.h5");
  ParticleStore store;
  store.add_owned(make(1));
  const std::string msg = error_of([&] { write_final(path, store, 0, 0, ""); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(file("no")));
}

TEST_F(FinalWriterTest, RewritingReplacesTheFile) {
  ParticleStore a, b;
  a.add_owned(make(1));
  b.add_owned(make(8));
  b.add_owned(make(2));
  write_final(file("final.h5"), a, 1.0, 10, "a");
  write_final(file("final.h5"), b, 2.0, 20, "b");
  H5Read f(file("final.h5"));
  EXPECT_EQ(f.i64("/particles/gid").data, (std::vector<Gid>{2, 8}));
  EXPECT_EQ(f.i64_attr("/", "step"), 20);
  EXPECT_EQ(f.str_attr("/", "deck"), "b");
}

TEST_F(FinalWriterTest, FailedWriteKeepsThePreviousFile) {
  ParticleStore a;
  a.add_owned(make(1));
  write_final(file("final.h5"), a, 1.0, 10, "good");
  fs::create_directory(file("final.h5.tmp")); // the temporary cannot be created
  const std::string msg = error_of([&] { write_final(file("final.h5"), a, 2.0, 20, "bad"); });
  EXPECT_NE(msg.find(file("final.h5")), std::string::npos) << msg;
  H5Read f(file("final.h5"));
  EXPECT_EQ(f.str_attr("/", "deck"), "good");
  EXPECT_EQ(f.i64_attr("/", "step"), 10);
}

} // namespace
