#include "polydem/io/series_writer.hpp"

#include <algorithm>
#include <type_traits>

#include <fmt/format.h>

#include "h5_handle.hpp"
#include "polydem/core/error.hpp"

namespace polydem::io {

static_assert(std::is_same_v<Real, double> && std::is_same_v<Gid, std::int64_t>, "the datasets are float64 and int64");

namespace {

constexpr const char *format_tag = "polydem-series-1";

/// The field `member` of every probe, as p×3 Reals.
const Real *gather(std::vector<Real> &buf, const std::vector<ProbeState> &probes, Vec3 ProbeState::*member) {
  buf.clear();
  for (const ProbeState &s : probes) {
    const Vec3 &a = s.*member;
    buf.insert(buf.end(), {a.x, a.y, a.z});
  }
  return buf.data();
}

const Real *gather_quaternions(std::vector<Real> &buf, const std::vector<ProbeState> &probes) {
  buf.clear();
  for (const ProbeState &s : probes) buf.insert(buf.end(), {s.q.w, s.q.x, s.q.y, s.q.z});
  return buf.data();
}

} // namespace

struct SeriesWriter::Impl {
  std::string path;
  std::vector<Gid> gids;
  bool sleeper = false;
  h5::Handle file; // declared first: destroyed after the datasets
  h5::Appendable step, time, n_contacts, ke_trans, ke_rot, max_overlap;
  h5::Appendable position, quaternion, velocity, angular_velocity, force, torque; // only when p > 0
  h5::Appendable vertex_edge, edge_edge, vertex_face, face_face, coordination;
  h5::Appendable load, z, sleeper_velocity, bed_force, settlement; // only with a sleeper
  h5::Appendable cycle, t_start, t_end, stiffness, permanent, peak, trough;
  std::int64_t rows = 0, cycle_rows = 0;
  bool open = true;
  bool reopened = false; ///< continuing an existing file (its datasets opened, cut to rows / cycle_rows)
  std::vector<Real> buf;

