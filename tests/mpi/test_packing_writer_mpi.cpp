// The collective write_packing over MPI (run at np = 1..4): a packing's stones split among the
// ranks in several ways (some ranks holding none, each rank's share in shuffled order) give a
// file identical, object by object and attribute by attribute, to the serial writer's file of the
// whole set, and read_packing reads it back as that packing; a gid on two ranks, a bad stone on
// one rank and an unwritable path throw polydem::Error on every rank (the serial writer's message
// for a broken rule), never hang, and leave no file or temporary. Every rank makes the same
// collective calls whatever it asserts.

#include <gtest/gtest.h>
#include <hdf5.h>
#include <stdlib.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "../unit/io/packing_fixture.hpp" // expect_same: a bitwise comparison of two packings
#include "polydem/core/error.hpp"
#include "polydem/io/packing_file.hpp"
#include "polydem/parallel/comm.hpp"

using namespace polydem;
using namespace polydem::io;
namespace fs = std::filesystem;

namespace {

/// A packing of `n` stones (gids 5i + 2 plus a jitter, so not contiguous, stored sorted), 3
/// templates, a report with 5 sieves; the same on every rank (seeded).
Packing packing_of(std::size_t n = 37) {
  std::mt19937_64 rng(20240612);
  std::uniform_real_distribution<Real> u(-1, 1);
  std::normal_distribution<Real> g;
  Packing p;
  const std::pair<const char *, int> kinds[] = {{"ballast_a", 6}, {"sphère", 1}, {"ballast_ç", 11}};
  for (const auto &[name, nv] : kinds) {
    PackedTemplate t{name, 0.003 * (1 + u(rng)), {}};
    for (int v = 0; v < nv; ++v) t.vertices.push_back({0.04 * u(rng), 0.03 * u(rng), 0.02 * u(rng)});
    p.templates.push_back(t);
  }
  for (std::size_t i = 0; i < n; ++i) {
    PackedStone s;
    s.gid = static_cast<Gid>(5 * i + 2 + rng() % 3);
    s.shape = static_cast<int>(rng() % 3);
    s.scale = 1 + 0.25 * u(rng);
    s.x = {0.5 * u(rng), 0.4 * u(rng), 0.3 * (1 + u(rng)) + 1e-300};
    s.q = normalized(Quat{g(rng), g(rng), g(rng), g(rng)});
    p.stones.push_back(s);
  }
  p.material = "granite – ünïcode";
  p.box.lo = {-0.5 + 0.01 * u(rng), -0.4, 0};
  p.box.hi = {0.5, 0.4 + 0.01 * u(rng), 0.7 / 3};
  p.box.periodic = {true, true, false};
  PackingReport &r = p.report;
  r.count = static_cast<int>(n);
  r.mass = 98.7 * (1 + u(rng));
  r.thickness = 0.3 + 0.01 * u(rng);
  r.target_thickness = 0.3;
  r.porosity = 0.4 + 0.01 * u(rng);
  r.max_speed = 1e-3 * (1 + u(rng));
  r.ke_per_particle = 1e-7 * (1 + u(rng));
  r.speed_threshold = 5e-3;
  r.ke_threshold = 1e-6 / 3;
  r.time = 2.5 + u(rng);
  for (int k = 0; k < 5; ++k) {
    r.sieve.push_back(0.0224 * (k + 1) + 1e-5 * u(rng));
    r.target_passing.push_back(k / 4.0);
    r.achieved_passing.push_back(k / 4.0 + 0.01 * u(rng));
  }
  p.deck = "[ballast]\nname = \"pâcking\"\nseed = 7\n";
  return p;
}

/// The stones of `p` that rank `rank` holds under `owner`, in a shuffled order (seeded by rank).
template <class Owner> std::vector<PackedStone> share(const Packing &p, int rank, Owner owner) {
  std::vector<PackedStone> mine;
  for (std::size_t i = 0; i < p.stones.size(); ++i)
    if (owner(i) == rank) mine.push_back(p.stones[i]);
  std::mt19937 rng(static_cast<unsigned>(100 + rank));
  std::shuffle(mine.begin(), mine.end(), rng);
  return mine;
}

/// p without its stones: what every rank passes besides its share.
Packing metadata(Packing p) {
  p.stones.clear();
  return p;
}

// ---- an independent, generic comparison of two HDF5 files (HDF5 C API, rank 0 only) ----

struct Object {
  H5I_type_t type = H5I_BADID;
  std::string layout; ///< datasets: type, dims, maxdims, layout
  std::vector<unsigned char> bytes;
  std::vector<std::string> strings;         ///< variable-length string datasets, by value
  std::map<std::string, std::string> attrs; ///< name -> type description + value
};

std::string describe_type(hid_t t) {
  std::string d = "class " + std::to_string(H5Tget_class(t)) + " size " + std::to_string(H5Tget_size(t));
  if (H5Tget_class(t) == H5T_STRING)
    d += " vlen " + std::to_string(H5Tis_variable_str(t)) + " cset " + std::to_string(H5Tget_cset(t));
  else
    d += " order " + std::to_string(H5Tget_order(t));
  return d;
}

std::string read_attr(hid_t loc, const char *name) {
  const hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  const hid_t t = H5Aget_type(a), s = H5Aget_space(a);
  std::string out = describe_type(t) + " npoints " + std::to_string(H5Sget_simple_extent_npoints(s)) + " = ";
  if (H5Tget_class(t) == H5T_STRING && H5Tis_variable_str(t) > 0) {
    char *text = nullptr;
    EXPECT_GE(H5Aread(a, t, &text), 0) << name;
    out += text ? text : "<null>";
    H5free_memory(text);
  } else {
    std::vector<char> raw(H5Tget_size(t) * static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
    EXPECT_GE(H5Aread(a, t, raw.data()), 0) << name;
    out.append(raw.begin(), raw.end());
  }
  H5Sclose(s);
  H5Tclose(t);
  H5Aclose(a);
  return out;
}

herr_t collect_attr(hid_t loc, const char *name, const H5A_info_t *, void *data) {
  (*static_cast<std::map<std::string, std::string> *>(data))[name] = read_attr(loc, name);
  return 0;
}

void read_dataset(hid_t d, Object &o) {
  const hid_t t = H5Dget_type(d), s = H5Dget_space(d), p = H5Dget_create_plist(d);
  std::vector<hsize_t> dims(8), maxdims(8);
  const int rank = H5Sget_simple_extent_dims(s, dims.data(), maxdims.data());
  o.layout = describe_type(t) + " layout " + std::to_string(H5Pget_layout(p)) + " dims";
  for (int k = 0; k < rank; ++k) o.layout += " " + std::to_string(dims[k]) + "/" + std::to_string(maxdims[k]);
  const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(s));
  if (H5Tget_class(t) == H5T_STRING && H5Tis_variable_str(t) > 0) {
    std::vector<char *> text(n, nullptr);
    if (n > 0) {
      EXPECT_GE(H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()), 0);
    }
    for (char *c : text) {
      o.strings.push_back(c ? c : "<null>");
      H5free_memory(c);
    }
  } else {
    o.bytes.resize(H5Tget_size(t) * n);
    if (!o.bytes.empty()) {
      EXPECT_GE(H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, o.bytes.data()), 0);
    }
  }
  H5Pclose(p);
  H5Sclose(s);
  H5Tclose(t);
}

