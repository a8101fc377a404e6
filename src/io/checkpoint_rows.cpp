#include "checkpoint_rows.hpp"

#include <cstring>

#include <fmt/format.h>

namespace polydem::io::ckpt {

namespace {

using h5::Kind;

Column make(std::string name, Kind kind, hsize_t cols, const char *units) {
  return {std::move(name), kind, cols, units, {}, {}};
}

void put(Column &c, const Vec3 &v) { c.reals.insert(c.reals.end(), {v.x, v.y, v.z}); }
Vec3 vec3_at(const Column &c, std::size_t i) { return {c.reals[3 * i], c.reals[3 * i + 1], c.reals[3 * i + 2]}; }

/// splitmix64's finaliser: a bijection that spreads every input bit.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t fnv(std::uint64_t h, const void *data, std::size_t bytes) {
  const auto *p = static_cast<const unsigned char *>(data);
  for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 0x100000001b3ULL;
  return h;
}

} // namespace

std::vector<Column> body_columns(const std::vector<CheckpointBody> &bodies) {
  std::vector<Column> c{make("/bodies/gid", Kind::Int64, 1, "1"),
                        make("/bodies/shape", Kind::Int32, 1, "1"),
                        make("/bodies/scale", Kind::Float64, 1, "1"),
                        make("/bodies/mass", Kind::Float64, 1, "kg"),
                        make("/bodies/position", Kind::Float64, 3, "m"),
                        make("/bodies/quaternion", Kind::Float64, 4, "1"),
                        make("/bodies/velocity", Kind::Float64, 3, "m/s"),
                        make("/bodies/angular_velocity", Kind::Float64, 3, "rad/s"),
                        make("/bodies/force", Kind::Float64, 3, "N"),
                        make("/bodies/torque", Kind::Float64, 3, "N m"),
                        make("/bodies/position_at_build", Kind::Float64, 3, "m")};
  for (const CheckpointBody &b : bodies) {
    c[0].ints.push_back(b.gid);
    c[1].ints.push_back(b.shape);
    c[2].reals.push_back(b.scale);
    c[3].reals.push_back(b.mass);
    put(c[4], b.x);
    c[5].reals.insert(c[5].reals.end(), {b.q.w, b.q.x, b.q.y, b.q.z});
    put(c[6], b.v);
    put(c[7], b.omega);
    put(c[8], b.force);
    put(c[9], b.torque);
    put(c[10], b.x_at_build);
  }
  return c;
}

std::vector<Column> contact_columns(const std::vector<interactions::ContactHistory::Entry> &contacts) {
  std::vector<Column> c{
      make("/contacts/gid", Kind::Int64, 2, "1"),     make("/contacts/kind", Kind::Int32, 2, "1"),
      make("/contacts/feature", Kind::Int32, 2, "1"), make("/contacts/tangential_force", Kind::Float64, 3, "N"),
      make("/contacts/age", Kind::Int64, 1, "steps"), make("/contacts/lever", Kind::Float64, 3, "m")};
  for (const auto &e : contacts) {
    c[0].ints.insert(c[0].ints.end(), {e.key.gid_a, e.key.gid_b});
    c[1].ints.insert(c[1].ints.end(), {e.key.kind_a, e.key.kind_b});
    c[2].ints.insert(c[2].ints.end(), {e.key.id_a, e.key.id_b});
    put(c[3], e.state.tangential_force);
    c[4].ints.push_back(e.state.age);
    put(c[5], e.state.lever);
  }
  return c;
}

std::vector<CheckpointBody> bodies_of(const std::vector<Column> &c) {
  std::vector<CheckpointBody> out(c[0].rows());
  for (std::size_t i = 0; i < out.size(); ++i) {
    CheckpointBody &b = out[i];
    b.gid = c[0].ints[i];
    b.shape = static_cast<int>(c[1].ints[i]);
    b.scale = c[2].reals[i];
    b.mass = c[3].reals[i];
    b.x = vec3_at(c[4], i);
    b.q = {c[5].reals[4 * i], c[5].reals[4 * i + 1], c[5].reals[4 * i + 2], c[5].reals[4 * i + 3]};
    b.v = vec3_at(c[6], i);
    b.omega = vec3_at(c[7], i);
    b.force = vec3_at(c[8], i);
    b.torque = vec3_at(c[9], i);
    b.x_at_build = vec3_at(c[10], i);
  }
  return out;
}

