#include "polydem/io/final_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <functional>
#include <numeric>
#include <optional>
#include <type_traits>

#include <fmt/format.h>

#include "agreement.hpp"
#include "atomic_file.hpp"
#include "h5_handle.hpp"
#include "polydem/core/error.hpp"

namespace polydem::io {

static_assert(std::is_same_v<Real, double> && std::is_same_v<Gid, std::int64_t>, "the datasets are float64 and int64");

namespace {

constexpr const char *format_tag = "polydem-final-1";

/// This rank's owned particles sorted by gid, as the datasets' rows (native, row-major).
struct Rows {
  std::vector<std::int64_t> gid;
  std::vector<std::int32_t> shape;
  std::vector<Real> x, q, v, omega, scale, mass;
};

Rows sorted_rows(const particles::ParticleStore &s) {
  std::vector<int> order(static_cast<std::size_t>(s.n_owned()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return s.gid[a] < s.gid[b]; });
  Rows r;
  for (int i : order) {
    r.gid.push_back(s.gid[i]);
    r.shape.push_back(static_cast<std::int32_t>(s.shape[i]));
    r.x.insert(r.x.end(), {s.x[i].x, s.x[i].y, s.x[i].z});
    r.q.insert(r.q.end(), {s.q[i].w, s.q[i].x, s.q[i].y, s.q[i].z});
    r.v.insert(r.v.end(), {s.v[i].x, s.v[i].y, s.v[i].z});
    r.omega.insert(r.omega.end(), {s.omega[i].x, s.omega[i].y, s.omega[i].z});
    r.scale.push_back(s.scale[i]);
    r.mass.push_back(s.mass[i]);
  }
  return r;
}

/// Writes one dataset: (name, kind, columns (0: a vector), data, units).
using PutArray = std::function<void(const char *, h5::Kind, hsize_t, const void *, const char *)>;

void write_attributes(const h5::Handle &file, const std::string &path, Real time, std::int64_t step,
                      const std::string &deck_text) {
  const h5::Where root{path, "/"};
  h5::write_attribute(file, root, "format", std::string(format_tag));
  h5::write_attribute(file, root, "deck", deck_text);
  h5::write_attribute(file, root, "time", time);
  h5::write_attribute(file, root, "step", step);
}

/// The datasets of /particles, in file order.
void write_datasets(const Rows &r, const PutArray &put) {
  using h5::Kind;
  put("/particles/gid", Kind::Int64, 0, r.gid.data(), "1");
  put("/particles/shape_id", Kind::Int32, 0, r.shape.data(), "1");
  put("/particles/position", Kind::Float64, 3, r.x.data(), "m");
  put("/particles/quaternion", Kind::Float64, 4, r.q.data(), "1");
  put("/particles/velocity", Kind::Float64, 3, r.v.data(), "m/s");
  put("/particles/angular_velocity", Kind::Float64, 3, r.omega.data(), "rad/s");
  put("/particles/scale", Kind::Float64, 0, r.scale.data(), "1");
  put("/particles/mass", Kind::Float64, 0, r.mass.data(), "kg");
}

std::vector<hsize_t> shape_of(hsize_t n, hsize_t cols) {
  return cols == 0 ? std::vector<hsize_t>{n} : std::vector<hsize_t>{n, cols};
}

void write_file(const std::string &path, const Rows &r, Real time, std::int64_t step, const std::string &deck_text) {
  h5::Quiet quiet;
  h5::Handle file = h5::create_file(path);
  write_attributes(file, path, time, step, deck_text);
  h5::create_group(file, path, "/particles");
  const hsize_t n = r.gid.size();
  write_datasets(r, [&](const char *name, h5::Kind kind, hsize_t cols, const void *data, const char *units) {
    h5::write_array(file, path, name, kind, shape_of(n, cols), data, units);
  });
  file.close({path, ""});
}

void write_serial(const std::string &path, const Rows &r, Real time, std::int64_t step, const std::string &deck) {
  const std::string tmp = path + ".tmp";
  try {
    write_file(tmp, r, time, step, deck);
    publish(tmp, path);
  } catch (...) {
    remove_tmp(tmp);
    throw;
  }
}

/// Row positions of this rank's (sorted) gids in the sorted union of all ranks' gids.
std::vector<hsize_t> global_rows(const parallel::Comm &comm, const std::string &path, const std::vector<Gid> &mine,
                                 hsize_t &total) {
  std::vector<Gid> all = comm.allgather<Gid>(mine);
  std::sort(all.begin(), all.end());
  const auto dup = std::adjacent_find(all.begin(), all.end());
  POLYDEM_VERIFY(dup == all.end(), fmt::format("final: cannot write '{}': gid {} is owned by more than one rank", path,
                                               dup == all.end() ? Gid{0} : *dup));
  total = all.size();
  std::vector<hsize_t> rows;
  rows.reserve(mine.size());
  for (Gid g : mine) rows.push_back(static_cast<hsize_t>(std::lower_bound(all.begin(), all.end(), g) - all.begin()));
  return rows;
}

void write_collective(const parallel::Comm &comm, const std::string &path, const Rows &r, Real time, std::int64_t step,
                      std::string deck) {
  hsize_t n = 0;
  const std::vector<hsize_t> rows = global_rows(comm, path, r.gid, n); // the same verdict on every rank
  std::vector<Real> t{time};
  std::vector<std::int64_t> s{step};
  comm.broadcast(t, 0); // attributes are written by all ranks and must agree
  comm.broadcast(s, 0);
  comm.broadcast(deck, 0);

  const std::string tmp = path + ".tmp";
  const MPI_Comm mpi = *static_cast<const MPI_Comm *>(comm.native());
  std::optional<h5::Quiet> quiet;
  h5::Handle file;
  Agreement ok(comm); // every step below is taken by all ranks or by none
  ok.step([&] { quiet.emplace(); });
  ok.step([&] { file = h5::create_file(tmp, mpi); });
  ok.step([&] { write_attributes(file, tmp, t[0], s[0], deck); });
  ok.step([&] { h5::create_group(file, tmp, "/particles"); });
  write_datasets(r, [&](const char *name, h5::Kind kind, hsize_t cols, const void *data, const char *units) {
    ok.step([&] { h5::write_rows(file, tmp, name, kind, shape_of(n, cols), rows, data, units); });
  });
  ok.step([&] { file.close({tmp, ""}); }); // collective H5Fclose
  ok.step([&] {
    if (comm.root()) publish(tmp, path);
  });
  if (ok.failed()) {
    file = h5::Handle(); // collective close, errors ignored, before the .tmp goes
    if (comm.root()) remove_tmp(tmp);
    ok.raise();
  }
}

} // namespace

void write_final(const parallel::Comm &comm, const std::string &path, const particles::ParticleStore &store, Real time,
                 std::int64_t step, const std::string &deck_text) {
  const Rows rows = sorted_rows(store);
  if (comm.serial())
    write_serial(path, rows, time, step, deck_text);
  else
    write_collective(comm, path, rows, time, step, deck_text);
}

void write_final(const std::string &path, const particles::ParticleStore &store, Real time, std::int64_t step,
                 const std::string &deck_text) {
  write_final(parallel::Comm{}, path, store, time, step, deck_text);
}

} // namespace polydem::io
