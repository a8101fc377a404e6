// write_final over MPI (run at np = 1..4): particles spread over the ranks in several ways (some
// ranks owning none) give a file identical, dataset by dataset and attribute by attribute, to the
// serial writer's file of the whole set; failures (missing directory, a directory in the way of
// the .tmp, a gid on two ranks) throw polydem::Error naming the path on every rank, never hang,
// and leave no .tmp. Every rank makes the same collective calls whatever it asserts.

#include <gtest/gtest.h>
#include <hdf5.h>
#include <stdlib.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "polydem/core/error.hpp"
#include "polydem/io/final_writer.hpp"
#include "polydem/parallel/comm.hpp"

using namespace polydem;
using polydem::particles::Particle;
using polydem::particles::ParticleStore;
namespace fs = std::filesystem;

namespace {

/// 37 particles with gids 3i+1 in a shuffled order, the same on every rank (seeded).
std::vector<Particle> particle_set(std::size_t n = 37) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Particle> ps(n);
  for (std::size_t i = 0; i < n; ++i) {
    Particle &p = ps[i];
    p.gid = static_cast<Gid>(3 * i + 1);
    p.shape = static_cast<int>(rng() % 7);
    p.scale = 1 + 0.1 * u(rng);
    p.mass = 2 + u(rng);
    p.x = {u(rng), u(rng), u(rng)};
    p.q = normalized(Quat{u(rng), u(rng), u(rng), u(rng)});
    p.v = {u(rng), u(rng), 1e-300 * u(rng)};
    p.omega = {u(rng), u(rng), u(rng)};
    p.force = {9, 9, 9}; // not written
  }
  std::shuffle(ps.begin(), ps.end(), rng);
  return ps;
}

/// Particle i goes to rank owner(i); every rank adds a ghost (never written).
template <class Owner> ParticleStore share(const std::vector<Particle> &ps, int rank, Owner owner) {
  ParticleStore s;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (owner(i) == rank) s.add_owned(ps[i]);
  Particle ghost = ps.empty() ? Particle{} : ps.front();
  ghost.gid = 100000 + rank;
  s.add_ghost(ghost);
  return s;
}

ParticleStore all_of(const std::vector<Particle> &ps) {
  ParticleStore s;
  for (const Particle &p : ps) s.add_owned(p);
  return s;
}

// ---- an independent, generic comparison of two HDF5 files (HDF5 C API, rank 0 only) ----