herr_t collect_object(hid_t file, const char *name, const H5L_info_t *, void *data) {
  auto &objects = *static_cast<std::map<std::string, Object> *>(data);
  Object &o = objects[name];
  const hid_t id = H5Oopen(file, name, H5P_DEFAULT);
  o.type = H5Iget_type(id);
  if (o.type == H5I_DATASET) read_dataset(id, o);
  H5Aiterate2(id, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_attr, &o.attrs);
  H5Oclose(id);
  return 0;
}

/// Every object of the file ("/" included) with its attributes and, for datasets, its values.
std::map<std::string, Object> read_all(const std::string &path) {
  std::map<std::string, Object> objects;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0) << path;
  if (f < 0) return objects;
  objects["/"].type = H5I_GROUP;
  H5Aiterate2(f, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_attr, &objects["/"].attrs);
  H5Lvisit(f, H5_INDEX_NAME, H5_ITER_INC, collect_object, &objects);
  H5Fclose(f);
  return objects;
}

void expect_same_files(const std::string &expected, const std::string &actual) {
  const auto e = read_all(expected), a = read_all(actual);
  ASSERT_EQ(e.size(), 17u) << "/, /box, /report and 3 datasets, /stones and 5, /templates and 4";
  ASSERT_EQ(a.size(), e.size());
  for (const auto &[name, eo] : e) {
    const auto it = a.find(name);
    ASSERT_NE(it, a.end()) << name;
    const Object &ao = it->second;
    EXPECT_EQ(ao.type, eo.type) << name;
    EXPECT_EQ(ao.layout, eo.layout) << name;
    EXPECT_TRUE(ao.bytes == eo.bytes) << name << ": values differ";
    EXPECT_EQ(ao.strings, eo.strings) << name;
    EXPECT_EQ(ao.attrs, eo.attrs) << name;
  }
}

