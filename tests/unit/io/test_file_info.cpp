// describe_file: every kind of polydem file, written by its real writer, is told by its format
// and described with the values written; a checkpoint with a flipped data byte is described but
// not usable (its checksum fails), as is a packing read_packing rejects or a series missing a
// dataset; a truncated file, a text file, a missing file and HDF5 files of no or a foreign
// format are named errors.

#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "packing_fixture.hpp"
#include "polydem/core/error.hpp"
#include "polydem/io/checkpoint_file.hpp"
#include "polydem/io/file_info.hpp"
#include "polydem/io/final_writer.hpp"
#include "polydem/io/packing_file.hpp"
#include "polydem/io/series_writer.hpp"
#include "polydem/io/snapshot_writer.hpp"
#include "scratch_dir_test.hpp"

using namespace polydem;
using namespace polydem::io;
using polydem::io::test::delete_link;
using polydem::io::test::overwrite;
namespace fs = std::filesystem;

namespace {

class FileInfoTest : public polydem::test::ScratchDirTest {};

/// The value of the field `key`, or "<absent>".
std::string field(const FileInfo &info, const std::string &key) {
  for (const auto &[k, v] : info.fields)
    if (k == key) return v;
  return "<absent>";
}

bool has(const std::string &text, const std::string &part) { return text.find(part) != std::string::npos; }

std::string read_bytes(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// A small checkpoint: 5 bodies, 3 contacts, 2 walls, 2 templates, 2 scalars.
Checkpoint checkpoint() {
  Checkpoint c;
  c.version = "polydem test";
  c.deck = "[time]\ndt = 1e-5\n";
  c.kind = "run";
  c.time = 0.125;
  c.step = 12500;
  for (int i = 0; i < 5; ++i) {
    CheckpointBody b;
    b.gid = 2 * i + 5;
    b.shape = i % 2;
    b.mass = 0.3 + 0.001 * i;
    b.x = {0.1 * i + 1.0 / 3, 0.7 - 0.01 * i, 1.0 / 7 + i};
    c.bodies.push_back(b);
  }
  for (int k = 0; k < 3; ++k) {
    interactions::ContactHistory::Entry e;
    e.key = {5, 7 + 2 * k, 0, 1, k, 2 * k};
    e.state = {{0.5 * k, 1, 2}, k};
    c.contacts.push_back(e);
  }
  c.wall_points = {{0, 0, 0}, {0, 0, 0.5}};
  c.wall_points_at_build = c.wall_points;
  c.templates = {{"cube", 0.001, {{1, 1, 1}, {-1, 1, 1}, {1, -1, 1}, {1, 1, -1}}}, {"dot", 0.01, {{0, 0, 0}}}};
  c.scalars = {{"series.next", 0.13}, {"cycles.rows", 3}};
  return c;
}

TEST_F(FileInfoTest, ACheckpointIsDescribedAndVerified) {
  const std::string path = file("c.h5");
  const Checkpoint c = checkpoint();
  const std::string sum = write_checkpoint(parallel::Comm{}, path, c);
  const FileInfo info = describe_file(path);
  EXPECT_EQ(info.format, "polydem-checkpoint-2");
  EXPECT_EQ(info.kind, "checkpoint");
  EXPECT_TRUE(info.usable) << info.problem;
  EXPECT_EQ(field(info, "step"), "12500");
  EXPECT_EQ(field(info, "time"), "0.125 s");
  EXPECT_EQ(field(info, "bodies"), "5");
  EXPECT_EQ(field(info, "contacts"), "3");
  EXPECT_EQ(field(info, "walls"), "2");
  EXPECT_EQ(field(info, "templates"), "2 (cube, dot)");
  EXPECT_EQ(field(info, "kind"), "run");
  EXPECT_EQ(field(info, "version"), "polydem test");
  EXPECT_EQ(field(info, "ranks"), "1 (wrote it)");
  EXPECT_EQ(field(info, "checksum"), sum);
  EXPECT_EQ(field(info, "checksum status"), "ok (verified)");
  EXPECT_EQ(field(info, "state series.next"), "0.13");
  EXPECT_EQ(field(info, "state cycles.rows"), "3");
  ASSERT_TRUE(info.deck.has_value());
  EXPECT_EQ(*info.deck, c.deck);
}

TEST_F(FileInfoTest, ACheckpointWithAFlippedByteIsDescribedButNotUsable) {
  const std::string path = file("c.h5");
  const Checkpoint c = checkpoint();
  write_checkpoint(parallel::Comm{}, path, c);
  std::string bytes = read_bytes(path);
  const double y = c.bodies[3].x.y; // a float64 of /bodies/position that the checksum covers
  const auto at = bytes.find(std::string(reinterpret_cast<const char *>(&y), sizeof y));
  ASSERT_NE(at, std::string::npos);
  bytes[at + 2] ^= 0x10;
  const std::string bad = file("flipped.h5");
  std::ofstream(bad, std::ios::binary) << bytes;

  const FileInfo info = describe_file(bad);
  EXPECT_EQ(info.kind, "checkpoint");
  EXPECT_FALSE(info.usable);
  EXPECT_TRUE(has(info.problem, "corrupted")) << info.problem;
  EXPECT_TRUE(has(info.problem, "flipped.h5")) << info.problem;
  EXPECT_EQ(field(info, "step"), "12500"); // what can be read is still there
  EXPECT_EQ(field(info, "bodies"), "5");
  const std::string status = field(info, "checksum status");
  EXPECT_EQ(status.rfind("FAILED: ", 0), 0u) << status;
  EXPECT_TRUE(has(status, "corrupted")) << status;
}

TEST_F(FileInfoTest, ATruncatedFileIsANamedError) {
  const std::string path = file("c.h5");
  write_checkpoint(parallel::Comm{}, path, checkpoint());
  const std::string bytes = read_bytes(path);
  std::ofstream(file("short.h5"), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const std::string e = error_of([&] { describe_file(file("short.h5")); });
  EXPECT_TRUE(has(e, "short.h5: is an HDF5 file that HDF5 cannot open (truncated or damaged?)")) << e;
}

TEST_F(FileInfoTest, ATextFileAMissingFileAndAFolderAreNamedErrors) {
  std::ofstream(file("notes.txt")) << "not HDF5 at all\n";
  EXPECT_EQ(error_of([&] { describe_file(file("notes.txt")); }), file("notes.txt") + ": is not an HDF5 file");
  std::ofstream(file("empty.h5")).flush();
  EXPECT_EQ(error_of([&] { describe_file(file("empty.h5")); }), file("empty.h5") + ": is not an HDF5 file");
  EXPECT_EQ(error_of([&] { describe_file(file("none.h5")); }), file("none.h5") + ": does not exist");
  EXPECT_EQ(error_of([&] { describe_file(dir_.string()); }), dir_.string() + ": is not a regular file");
}

TEST_F(FileInfoTest, HDF5FilesOfNoOrAForeignFormatAreNotPolydemFiles) {
  const std::string bare = file("bare.h5"), foreign = file("foreign.h5");
  H5Fclose(H5Fcreate(bare.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  std::string e = error_of([&] { describe_file(bare); });
  EXPECT_EQ(e, bare + ": not a polydem file (format attribute missing)");

  const hid_t f = H5Fcreate(foreign.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  const hid_t s = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(f, "format", t, s, H5P_DEFAULT, H5P_DEFAULT);
  const char *text = "netcdf-4";
  H5Awrite(a, t, &text);
  H5Aclose(a);
  H5Sclose(s);
  H5Tclose(t);
  H5Fclose(f);
  e = error_of([&] { describe_file(foreign); });
  EXPECT_TRUE(has(e, foreign + ": not a polydem file (format attribute 'netcdf-4', expected one of "
                               "polydem-checkpoint-2, polydem-packing-1,"))
      << e;
}

TEST_F(FileInfoTest, APackingIsDescribedAndChecked) {
  const Packing p = polydem::io::test::sample();
  write_packing(file("packing.h5"), p);
  const FileInfo info = describe_file(file("packing.h5"));
  EXPECT_EQ(info.kind, "packing");
  EXPECT_TRUE(info.usable) << info.problem;
  EXPECT_EQ(field(info, "stones"), "40");
  EXPECT_EQ(field(info, "templates"), "3 (ballast_a, sphère, ballast_c)");
  EXPECT_EQ(field(info, "material"), p.material);
  EXPECT_TRUE(has(field(info, "box"), "m, periodic in x, z")) << field(info, "box");
  EXPECT_EQ(field(info, "report count"), "40");
  EXPECT_EQ(field(info, "mass"), fmt::format("{:.9g} kg", p.report.mass));
  EXPECT_EQ(field(info, "porosity"), fmt::format("{:.9g}", p.report.porosity));
  EXPECT_EQ(field(info, "thickness"), fmt::format("{:.9g} m (target 0.3 m)", p.report.thickness));
  EXPECT_EQ(field(info, "sieves"), "6");
  EXPECT_EQ(field(info, "check"), "ok (read_packing accepts it)");
  ASSERT_TRUE(info.deck.has_value());
  EXPECT_EQ(*info.deck, p.deck);

  // A negative scale: every field still reads, but read_packing refuses the file.
  std::vector<double> scales;
  for (const PackedStone &s : p.stones) scales.push_back(s.scale);
  scales[4] = -1;
  overwrite(file("packing.h5"), "/stones/scale", H5T_NATIVE_DOUBLE, scales.data());
  const FileInfo bad = describe_file(file("packing.h5"));
  EXPECT_FALSE(bad.usable);
  EXPECT_TRUE(has(bad.problem, "scale")) << bad.problem;
  EXPECT_EQ(field(bad, "stones"), "40");
  EXPECT_EQ(field(bad, "check").rfind("FAILED: ", 0), 0u) << field(bad, "check");
}

TEST_F(FileInfoTest, ASnapshotIsDescribed) {
  SnapshotShape cube;
  for (int i = 0; i < 8; ++i) cube.vertices.push_back({i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5});
  cube.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::vector<SnapshotBody> bodies(3);
  for (Gid i = 0; i < 3; ++i) {
    bodies[static_cast<std::size_t>(i)].gid = i;
    bodies[static_cast<std::size_t>(i)].x = {2.0 * static_cast<Real>(i), 0, 0};
  }
  const std::vector<SnapshotWall> walls{{"floor", {0, 0, 0}, {0, 0, 1}}, {"top", {0, 0, 1}, {0, 0, -1}}};
  Box box;
  box.lo = {-1, -1, 0};
  box.hi = {6, 1, 1};
  SnapshotWriter w(dir_.string());
  w.write(0.5, 500, {cube}, bodies, walls, box);
  const FileInfo info = describe_file(w.snapshot_path(0));
  EXPECT_EQ(info.kind, "snapshot");
  EXPECT_TRUE(info.usable) << info.problem;
  EXPECT_EQ(field(info, "time"), "0.5 s");
  EXPECT_EQ(field(info, "step"), "500");
  EXPECT_EQ(field(info, "particles"), "3");
  EXPECT_EQ(field(info, "triangles"), "36");
  EXPECT_EQ(field(info, "walls"), "2 (floor, top)");
  EXPECT_FALSE(info.deck.has_value());
}

SeriesRecord record(int k, const std::vector<Gid> &gids, bool sleeper) {
  SeriesRecord r;
  r.step = 100 * k;
  r.time = 0.25 + 0.5 * k;
  for (Gid g : gids) {
    ProbeState s;
    s.gid = g;
    r.probes.push_back(s);
  }
  if (sleeper) r.sleeper = SleeperState{};
  return r;
}

TEST_F(FileInfoTest, ASeriesIsDescribedWithAndWithoutASleeper) {
  const std::vector<Gid> gids{4, 9};
  {
    SeriesWriter w(file("series.h5"), gids, "[load]\nmax = 3000.0\n", SleeperInfo{10, 300, 3000, 0.05, 12.5});
    for (int k = 0; k < 3; ++k) w.append(record(k, gids, true));
    w.append_cycle({1, 0.05, 0.15, 80, 0.01, 0.02, 0.005});
    w.append_cycle({2, 0.15, 0.25, 81, 0.012, 0.022, 0.006});
    w.close();
  }
  const FileInfo info = describe_file(file("series.h5"));
  EXPECT_EQ(info.kind, "series");
  EXPECT_TRUE(info.usable) << info.problem;
  EXPECT_EQ(field(info, "rows"), "3");
  EXPECT_EQ(field(info, "time range"), "0.25 to 1.25 s");
  EXPECT_EQ(field(info, "probes"), "2 (gids 4, 9)");
  EXPECT_EQ(field(info, "sleeper"), "yes (10 Hz, load 300 to 3000 N from t = 0.05 s, mass 12.5 kg)");
  EXPECT_EQ(field(info, "cycles"), "2");
  ASSERT_TRUE(info.deck.has_value());
  EXPECT_EQ(*info.deck, "[load]\nmax = 3000.0\n");

  {
    SeriesWriter w(file("plain.h5"), {}, "");
    w.close();
  }
  const FileInfo plain = describe_file(file("plain.h5"));
  EXPECT_TRUE(plain.usable) << plain.problem;
  EXPECT_EQ(field(plain, "rows"), "0");
  EXPECT_EQ(field(plain, "time range"), "(no rows)");
  EXPECT_EQ(field(plain, "probes"), "0");
  EXPECT_EQ(field(plain, "sleeper"), "no");
  EXPECT_EQ(field(plain, "cycles"), "0");
}

TEST_F(FileInfoTest, ASeriesMissingADatasetIsDescribedButNotUsable) {
  {
    SeriesWriter w(file("series.h5"), {}, "deck");
    w.append(record(0, {}, false));
    w.close();
  }
  delete_link(file("series.h5"), "/time");
  const FileInfo info = describe_file(file("series.h5"));
  EXPECT_FALSE(info.usable);
  EXPECT_TRUE(has(info.problem, "/time")) << info.problem;
  EXPECT_EQ(field(info, "time range").rfind("unreadable: ", 0), 0u) << field(info, "time range");
  EXPECT_EQ(field(info, "rows"), "1");
  EXPECT_EQ(field(info, "cycles"), "0"); // the fields after the failure are read too
}

TEST_F(FileInfoTest, AFinalStateIsDescribed) {
  particles::ParticleStore store;
  for (Gid g : {7, 2, 30}) {
    particles::Particle p;
    p.gid = g;
    p.mass = 1;
    store.add_owned(p);
  }
  write_final(file("final.h5"), store, 2e-5, 20, "[time]\nsteps = 20\n");
  const FileInfo info = describe_file(file("final.h5"));
  EXPECT_EQ(info.kind, "final state");
  EXPECT_TRUE(info.usable) << info.problem;
  EXPECT_EQ(field(info, "step"), "20");
  EXPECT_EQ(field(info, "time"), "2e-05 s");
  EXPECT_EQ(field(info, "particles"), "3");
  ASSERT_TRUE(info.deck.has_value());
  EXPECT_EQ(*info.deck, "[time]\nsteps = 20\n");
}

} // namespace