  /// The datasets append() writes.
  std::vector<h5::Appendable *> datasets() {
    std::vector<h5::Appendable *> all{&step,        &time,      &n_contacts,  &ke_trans,  &ke_rot,      &max_overlap,
                                      &vertex_edge, &edge_edge, &vertex_face, &face_face, &coordination};
    if (!gids.empty()) all.insert(all.end(), {&position, &quaternion, &velocity, &angular_velocity, &force, &torque});
    if (sleeper) all.insert(all.end(), {&load, &z, &sleeper_velocity, &bed_force, &settlement});
    return all;
  }
  /// The datasets append_cycle() writes.
  std::vector<h5::Appendable *> cycle_datasets() {
    return {&cycle, &t_start, &t_end, &stiffness, &permanent, &peak, &trough};
  }
  void check_record(const SeriesRecord &r) const;
  void create_row_datasets();
  void create_sleeper(const SleeperInfo &info);
  void create_cycles();
  /// A row dataset (or, with `cycles`, a /cycles dataset): created, or opened when reopened.
  h5::Appendable dataset(const char *name, h5::Kind kind, std::vector<hsize_t> row_dims, const char *units,
                         bool cycles = false) {
    if (!reopened) return h5::Appendable(file, path, name, kind, std::move(row_dims), units);
    return h5::Appendable::open(file, path, name, kind, std::move(row_dims),
                                static_cast<hsize_t>(cycles ? cycle_rows : rows));
  }
};

void SeriesWriter::Impl::check_record(const SeriesRecord &r) const {
  POLYDEM_VERIFY(r.sleeper.has_value() == sleeper,
                 sleeper
                     ? fmt::format("series '{}': the record of step {} has no sleeper state, the writer has a sleeper",
                                   path, r.step)
                     : fmt::format("series '{}': the record of step {} has a sleeper state, the writer has no sleeper",
                                   path, r.step));
  POLYDEM_VERIFY(r.probes.size() == gids.size(),
                 fmt::format("series '{}': the record of step {} has {} probes, the writer has {}", path, r.step,
                             r.probes.size(), gids.size()));
  for (std::size_t i = 0; i < gids.size(); ++i)
    POLYDEM_VERIFY(r.probes[i].gid == gids[i],
                   fmt::format("series '{}': the record of step {} has probe {} with gid {}, expected gid {}", path,
                               r.step, i, r.probes[i].gid, gids[i]));
}

void SeriesWriter::Impl::create_row_datasets() {
  using h5::Kind;
  step = dataset("/step", Kind::Int64, {}, "1");
  time = dataset("/time", Kind::Float64, {}, "s");
  n_contacts = dataset("/n_contacts", Kind::Int64, {}, "1");
  ke_trans = dataset("/ke_trans", Kind::Float64, {}, "J");
  ke_rot = dataset("/ke_rot", Kind::Float64, {}, "J");
  max_overlap = dataset("/max_overlap", Kind::Float64, {}, "m");

  const hsize_t p = gids.size();
  if (!reopened) {
    h5::create_group(file, path, "/probes");
    h5::write_array(file, path, "/probes/gid", Kind::Int64, {p}, gids.data(), "1");
    h5::create_group(file, path, "/contacts");
  }
  if (p > 0) {
    position = dataset("/probes/position", Kind::Float64, {p, 3}, "m");
    quaternion = dataset("/probes/quaternion", Kind::Float64, {p, 4}, "1");
    velocity = dataset("/probes/velocity", Kind::Float64, {p, 3}, "m/s");
    angular_velocity = dataset("/probes/angular_velocity", Kind::Float64, {p, 3}, "rad/s");
    force = dataset("/probes/force", Kind::Float64, {p, 3}, "N");
    torque = dataset("/probes/torque", Kind::Float64, {p, 3}, "N*m");
  }

  vertex_edge = dataset("/contacts/vertex_edge", Kind::Int64, {}, "1");
  edge_edge = dataset("/contacts/edge_edge", Kind::Int64, {}, "1");
  vertex_face = dataset("/contacts/vertex_face", Kind::Int64, {}, "1");
  face_face = dataset("/contacts/face_face", Kind::Int64, {}, "1");
  coordination = dataset("/contacts/coordination", Kind::Float64, {}, "1");
}

void SeriesWriter::Impl::create_sleeper(const SleeperInfo &info) {
  using h5::Kind;
  const h5::Where g{path, "/sleeper"};
  if (!reopened) {
    h5::create_group(file, path, "/sleeper");
    h5::write_attribute(file, g, "frequency", info.frequency);
    h5::write_attribute(file, g, "load_min", info.load_min);
    h5::write_attribute(file, g, "load_max", info.load_max);
    h5::write_attribute(file, g, "cyclic_start", info.cyclic_start);
    h5::write_attribute(file, g, "mass", info.mass);
  }
  load = dataset("/sleeper/load", Kind::Float64, {}, "N");
  z = dataset("/sleeper/z", Kind::Float64, {}, "m");
  sleeper_velocity = dataset("/sleeper/velocity", Kind::Float64, {}, "m/s");
  bed_force = dataset("/sleeper/bed_force", Kind::Float64, {}, "N");
  settlement = dataset("/sleeper/settlement", Kind::Float64, {}, "mm");
}

void SeriesWriter::Impl::create_cycles() {
  using h5::Kind;
  if (!reopened) h5::create_group(file, path, "/cycles");
  cycle = dataset("/cycles/cycle", Kind::Int64, {}, "1", true);
  t_start = dataset("/cycles/t_start", Kind::Float64, {}, "s", true);
  t_end = dataset("/cycles/t_end", Kind::Float64, {}, "s", true);
  stiffness = dataset("/cycles/stiffness", Kind::Float64, {}, "kN/mm", true);
  permanent = dataset("/cycles/permanent", Kind::Float64, {}, "mm", true);
  peak = dataset("/cycles/peak", Kind::Float64, {}, "mm", true);
  trough = dataset("/cycles/trough", Kind::Float64, {}, "mm", true);
}

SeriesWriter::SeriesWriter(const std::string &path, std::vector<Gid> probes, const std::string &deck_text,
                           std::optional<SleeperInfo> sleeper, std::optional<Continue> from)
    : impl_(std::make_unique<Impl>()) {
  Impl &m = *impl_;
  m.path = path;
  m.gids = std::move(probes);
  m.sleeper = sleeper.has_value();
  std::vector<Gid> sorted = m.gids;
  std::sort(sorted.begin(), sorted.end());
  const auto dup = std::adjacent_find(sorted.begin(), sorted.end());
  POLYDEM_VERIFY(dup == sorted.end(), fmt::format("series '{}': probe gid {} is listed twice", path, *dup));
  h5::Quiet quiet;
  if (from) {
    m.reopened = true;
    m.rows = from->rows;
    m.cycle_rows = from->cycles;
    try {
      m.file = h5::open_file(path);
    } catch (const Error &e) {
      throw Error(fmt::format("series '{}': cannot continue it: {}", path, e.what()));
    }
  } else {
    m.file = h5::create_file(path);
    h5::write_attribute(m.file, {path, "/"}, "format", std::string(format_tag));
    h5::write_attribute(m.file, {path, "/"}, "deck", deck_text);
  }
  m.create_row_datasets();
  if (sleeper) m.create_sleeper(*sleeper);
  m.create_cycles();
  h5::flush(m.file, path);
}

void SeriesWriter::append(const SeriesRecord &r) {
  POLYDEM_VERIFY(impl_ && impl_->open, "series: append() on a closed or moved-from SeriesWriter");
  Impl &m = *impl_;
  m.check_record(r);
  h5::Quiet quiet;
  // A failed append leaves `rows` unchanged: the next append rewrites the same row.
  const auto row = static_cast<hsize_t>(m.rows);
  m.step.write_row(row, &r.step);
  m.time.write_row(row, &r.time);
  m.n_contacts.write_row(row, &r.n_contacts);
  m.ke_trans.write_row(row, &r.ke_trans);
  m.ke_rot.write_row(row, &r.ke_rot);
  m.max_overlap.write_row(row, &r.max_overlap);
  if (!m.gids.empty()) {
    m.position.write_row(row, gather(m.buf, r.probes, &ProbeState::x));
    m.quaternion.write_row(row, gather_quaternions(m.buf, r.probes));
    m.velocity.write_row(row, gather(m.buf, r.probes, &ProbeState::v));
    m.angular_velocity.write_row(row, gather(m.buf, r.probes, &ProbeState::omega));
    m.force.write_row(row, gather(m.buf, r.probes, &ProbeState::force));
    m.torque.write_row(row, gather(m.buf, r.probes, &ProbeState::torque));
  }
  m.vertex_edge.write_row(row, &r.census.vertex_edge);
  m.edge_edge.write_row(row, &r.census.edge_edge);
  m.vertex_face.write_row(row, &r.census.vertex_face);
  m.face_face.write_row(row, &r.census.face_face);
  m.coordination.write_row(row, &r.census.coordination);
  if (m.sleeper) {
    const SleeperState &sl = *r.sleeper;
    m.load.write_row(row, &sl.load);
    m.z.write_row(row, &sl.z);
    m.sleeper_velocity.write_row(row, &sl.velocity);
    m.bed_force.write_row(row, &sl.bed_force);
    m.settlement.write_row(row, &sl.settlement);
  }
  // Each dataset's extent and data first, then the file's metadata: a killed run keeps every row.
  for (h5::Appendable *d : m.datasets()) d->flush();
  h5::flush(m.file, m.path);
  ++m.rows;
}

void SeriesWriter::append_cycle(const CycleRow &c) {
  POLYDEM_VERIFY(impl_ && impl_->open, "series: append_cycle() on a closed or moved-from SeriesWriter");
  Impl &m = *impl_;
  h5::Quiet quiet;
  const auto row = static_cast<hsize_t>(m.cycle_rows); // unchanged by a failed append, as in append()
  m.cycle.write_row(row, &c.cycle);
  m.t_start.write_row(row, &c.t_start);
  m.t_end.write_row(row, &c.t_end);
  m.stiffness.write_row(row, &c.stiffness);
  m.permanent.write_row(row, &c.permanent);
  m.peak.write_row(row, &c.peak);
  m.trough.write_row(row, &c.trough);
  for (h5::Appendable *d : m.cycle_datasets()) d->flush();
  h5::flush(m.file, m.path);
  ++m.cycle_rows;
}

std::int64_t SeriesWriter::size() const { return impl_ ? impl_->rows : 0; }
std::int64_t SeriesWriter::cycles() const { return impl_ ? impl_->cycle_rows : 0; }
bool SeriesWriter::has_sleeper() const { return impl_ && impl_->sleeper; }

const std::string &SeriesWriter::path() const {
  static const std::string none;
  return impl_ ? impl_->path : none;
}

void SeriesWriter::close() {
  if (!impl_ || !impl_->open) return;
  Impl &m = *impl_;
  m.open = false;
  h5::Quiet quiet;
  for (h5::Appendable *d : m.datasets()) d->close();
  for (h5::Appendable *d : m.cycle_datasets()) d->close();
  m.file.close({m.path, ""});
}

SeriesWriter::~SeriesWriter() = default; // the handles close themselves (unchecked)
SeriesWriter::SeriesWriter(SeriesWriter &&) noexcept = default;
SeriesWriter &SeriesWriter::operator=(SeriesWriter &&) noexcept = default;

} // namespace polydem::io
