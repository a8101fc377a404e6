// write_packing and the rules of a packing (packing_check.hpp); read_packing is in
// packing_read.cpp.

#include "polydem/io/packing_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string_view>
#include <type_traits>

#include <fmt/format.h>

#include "agreement.hpp"
#include "atomic_file.hpp"
#include "h5_handle.hpp"
#include "packing_check.hpp"
#include "polydem/core/error.hpp"
#include "template_group.hpp"

namespace polydem::io {

static_assert(std::is_same_v<Real, double> && std::is_same_v<Gid, std::int64_t>, "the datasets are float64 and int64");

namespace packing {

namespace {

class Checker {
public:
  explicit Checker(const std::string &path) : path_(path) {}
  [[noreturn]] void fail(std::string_view object, std::string_view what) const {
    throw Error(fmt::format("packing '{}': {} {}", path_, object, what));
  }
  void finite(Real v, std::string_view object) const {
    if (!std::isfinite(v)) fail(object, fmt::format("is {}, not a finite number", v));
  }
  /// Element `i` (or row `i`, component `c`) of the dataset `name`, checked finite.
  void finite(Real v, const char *name, std::size_t i) const {
    if (!std::isfinite(v)) fail(fmt::format("{}[{}]", name, i), fmt::format("is {}, not a finite number", v));
  }
  void finite(const Vec3 &v, const char *name, std::size_t i) const {
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(v[c]))
        fail(fmt::format("{}[{}, {}]", name, i, c), fmt::format("is {}, not a finite number", v[c]));
  }

private:
  const std::string &path_;
};

void check_templates(const Checker &c, const std::vector<PackedTemplate> &templates) {
  std::size_t row = 0; // of /templates/vertices
  for (std::size_t t = 0; t < templates.size(); ++t) {
    const PackedTemplate &tp = templates[t];
    c.finite(tp.radius, "/templates/radius", t);
    if (tp.radius < 0) c.fail(fmt::format("/templates/radius[{}]", t), fmt::format("= {} is negative", tp.radius));
    if (tp.vertices.empty())
      c.fail("/templates/vertex_offsets", fmt::format("gives template {} ('{}') no vertices", t, tp.name));
    for (const Vec3 &v : tp.vertices) c.finite(v, "/templates/vertices", row++);
  }
}

/// The rules of one stone, row `i` of /stones (all but the gids' order).
void check_stone(const Checker &c, const PackedStone &s, std::size_t i, std::size_t n_templates) {
  if (s.shape < 0 || static_cast<std::size_t>(s.shape) >= n_templates)
    c.fail(fmt::format("/stones/shape[{}]", i),
           fmt::format("= {} (stone gid {}) is outside [0, {}): not one of the {} templates", s.shape, s.gid,
                       n_templates, n_templates));
  c.finite(s.scale, "/stones/scale", i);
  if (s.scale <= 0) c.fail(fmt::format("/stones/scale[{}]", i), fmt::format("= {} is not positive", s.scale));
  c.finite(s.x, "/stones/position", i);
  const Real q[4] = {s.q.w, s.q.x, s.q.y, s.q.z};
  for (int k = 0; k < 4; ++k)
    if (!std::isfinite(q[k]))
      c.fail(fmt::format("/stones/quaternion[{}, {}]", i, k), fmt::format("is {}, not a finite number", q[k]));
  const Real norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (std::abs(norm - 1) > 1e-6)
    c.fail(fmt::format("/stones/quaternion[{}]", i), fmt::format("has norm {}, not a unit quaternion", norm));
}

[[noreturn]] void fail_order(const Checker &c, std::size_t row, Gid gid, Gid previous) {
  c.fail(fmt::format("/stones/gid[{}]", row),
         fmt::format("= {} follows {}: the gids must be strictly increasing", gid, previous));
}

void check_stones(const Checker &c, const std::vector<PackedStone> &stones, std::size_t n_templates) {
  for (std::size_t i = 0; i < stones.size(); ++i) {
    if (i > 0 && stones[i].gid <= stones[i - 1].gid) fail_order(c, i, stones[i].gid, stones[i - 1].gid);
    check_stone(c, stones[i], i, n_templates);
  }
}

/// The box and the templates: the rules checked before the stones'.
void check_head(const Checker &c, const Packing &p) {
  for (int a = 0; a < 3; ++a) {
    c.finite(p.box.lo[a], fmt::format("/box attribute 'lo'[{}]", a));
    c.finite(p.box.hi[a], fmt::format("/box attribute 'hi'[{}]", a));
    if (!(p.box.lo[a] < p.box.hi[a]))
      c.fail("/box", fmt::format("has lo[{0}] = {1} not below hi[{0}] = {2}", a, p.box.lo[a], p.box.hi[a]));
  }
  check_templates(c, p.templates);
}

void check_report(const Checker &c, const PackingReport &r) {
  if (r.count < 0) c.fail("/report attribute 'count'", fmt::format("= {} is negative", r.count));
  for (const auto &[name, member] : report_scalars) c.finite(r.*member, fmt::format("/report attribute '{}'", name));
  if (r.target_passing.size() != r.sieve.size() || r.achieved_passing.size() != r.sieve.size())
    c.fail("/report", fmt::format("has {} sieves, {} target and {} achieved passing fractions; they must be equal",
                                  r.sieve.size(), r.target_passing.size(), r.achieved_passing.size()));
  for (std::size_t k = 0; k < r.sieve.size(); ++k) {
    c.finite(r.sieve[k], "/report/sieve", k);
    c.finite(r.target_passing[k], "/report/target_passing", k);
    c.finite(r.achieved_passing[k], "/report/achieved_passing", k);
  }
}

/// Collective: the rules of the packing made of p's metadata and every rank's `local` stones
/// (sorted by gid; their rows in the file are `rows`, `all` is every rank's gids sorted). Throws
/// the same Error on every rank: the message of the first rule broken in the serial check's
/// order (the box and templates, then the stones row by row, then the report).
void check_collective(const parallel::Comm &comm, const std::string &path, const Packing &p,
                      const std::vector<PackedStone> &local, const std::vector<Gid> &all,
                      const std::vector<hsize_t> &rows) {
  const Checker c(path);
  constexpr std::int64_t none = std::numeric_limits<std::int64_t>::max();
  // Keys in file order: -1 the head, 2 row the gids' order at row, 2 row + 1 the other rules of
  // a row, 2 n + 2 the report. This rank's lowest failing key and its message:
  std::int64_t key = none;
  std::string msg;
  const auto attempt = [&](std::int64_t k, const auto &f) {
    if (k >= key) return;
    try {
      f();
    } catch (const Error &e) {
      key = k;
      msg = e.what();
    }
  };
  attempt(-1, [&] { check_head(c, p); });
  const auto dup = std::adjacent_find(all.begin(), all.end()); // every rank sees the same
  if (dup != all.end()) {
    const auto row = static_cast<std::size_t>(dup - all.begin()) + 1;
    attempt(2 * static_cast<std::int64_t>(row), [&] { fail_order(c, row, *dup, *dup); });
  }
  for (std::size_t i = 0; i < local.size(); ++i) {
    const auto row = static_cast<std::int64_t>(rows[i]);
    attempt(2 * row + 1, [&] { check_stone(c, local[i], rows[i], p.templates.size()); });
  }
  attempt(2 * static_cast<std::int64_t>(all.size()) + 2, [&] { check_report(c, p.report); });
  const std::int64_t lowest = comm.min(key);
  if (lowest == none) return;
  comm.broadcast(msg, comm.first(key == lowest));
  throw Error(msg);
}

} // namespace

void check(const Packing &p, const std::string &path) {
  const Checker c(path);
  check_head(c, p);
  check_stones(c, p.stones, p.templates.size());
  check_report(c, p.report);
}

} // namespace packing