// ---- fixture: one scratch directory shared by all ranks ----

class PackingWriterMPI : public ::testing::Test {
protected:
  void SetUp() override {
    if (comm_.root()) {
      std::string tmpl = (fs::temp_directory_path() / "polydem_packing_mpi_XXXXXX").string();
      ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
      dir_ = tmpl;
    }
    comm_.broadcast(dir_, 0);
  }
  void TearDown() override {
    comm_.barrier();
    if (comm_.root()) fs::remove_all(dir_);
  }
  std::string file(const std::string &name) const { return (fs::path(dir_) / name).string(); }

  /// The message of the Error thrown by f on this rank, or "".
  template <class F> static std::string error_of(F f) {
    try {
      f();
    } catch (const Error &e) {
      return e.what();
    }
    return "";
  }

  /// Collective write of p's stones spread by `owner`, then (rank 0) compared with a serial write
  /// of the whole packing and read back.
  template <class Owner> void expect_like_serial(const Packing &p, Owner owner) {
    const std::vector<PackedStone> mine = share(p, comm_.rank(), owner);
    write_packing(comm_, file("par.h5"), metadata(p), mine);
    EXPECT_FALSE(fs::exists(file("par.h5.tmp")));
    if (!comm_.root()) return;
    write_packing(file("ser.h5"), p);
    expect_same_files(file("ser.h5"), file("par.h5"));
    test::expect_same(read_packing(file("par.h5")), p);
  }

  /// A collective write that must fail: the message on this rank, checked to name the path, with
  /// neither the file nor its temporary left.
  std::string failed_write(const std::string &path, const Packing &meta, const std::vector<PackedStone> &mine) {
    const std::string msg = error_of([&] { write_packing(comm_, path, meta, mine); });
    EXPECT_NE(msg.find(path), std::string::npos) << "rank " << comm_.rank() << ": " << msg;
    comm_.barrier();
    EXPECT_FALSE(fs::exists(path));
    EXPECT_FALSE(fs::exists(path + ".tmp"));
    return msg;
  }

  /// The same message on every rank: rank 0's, broadcast.
  std::string on_root(std::string msg) const {
    comm_.broadcast(msg, 0);
    return msg;
  }

  parallel::Comm comm_ = parallel::Comm::world();
  std::string dir_;
};

TEST_F(PackingWriterMPI, RandomSplitsAreTheSerialFile) {
  const int np = comm_.size();
  const Packing p = packing_of();
  for (unsigned seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    std::mt19937 rng(seed);
    std::vector<int> owner(p.stones.size());
    for (int &o : owner) o = static_cast<int>(rng() % static_cast<unsigned>(np + 1)) % np; // rank 0 twice as likely
    expect_like_serial(p, [&](std::size_t i) { return owner[i]; });
  }
}

TEST_F(PackingWriterMPI, ContiguousSlicesWithTheLastRankEmptyAreTheSerialFile) {
  const int np = comm_.size(), busy = std::max(np - 1, 1);
  const Packing p = packing_of();
  const std::size_t n = p.stones.size();
  expect_like_serial(p, [&](std::size_t i) { return static_cast<int>(i * static_cast<std::size_t>(busy) / n); });
}

TEST_F(PackingWriterMPI, AllOnTheLastRankIsTheSerialFile) {
  const int last = comm_.size() - 1;
  expect_like_serial(packing_of(), [last](std::size_t) { return last; });
}

TEST_F(PackingWriterMPI, NoStonesAnywhereIsTheSerialFile) {
  expect_like_serial(packing_of(0), [](std::size_t) { return 0; });
}

TEST_F(PackingWriterMPI, RewritingReplacesTheFile) {
  const int np = comm_.size();
  const Packing a = packing_of(20), b = packing_of();
  const auto round_robin = [np](std::size_t i) { return static_cast<int>(i) % np; };
  write_packing(comm_, file("par.h5"), metadata(a), share(a, comm_.rank(), round_robin));
  expect_like_serial(b, round_robin);
}