std::vector<interactions::ContactHistory::Entry> contacts_of(const std::vector<Column> &c) {
  std::vector<interactions::ContactHistory::Entry> out(c[0].rows());
  for (std::size_t i = 0; i < out.size(); ++i) {
    interactions::ContactKey &k = out[i].key;
    k.gid_a = c[0].ints[2 * i];
    k.gid_b = c[0].ints[2 * i + 1];
    k.kind_a = static_cast<std::uint8_t>(c[1].ints[2 * i]);
    k.kind_b = static_cast<std::uint8_t>(c[1].ints[2 * i + 1]);
    k.id_a = static_cast<std::int32_t>(c[2].ints[2 * i]);
    k.id_b = static_cast<std::int32_t>(c[2].ints[2 * i + 1]);
    out[i].state.tangential_force = vec3_at(c[3], i);
    out[i].state.age = c[4].ints[i];
    out[i].state.lever = vec3_at(c[5], i);
  }
  return out;
}

void Hash::add_bytes(std::string_view object, std::uint64_t row, const void *data, std::size_t bytes) {
  std::uint64_t h = fnv(0xcbf29ce484222325ULL, object.data(), object.size());
  h = fnv(mix(h ^ mix(row)), data, bytes);
  sum_ += mix(h); // unsigned: wraps mod 2⁶⁴
}

void Hash::add(std::string_view object, std::uint64_t row, const std::int64_t *v, std::size_t n) {
  add_bytes(object, row, v, n * sizeof(std::int64_t));
}
void Hash::add(std::string_view object, std::uint64_t row, const double *v, std::size_t n) {
  add_bytes(object, row, v, n * sizeof(double));
}
void Hash::add(std::string_view object, std::string_view text) { add_bytes(object, 0, text.data(), text.size()); }

void Hash::add(const Column &c, const std::vector<hsize_t> &rows) {
  for (hsize_t k = 0; k < c.rows(); ++k) {
    const std::uint64_t row = rows.empty() ? k : rows[k];
    if (c.kind == Kind::Float64)
      add(c.name, row, c.reals.data() + k * c.cols, c.cols);
    else
      add(c.name, row, c.ints.data() + k * c.cols, c.cols);
  }
}

void Hash::add_metadata(const Checkpoint &c) {
  add("/@format", format_tag);
  add("/@version", c.version);
  add("/@deck", c.deck);
  add("/@kind", c.kind);
  add("/@step", 0, &c.step, 1);
  add("/@time", 0, &c.time, 1);
  for (std::size_t w = 0; w < c.wall_points.size(); ++w) {
    const Vec3 &p = c.wall_points[w], &b = c.wall_points_at_build[w];
    const double row[6] = {p.x, p.y, p.z, b.x, b.y, b.z};
    add("/walls", w, row, 6);
  }
  for (std::size_t t = 0; t < c.templates.size(); ++t) {
    const PackedTemplate &tp = c.templates[t];
    add(fmt::format("/templates/name/{}", t), tp.name);
    std::vector<double> v{tp.radius};
    for (const Vec3 &x : tp.vertices) v.insert(v.end(), {x.x, x.y, x.z});
    add("/templates", t, v.data(), v.size());
  }
  for (std::size_t s = 0; s < c.scalars.size(); ++s) {
    add(fmt::format("/state/name/{}", s), c.scalars[s].first);
    add("/state/value", s, &c.scalars[s].second, 1);
  }
}

std::string hex(std::uint64_t v) { return fmt::format("{:016x}", v); }

} // namespace polydem::io::ckpt