namespace {

/// A 1-D attribute of 3 values on the object `w.object`.
void write_attribute3(const h5::Handle &file, const h5::Where &w, const char *name, h5::Kind kind, const void *data) {
  const std::string action = fmt::format("write attribute '{}' of", name);
  const std::string object(w.object);
  const hsize_t n = 3;
  h5::Handle space(h5::check_id(H5Screate_simple(1, &n, nullptr), w, action), H5Sclose);
  h5::Handle attr(h5::check_id(H5Acreate_by_name(file.get(), object.c_str(), name, h5::file_type(kind), space.get(),
                                                 H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                               w, action),
                  H5Aclose);
  h5::check(H5Awrite(attr.get(), h5::mem_type(kind), data), w, action);
  attr.close(w);
}

void write_box(const h5::Handle &file, const std::string &path, const Box &box) {
  h5::create_group(file, path, "/box");
  const h5::Where w{path, "/box"};
  const Real lo[3] = {box.lo.x, box.lo.y, box.lo.z}, hi[3] = {box.hi.x, box.hi.y, box.hi.z};
  const std::int32_t periodic[3] = {box.periodic[0], box.periodic[1], box.periodic[2]};
  write_attribute3(file, w, "lo", h5::Kind::Float64, lo);
  write_attribute3(file, w, "hi", h5::Kind::Float64, hi);
  write_attribute3(file, w, "periodic", h5::Kind::Int32, periodic);
}

/// Stones as the datasets' rows (native, row-major).
struct StoneRows {
  std::vector<std::int64_t> gid;
  std::vector<std::int32_t> shape;
  std::vector<Real> scale, position, quaternion;
};

StoneRows stone_rows(std::span<const PackedStone> stones) {
  StoneRows r;
  for (const PackedStone &s : stones) {
    r.gid.push_back(s.gid);
    r.shape.push_back(static_cast<std::int32_t>(s.shape));
    r.scale.push_back(s.scale);
    r.position.insert(r.position.end(), {s.x.x, s.x.y, s.x.z});
    r.quaternion.insert(r.quaternion.end(), {s.q.w, s.q.x, s.q.y, s.q.z});
  }
  return r;
}

/// Writes one dataset of /stones: (name, kind, columns (0: a vector), data, units).
using PutStones = std::function<void(const char *, h5::Kind, hsize_t, const void *, const char *)>;

/// The datasets of /stones, in file order.
void write_stones(const StoneRows &r, const PutStones &put) {
  using h5::Kind;
  put("/stones/gid", Kind::Int64, 0, r.gid.data(), "1");
  put("/stones/shape", Kind::Int32, 0, r.shape.data(), "1");
  put("/stones/scale", Kind::Float64, 0, r.scale.data(), "1");
  put("/stones/position", Kind::Float64, 3, r.position.data(), "m");
  put("/stones/quaternion", Kind::Float64, 4, r.quaternion.data(), "1");
}

std::vector<hsize_t> shape_of(hsize_t n, hsize_t cols) {
  return cols == 0 ? std::vector<hsize_t>{n} : std::vector<hsize_t>{n, cols};
}

void write_report(const h5::Handle &file, const std::string &path, const PackingReport &r) {
  using h5::Kind;
  h5::create_group(file, path, "/report");
  const h5::Where w{path, "/report"};
  h5::write_attribute(file, w, "count", static_cast<std::int64_t>(r.count));
  for (const auto &[name, member] : packing::report_scalars) h5::write_attribute(file, w, name, r.*member);
  const hsize_t k = r.sieve.size();
  h5::write_array(file, path, "/report/sieve", Kind::Float64, {k}, r.sieve.data(), "m");
  h5::write_array(file, path, "/report/target_passing", Kind::Float64, {k}, r.target_passing.data(), "1");
  h5::write_array(file, path, "/report/achieved_passing", Kind::Float64, {k}, r.achieved_passing.data(), "1");
}

/// The root attributes, /box and /templates.
void write_head(const h5::Handle &file, const std::string &path, const Packing &p) {
  const h5::Where root{path, "/"};
  h5::write_attribute(file, root, "format", std::string(packing::format_tag));
  h5::write_attribute(file, root, "deck", p.deck);
  h5::write_attribute(file, root, "material", p.material);
  write_box(file, path, p.box);
  write_templates(file, path, p.templates);
}

void write_file(const std::string &path, const Packing &p, std::span<const PackedStone> stones) {
  h5::Quiet quiet;
  h5::Handle file = h5::create_file(path);
  write_head(file, path, p);
  h5::create_group(file, path, "/stones");
  const hsize_t n = stones.size();
  write_stones(stone_rows(stones),
               [&](const char *name, h5::Kind kind, hsize_t cols, const void *data, const char *units) {
                 h5::write_array(file, path, name, kind, shape_of(n, cols), data, units);
               });
  write_report(file, path, p.report);
  h5::flush(file, path);
  file.close({path, ""});
}

/// The serial write of a checked packing: p's metadata and `stones` (sorted by gid).
void write_serial(const std::string &path, const Packing &p, std::span<const PackedStone> stones) {
  const std::string tmp = path + ".tmp";
  try {
    write_file(tmp, p, stones);
    publish(tmp, path);
  } catch (const Error &e) {
    remove_tmp(tmp);
    throw Error(fmt::format("packing '{}': cannot write it: {}", path, e.what()));
  } catch (...) {
    remove_tmp(tmp);
    throw;
  }
}

/// The collective write: the stones by every rank at their rows (parallel HDF5), then the rest
/// by rank 0 alone (sec2: parallel HDF5 1.10 cannot write /templates/name, variable-length
/// strings), then rank 0 syncs and renames the temporary.
void write_collective(const parallel::Comm &comm, const std::string &path, const Packing &p,
                      const std::vector<PackedStone> &local) {
  std::vector<Gid> mine_gids;
  mine_gids.reserve(local.size());
  for (const PackedStone &s : local) mine_gids.push_back(s.gid);
  std::vector<Gid> all = comm.allgather<Gid>(mine_gids);
  std::sort(all.begin(), all.end());
  std::vector<hsize_t> rows; // this rank's rows in the file
  rows.reserve(local.size());
  for (Gid g : mine_gids)
    rows.push_back(static_cast<hsize_t>(std::lower_bound(all.begin(), all.end(), g) - all.begin()));
  packing::check_collective(comm, path, p, local, all, rows); // before any file is touched, the same verdict on all

  const std::string tmp = path + ".tmp";
  const MPI_Comm mpi = *static_cast<const MPI_Comm *>(comm.native());
  const hsize_t n = all.size();
  const StoneRows r = stone_rows(local);
  std::optional<h5::Quiet> quiet;
  h5::Handle file;
  Agreement ok(comm); // every step below is taken by all ranks or by none
  ok.step([&] { quiet.emplace(); });
  ok.step([&] { file = h5::create_file(tmp, mpi); });
  ok.step([&] { h5::create_group(file, tmp, "/stones"); });
  write_stones(r, [&](const char *name, h5::Kind kind, hsize_t cols, const void *data, const char *units) {
    ok.step([&] { h5::write_rows(file, tmp, name, kind, shape_of(n, cols), rows, data, units); });
  });
  finish_collective(ok, comm, file, tmp, path, "packing", [&](const h5::Handle &f) {
    write_head(f, tmp, p);
    write_report(f, tmp, p.report);
  });
}

} // namespace

void write_packing(const std::string &path, const Packing &p) {
  packing::check(p, path); // before any file is touched
  write_serial(path, p, p.stones);
}

void write_packing(const parallel::Comm &comm, const std::string &path, const Packing &p,
                   std::span<const PackedStone> mine) {
  std::vector<PackedStone> local(mine.begin(), mine.end());
  std::sort(local.begin(), local.end(), [](const PackedStone &a, const PackedStone &b) { return a.gid < b.gid; });
  if (!comm.serial()) return write_collective(comm, path, p, local);
  Packing full; // p's metadata with these stones, for the serial check
  full.templates = p.templates;
  full.material = p.material;
  full.box = p.box;
  full.report = p.report;
  full.stones = std::move(local);
  packing::check(full, path);
  write_serial(path, p, full.stones);
}

} // namespace polydem::io
