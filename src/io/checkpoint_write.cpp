// write_checkpoint (checkpoint_file.hpp): the rows by every rank (parallel HDF5), the metadata by
// rank 0 after the collective close, the checksum summed over the ranks, then the atomic publish.

#include <algorithm>
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "agreement.hpp"
#include "atomic_file.hpp"
#include "checkpoint_rows.hpp"
#include "template_group.hpp"

namespace polydem::io {

namespace {

using ckpt::Column;

/// The global row of each of my keys among every rank's keys (sorted); throws on a duplicate.
template <class Key>
std::vector<hsize_t> rows_of(const parallel::Comm &comm, const std::vector<Key> &mine, const char *what) {
  std::vector<Key> all = comm.allgather<Key>(mine);
  std::sort(all.begin(), all.end());
  POLYDEM_VERIFY(std::adjacent_find(all.begin(), all.end()) == all.end(),
                 fmt::format("two ranks hold the same {}", what));
  std::vector<hsize_t> rows;
  rows.reserve(mine.size());
  for (const Key &k : mine) rows.push_back(std::lower_bound(all.begin(), all.end(), k) - all.begin());
  return rows;
}

/// Sum of the per-row hashes over the ranks, exact: the two 32-bit halves summed as int64.
std::uint64_t sum_over_ranks(const parallel::Comm &comm, std::uint64_t local) {
  const std::int64_t lo = comm.sum(static_cast<std::int64_t>(local & 0xffffffffULL));
  const std::int64_t hi = comm.sum(static_cast<std::int64_t>(local >> 32));
  return (static_cast<std::uint64_t>(hi) << 32) + static_cast<std::uint64_t>(lo);
}

void write_column(const h5::Handle &file, const std::string &path, const Column &c, hsize_t total,
                  const std::vector<hsize_t> &rows, bool collective) {
  std::vector<hsize_t> dims{total};
  if (c.cols > 1) dims.push_back(c.cols);
  std::vector<std::int32_t> narrow;
  const void *data = c.reals.data();
  if (c.kind == h5::Kind::Int64) data = c.ints.data();
  if (c.kind == h5::Kind::Int32) {
    narrow.assign(c.ints.begin(), c.ints.end());
    data = narrow.data();
  }
  if (collective)
    h5::write_rows(file, path, c.name, c.kind, dims, rows, data, c.units);
  else
    h5::write_array(file, path, c.name, c.kind, dims, data, c.units);
}

void write_metadata(const h5::Handle &f, const std::string &path, const Checkpoint &c, std::int64_t ranks,
                    const std::string &checksum) {
  const h5::Where root{path, "/"};
  h5::write_attribute(f, root, "format", std::string(ckpt::format_tag));
  h5::write_attribute(f, root, "version", c.version);
  h5::write_attribute(f, root, "deck", c.deck);
  h5::write_attribute(f, root, "kind", c.kind);
  h5::write_attribute(f, root, "step", c.step);
  h5::write_attribute(f, root, "time", c.time);
  h5::write_attribute(f, root, "ranks", ranks);
  h5::write_attribute(f, root, "checksum", checksum);
  h5::create_group(f, path, "/walls");
  std::vector<double> p, b;
  for (std::size_t w = 0; w < c.wall_points.size(); ++w) {
    p.insert(p.end(), {c.wall_points[w].x, c.wall_points[w].y, c.wall_points[w].z});
    const Vec3 &x = c.wall_points_at_build[w];
    b.insert(b.end(), {x.x, x.y, x.z});
  }
  const hsize_t n_w = c.wall_points.size();
  h5::write_array(f, path, "/walls/point", h5::Kind::Float64, {n_w, 3}, p.data(), "m");
  h5::write_array(f, path, "/walls/point_at_build", h5::Kind::Float64, {n_w, 3}, b.data(), "m");
  write_templates(f, path, c.templates);
  h5::create_group(f, path, "/state");
  std::vector<std::string> names;
  std::vector<double> values;
  for (const auto &[n, v] : c.scalars) names.push_back(n), values.push_back(v);
  h5::write_strings(f, path, "/state/name", names, "1");
  h5::write_array(f, path, "/state/value", h5::Kind::Float64, {values.size()}, values.data(), "SI");
}

} // namespace

double Checkpoint::scalar(const std::string &name) const {
  for (const auto &[n, v] : scalars)
    if (n == name) return v;
  throw Error(fmt::format("checkpoint: no state value '{}'", name));
}

std::string write_checkpoint(const parallel::Comm &comm, const std::string &path, const Checkpoint &given) {
  Checkpoint mine = given; // rows in ascending order: the file's order, on every rank
  std::sort(mine.bodies.begin(), mine.bodies.end(), [](const auto &a, const auto &b) { return a.gid < b.gid; });
  std::sort(mine.contacts.begin(), mine.contacts.end(), [](const auto &a, const auto &b) { return a.key < b.key; });
  std::vector<Gid> gids;
  for (const CheckpointBody &b : mine.bodies) gids.push_back(b.gid);
  std::vector<interactions::ContactKey> keys;
  for (const auto &e : mine.contacts) keys.push_back(e.key);
  const std::string tmp = path + ".tmp";
  const bool collective = !comm.serial();
  std::optional<h5::Quiet> quiet;
  std::vector<hsize_t> body_rows, contact_rows;
  h5::Handle file;
  std::string checksum;
  Agreement ok(comm); // every step below is taken by all ranks or by none
  ok.step([&] {
    quiet.emplace();
    body_rows = rows_of(comm, gids, "body gid");
    contact_rows = rows_of(comm, keys, "contact");
  });
  const hsize_t n_bodies = comm.sum(static_cast<std::int64_t>(gids.size()));
  const hsize_t n_contacts = comm.sum(static_cast<std::int64_t>(keys.size()));
  const std::vector<Column> bodies = ckpt::body_columns(mine.bodies);
  const std::vector<Column> contacts = ckpt::contact_columns(mine.contacts);
  ckpt::Hash hash;
  for (const Column &c : bodies) hash.add(c, body_rows);
  for (const Column &c : contacts) hash.add(c, contact_rows);
  if (comm.root()) hash.add_metadata(mine);
  const std::uint64_t sum = sum_over_ranks(comm, hash.value());
  checksum = ckpt::hex(sum);
  ok.step([&] {
    file = collective ? h5::create_file(tmp, *static_cast<const MPI_Comm *>(comm.native())) : h5::create_file(tmp);
  });
  ok.step([&] {
    h5::create_group(file, tmp, "/bodies");
    h5::create_group(file, tmp, "/contacts");
  });
  for (const Column &c : bodies) ok.step([&] { write_column(file, tmp, c, n_bodies, body_rows, collective); });
  for (const Column &c : contacts) ok.step([&] { write_column(file, tmp, c, n_contacts, contact_rows, collective); });
  finish_collective(ok, comm, file, tmp, path, "checkpoint",
                    [&](const h5::Handle &f) { write_metadata(f, tmp, mine, comm.size(), checksum); });
  return checksum;
}

void copy_published(const std::string &from, const std::string &to) {
  const std::string tmp = to + ".tmp";
  try {
    std::filesystem::copy_file(from, tmp, std::filesystem::copy_options::overwrite_existing);
    publish(tmp, to);
  } catch (const std::exception &e) {
    remove_tmp(tmp);
    throw Error(fmt::format("cannot copy '{}' to '{}': {}", from, to, e.what()));
  }
}

} // namespace polydem::io