struct Object {
  H5I_type_t type = H5I_BADID;
  std::string layout; ///< datasets: type, dims, maxdims, layout; and the raw bytes
  std::vector<unsigned char> bytes;
  std::map<std::string, std::string> attrs; ///< name -> type description + value bytes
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
  o.bytes.resize(H5Tget_size(t) * static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
  if (!o.bytes.empty()) {
    EXPECT_GE(H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, o.bytes.data()), 0);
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

/// Every object of the file ("/" included) with its attributes and, for datasets, its bytes.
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
  ASSERT_EQ(e.size(), 10u) << "/ , /particles and its 8 datasets";
  ASSERT_EQ(a.size(), e.size());
  for (const auto &[name, eo] : e) {
    const auto it = a.find(name);
    ASSERT_NE(it, a.end()) << name;
    const Object &ao = it->second;
    EXPECT_EQ(ao.type, eo.type) << name;
    EXPECT_EQ(ao.layout, eo.layout) << name;
    EXPECT_TRUE(ao.bytes == eo.bytes) << name << ": values differ";
    EXPECT_EQ(ao.attrs, eo.attrs) << name;
  }
}

// ---- fixture: one scratch directory shared by all ranks ----

class FinalWriterMPI : public ::testing::Test {
protected:
  void SetUp() override {
    if (comm_.root()) {
      std::string tmpl = (fs::temp_directory_path() / "polydem_final_mpi_XXXXXX").string();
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

  /// Collective write of `ps` spread by `owner`, then (rank 0) compared with a serial write.
  template <class Owner> void expect_like_serial(const std::vector<Particle> &ps, Owner owner) {
    const std::string deck = "[run]\ndt = 1e-6\nname = \"fïnal\"\n";
    const ParticleStore mine = share(ps, comm_.rank(), owner);
    io::write_final(comm_, file("par.h5"), mine, 0.125 + 1e-17, 123456789012, deck);
    EXPECT_FALSE(fs::exists(file("par.h5.tmp")));
    if (!comm_.root()) return;
    io::write_final(file("ser.h5"), all_of(ps), 0.125 + 1e-17, 123456789012, deck);
    expect_same_files(file("ser.h5"), file("par.h5"));
  }

  parallel::Comm comm_ = parallel::Comm::world();
  std::string dir_;
};

TEST_F(FinalWriterMPI, RoundRobinIsTheSerialFile) {
  const int np = comm_.size();
  expect_like_serial(particle_set(), [np](std::size_t i) { return static_cast<int>(i) % np; });
}

TEST_F(FinalWriterMPI, RandomOwnersIsTheSerialFile) {
  const int np = comm_.size();
  std::mt19937 rng(7);
  std::vector<int> owner(37);
  for (int &o : owner) o = static_cast<int>(rng() % static_cast<unsigned>(np + 1)) % np; // rank 0 twice as likely
  expect_like_serial(particle_set(), [&](std::size_t i) { return owner[i]; });
}

TEST_F(FinalWriterMPI, AllOnTheLastRankIsTheSerialFile) {
  const int last = comm_.size() - 1;
  expect_like_serial(particle_set(), [last](std::size_t) { return last; });
}

TEST_F(FinalWriterMPI, NoParticlesAnywhereIsTheSerialFile) {
  expect_like_serial(particle_set(0), [](std::size_t) { return 0; });
}

TEST_F(FinalWriterMPI, MissingDirectoryIsAnErrorOnEveryRank) {
  const std::string path = file("no/such/dir/final.h5");
  const ParticleStore mine =
      share(particle_set(), comm_.rank(), [&](std::size_t i) { return static_cast<int>(i) % comm_.size(); });
  const std::string msg = error_of([&] { io::write_final(comm_, path, mine, 0, 0, "deck"); });
  EXPECT_NE(msg.find(path), std::string::npos) << "rank " << comm_.rank() << ": " << msg;
  comm_.barrier();
  EXPECT_FALSE(fs::exists(file("no")));
}

TEST_F(FinalWriterMPI, FailedWriteKeepsThePreviousFileOnEveryRank) {
  const auto ps = particle_set();
  const ParticleStore mine = share(ps, comm_.rank(), [&](std::size_t i) { return static_cast<int>(i) % comm_.size(); });
  io::write_final(comm_, file("final.h5"), mine, 1.0, 10, "good");
  if (comm_.root()) fs::create_directory(file("final.h5.tmp")); // the temporary cannot be created
  comm_.barrier();
  const std::string msg = error_of([&] { io::write_final(comm_, file("final.h5"), mine, 2.0, 20, "bad"); });
  EXPECT_NE(msg.find(file("final.h5")), std::string::npos) << "rank " << comm_.rank() << ": " << msg;
  if (!comm_.root()) return;
  fs::remove(file("final.h5.tmp"));
  io::write_final(file("ser.h5"), all_of(ps), 1.0, 10, "good");
  expect_same_files(file("ser.h5"), file("final.h5"));
}

TEST_F(FinalWriterMPI, GidOnTwoRanksIsAnErrorOnEveryRank) {
  if (comm_.size() == 1) GTEST_SKIP() << "needs two ranks (a store refuses a duplicate itself)";
  const auto ps = particle_set();
  ParticleStore mine = share(ps, comm_.rank(), [&](std::size_t i) { return static_cast<int>(i) % comm_.size(); });
  if (comm_.rank() == comm_.size() - 1) mine.add_owned(ps[0]); // ps[0] also lives on rank 0
  const std::string path = file("final.h5");
  const std::string msg = error_of([&] { io::write_final(comm_, path, mine, 0, 0, ""); });
  EXPECT_NE(msg.find(path), std::string::npos) << "rank " << comm_.rank() << ": " << msg;
  EXPECT_NE(msg.find("gid " + std::to_string(ps[0].gid)), std::string::npos) << msg;
  comm_.barrier();
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

} // namespace
