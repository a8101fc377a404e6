// read_checkpoint (checkpoint_file.hpp): every object checked for presence, class and shape, the
// rows in gid / key order, then the checksum recomputed from what was read.

#include <algorithm>

#include <fmt/format.h>

#include "checkpoint_rows.hpp"
#include "h5_reader.hpp"
#include "template_group.hpp"

namespace polydem::io {

namespace {

using ckpt::Column;
using h5::any;

/// Fills a column's rows from its dataset (n rows, or any when n == any); returns the rows read.
hsize_t read_column(const h5::Reader &r, Column &c, hsize_t n) {
  std::vector<hsize_t> dims{n};
  if (c.cols > 1) dims.push_back(c.cols);
  if (c.kind == h5::Kind::Float64) {
    auto a = r.dataset<double>(c.name, dims);
    c.reals = std::move(a.data);
    return a.dims[0];
  }
  auto a = r.dataset<std::int64_t>(c.name, dims);
  c.ints = std::move(a.data);
  return a.dims[0];
}

/// The columns of a group: the first one sets the row count the others must have.
std::vector<Column> read_columns(const h5::Reader &r, std::vector<Column> columns) {
  hsize_t n = any;
  for (Column &c : columns) n = read_column(r, c, n);
  return columns;
}

std::vector<Vec3> read_points(const h5::Reader &r, const std::string &name, hsize_t n) {
  const auto a = r.dataset<double>(name, {n, 3});
  std::vector<Vec3> out;
  for (hsize_t i = 0; i < a.dims[0]; ++i) out.push_back({a.data[3 * i], a.data[3 * i + 1], a.data[3 * i + 2]});
  return out;
}

} // namespace

Checkpoint read_checkpoint(const std::string &path) {
  h5::Quiet quiet;
  const h5::Reader r(path, "checkpoint");
  const std::string format = [&] {
    try {
      return r.str_attr("/", "format");
    } catch (const Error &e) {
      throw Error(fmt::format("{} (not a polydem checkpoint)", e.what()));
    }
  }();
  if (format != ckpt::format_tag && format.starts_with("polydem-checkpoint-"))
    r.fail("", fmt::format("has format '{}', this build reads '{}': it was written by another polydem version; "
                           "continue that run with the build that wrote it (its log.txt names the commit)",
                           format, ckpt::format_tag));
  if (format != ckpt::format_tag)
    r.fail("", fmt::format("has format '{}', expected '{}' (not a polydem checkpoint)", format, ckpt::format_tag));
  Checkpoint c;
  c.version = r.str_attr("/", "version");
  c.deck = r.str_attr("/", "deck");
  c.kind = r.str_attr("/", "kind");
  c.step = r.num_attr<std::int64_t>("/", "step", 1)[0];
  c.time = r.num_attr<double>("/", "time", 1)[0];
  c.ranks = r.num_attr<std::int64_t>("/", "ranks", 1)[0];
  c.checksum = r.str_attr("/", "checksum");
  r.require_group("/bodies");
  r.require_group("/contacts");
  const std::vector<Column> bodies = read_columns(r, ckpt::body_columns({}));
  const std::vector<Column> contacts = read_columns(r, ckpt::contact_columns({}));
  c.bodies = ckpt::bodies_of(bodies);
  c.contacts = ckpt::contacts_of(contacts);
  r.require_group("/walls");
  c.wall_points = read_points(r, "/walls/point", any);
  c.wall_points_at_build = read_points(r, "/walls/point_at_build", c.wall_points.size());
  c.templates = read_templates(r);
  r.require_group("/state");
  const auto values = r.dataset<double>("/state/value", {any});
  const auto names = r.strings("/state/name", values.dims[0]);
  for (std::size_t s = 0; s < names.size(); ++s) c.scalars.emplace_back(names[s], values.data[s]);

  ckpt::Hash hash;
  for (const Column &col : bodies) hash.add(col);
  for (const Column &col : contacts) hash.add(col);
  hash.add_metadata(c);
  if (ckpt::hex(hash.value()) != c.checksum)
    r.fail("", fmt::format("is corrupted: its data hash to {}, but its checksum attribute says {}",
                           ckpt::hex(hash.value()), c.checksum));
  const auto by_gid = [](const CheckpointBody &a, const CheckpointBody &b) { return a.gid < b.gid; };
  if (!std::is_sorted(c.bodies.begin(), c.bodies.end(), by_gid)) r.fail("/bodies/gid", "is not sorted");
  return c;
}

} // namespace polydem::io
