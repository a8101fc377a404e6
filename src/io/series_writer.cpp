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
  h5::Handle file; // declared first: destroyed after the datasets
  h5::Appendable step, time, n_contacts, ke_trans, ke_rot, max_overlap;
  h5::Appendable position, quaternion, velocity, angular_velocity, force, torque; // only when p > 0
  std::int64_t rows = 0;
  bool open = true;
  std::vector<Real> buf;

  std::vector<h5::Appendable *> datasets() {
    std::vector<h5::Appendable *> all{&step, &time, &n_contacts, &ke_trans, &ke_rot, &max_overlap};
    if (!gids.empty()) all.insert(all.end(), {&position, &quaternion, &velocity, &angular_velocity, &force, &torque});
    return all;
  }
  void check_probes(const SeriesRecord &r) const;
};

void SeriesWriter::Impl::check_probes(const SeriesRecord &r) const {
  POLYDEM_VERIFY(r.probes.size() == gids.size(),
                 fmt::format("series '{}': the record of step {} has {} probes, the writer has {}", path, r.step,
                             r.probes.size(), gids.size()));
  for (std::size_t i = 0; i < gids.size(); ++i)
    POLYDEM_VERIFY(r.probes[i].gid == gids[i],
                   fmt::format("series '{}': the record of step {} has probe {} with gid {}, expected gid {}", path,
                               r.step, i, r.probes[i].gid, gids[i]));
}

SeriesWriter::SeriesWriter(const std::string &path, std::vector<Gid> probes, const std::string &deck_text)
    : impl_(std::make_unique<Impl>()) {
  Impl &m = *impl_;
  m.path = path;
  m.gids = std::move(probes);
  std::vector<Gid> sorted = m.gids;
  std::sort(sorted.begin(), sorted.end());
  const auto dup = std::adjacent_find(sorted.begin(), sorted.end());
  POLYDEM_VERIFY(dup == sorted.end(), fmt::format("series '{}': probe gid {} is listed twice", path, *dup));

  using h5::Kind;
  h5::Quiet quiet;
  m.file = h5::create_file(path);
  h5::write_attribute(m.file, {path, "/"}, "format", std::string(format_tag));
  h5::write_attribute(m.file, {path, "/"}, "deck", deck_text);
  m.step = h5::Appendable(m.file, path, "/step", Kind::Int64, {}, "1");
  m.time = h5::Appendable(m.file, path, "/time", Kind::Float64, {}, "s");
  m.n_contacts = h5::Appendable(m.file, path, "/n_contacts", Kind::Int64, {}, "1");
  m.ke_trans = h5::Appendable(m.file, path, "/ke_trans", Kind::Float64, {}, "J");
  m.ke_rot = h5::Appendable(m.file, path, "/ke_rot", Kind::Float64, {}, "J");
  m.max_overlap = h5::Appendable(m.file, path, "/max_overlap", Kind::Float64, {}, "m");

  const hsize_t p = m.gids.size();
  h5::create_group(m.file, path, "/probes");
  h5::write_array(m.file, path, "/probes/gid", Kind::Int64, {p}, m.gids.data(), "1");
  if (p > 0) {
    m.position = h5::Appendable(m.file, path, "/probes/position", Kind::Float64, {p, 3}, "m");
    m.quaternion = h5::Appendable(m.file, path, "/probes/quaternion", Kind::Float64, {p, 4}, "1");
    m.velocity = h5::Appendable(m.file, path, "/probes/velocity", Kind::Float64, {p, 3}, "m/s");
    m.angular_velocity = h5::Appendable(m.file, path, "/probes/angular_velocity", Kind::Float64, {p, 3}, "rad/s");
    m.force = h5::Appendable(m.file, path, "/probes/force", Kind::Float64, {p, 3}, "N");
    m.torque = h5::Appendable(m.file, path, "/probes/torque", Kind::Float64, {p, 3}, "N*m");
  }
  h5::flush(m.file, path);
}

void SeriesWriter::append(const SeriesRecord &r) {
  POLYDEM_VERIFY(impl_ && impl_->open, "series: append() on a closed or moved-from SeriesWriter");
  Impl &m = *impl_;
  m.check_probes(r);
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
  // Each dataset's extent and data first, then the file's metadata: a killed run keeps every row.
  for (h5::Appendable *d : m.datasets()) d->flush();
  h5::flush(m.file, m.path);
  ++m.rows;
}

std::int64_t SeriesWriter::size() const { return impl_ ? impl_->rows : 0; }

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
  m.file.close({m.path, ""});
}

SeriesWriter::~SeriesWriter() = default; // the handles close themselves (unchecked)
SeriesWriter::SeriesWriter(SeriesWriter &&) noexcept = default;
SeriesWriter &SeriesWriter::operator=(SeriesWriter &&) noexcept = default;

} // namespace polydem::io