TEST_F(PackingWriterMPI, GidOnTwoRanksIsAnErrorOnEveryRank) {
  if (comm_.size() == 1) GTEST_SKIP() << "needs two ranks";
  const Packing p = packing_of();
  std::vector<PackedStone> mine =
      share(p, comm_.rank(), [&](std::size_t i) { return static_cast<int>(i) % comm_.size(); });
  if (comm_.rank() == comm_.size() - 1) mine.push_back(p.stones[3]); // stone 3 also lives on rank 3 % np
  const std::string msg = failed_write(file("packing.h5"), metadata(p), mine);
  EXPECT_EQ(msg, on_root(msg)) << "rank " << comm_.rank();
  EXPECT_NE(msg.find("/stones/gid[4] = " + std::to_string(p.stones[3].gid)), std::string::npos) << msg;
}

TEST_F(PackingWriterMPI, BadStoneOnOneRankIsTheSerialErrorOnEveryRank) {
  Packing p = packing_of();
  p.stones[29].scale = -1; // row 29
  p.stones[30].shape = 3;  // row 30: a later row, reported second
  p.stones[8].q = {1, 1, 0, 0};
  const std::string serial = error_of([&] { write_packing(file("packing.h5"), p); });
  ASSERT_NE(serial.find("/stones/quaternion[8] has norm"), std::string::npos) << serial;
  const int last = comm_.size() - 1;
  // Row 8 on the last rank, the other bad rows on rank 0.
  const auto owner = [last](std::size_t i) { return i == 8 ? last : 0; };
  std::string msg = failed_write(file("packing.h5"), metadata(p), share(p, comm_.rank(), owner));
  EXPECT_EQ(msg, serial) << "rank " << comm_.rank();
  p.stones[8] = packing_of().stones[8];
  const std::string serial2 = error_of([&] { write_packing(file("packing.h5"), p); });
  msg = failed_write(file("packing.h5"), metadata(p), share(p, comm_.rank(), owner));
  EXPECT_EQ(msg, serial2) << "rank " << comm_.rank();
  EXPECT_NE(msg.find("/stones/scale[29]"), std::string::npos) << msg;
}

TEST_F(PackingWriterMPI, BadMetadataIsTheSerialErrorOnEveryRank) {
  Packing p = packing_of();
  p.report.achieved_passing.pop_back();
  const std::string serial = error_of([&] { write_packing(file("packing.h5"), p); });
  const std::string msg =
      failed_write(file("packing.h5"), metadata(p),
                   share(p, comm_.rank(), [&](std::size_t i) { return static_cast<int>(i) % comm_.size(); }));
  EXPECT_EQ(msg, serial);
  EXPECT_NE(msg.find("5 sieves, 5 target and 4 achieved"), std::string::npos) << msg;
}

TEST_F(PackingWriterMPI, UnwritablePathIsAnErrorOnEveryRank) {
  const Packing p = packing_of();
  const auto mine = share(p, comm_.rank(), [&](std::size_t i) { return static_cast<int>(i) % comm_.size(); });
  failed_write(file("no/such/dir/packing.h5"), metadata(p), mine);
  EXPECT_FALSE(fs::exists(file("no")));
  if (comm_.root()) {
    std::ofstream(file("plain.txt")) << "a file, not a directory\n";
  }
  comm_.barrier();
  failed_write(file("plain.txt/packing.h5"), metadata(p), mine);
}

TEST_F(PackingWriterMPI, FailedWriteKeepsThePreviousFileOnEveryRank) {
  const Packing good = packing_of(20), bad = packing_of();
  const auto round_robin = [&](std::size_t i) { return static_cast<int>(i) % comm_.size(); };
  write_packing(comm_, file("packing.h5"), metadata(good), share(good, comm_.rank(), round_robin));
  if (comm_.root()) fs::create_directory(file("packing.h5.tmp")); // the temporary cannot be created
  comm_.barrier();
  const std::string msg =
      error_of([&] { write_packing(comm_, file("packing.h5"), metadata(bad), share(bad, comm_.rank(), round_robin)); });
  EXPECT_NE(msg.find(file("packing.h5")), std::string::npos) << "rank " << comm_.rank() << ": " << msg;
  EXPECT_EQ(msg, on_root(msg)) << "rank " << comm_.rank();
  if (!comm_.root()) return;
  fs::remove(file("packing.h5.tmp"));
  test::expect_same(read_packing(file("packing.h5")), good);
}

} // namespace
