#include "polydem/io/snapshot_writer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <type_traits>
#include <utility>

#include <fmt/format.h>

#include "h5_handle.hpp"
#include "polydem/core/error.hpp"
#include "xdmf_index.hpp"

namespace polydem::io {

static_assert(std::is_same_v<Real, double> && std::is_same_v<Gid, std::int64_t>, "the datasets are float64 and int64");

namespace {

constexpr const char *format_tag = "polydem-snapshot-1";

void push(std::vector<Real> &out, const Vec3 &a) { out.insert(out.end(), {a.x, a.y, a.z}); }

/// The grid "particles": the cores' vertices in world coordinates and their fan-triangulated faces.
struct Surfaces {
  std::vector<Real> points, velocity, radius;
  std::vector<std::int64_t> triangles, gid;
  std::vector<std::int32_t> shape, contacts;
};

/// The grid "centres": one point per body.
struct Centres {
  std::vector<Real> position, quaternion, velocity, omega, radius;
  std::vector<std::int64_t> vertices, gid;
  std::vector<std::int32_t> shape, contacts;
};

/// The grid "walls": two triangles per wall.
struct WallQuads {
  std::vector<Real> points;
  std::vector<std::int64_t> triangles;
  std::vector<std::int32_t> wall;
  std::string names; ///< one line per wall
};

void check_input(const std::string &path, const std::vector<SnapshotShape> &shapes,
                 const std::vector<SnapshotBody> &bodies, const std::vector<SnapshotWall> &walls) {
  for (std::size_t s = 0; s < shapes.size(); ++s)
    for (const std::vector<int> &f : shapes[s].faces) {
      POLYDEM_VERIFY(f.size() >= 3,
                     fmt::format("snapshots: '{}': shape {} has a face of {} vertices", path, s, f.size()));
      for (int v : f)
        POLYDEM_VERIFY(v >= 0 && static_cast<std::size_t>(v) < shapes[s].vertices.size(),
                       fmt::format("snapshots: '{}': shape {} has a face with vertex {} of {}", path, s, v,
                                   shapes[s].vertices.size()));
    }
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const SnapshotBody &b = bodies[i];
    POLYDEM_VERIFY(b.shape >= 0 && static_cast<std::size_t>(b.shape) < shapes.size(),
                   fmt::format("snapshots: '{}': body gid {} has shape {} of {}", path, b.gid, b.shape, shapes.size()));
    POLYDEM_VERIFY(i == 0 || bodies[i - 1].gid < b.gid,
                   fmt::format("snapshots: '{}': the bodies are not sorted by gid (gid {} after {})", path, b.gid,
                               i == 0 ? Gid{0} : bodies[i - 1].gid));
  }
  for (const SnapshotWall &w : walls)
    POLYDEM_VERIFY(norm(w.normal) > 0, fmt::format("snapshots: '{}': wall '{}' has a zero normal", path, w.name));
}

Surfaces surfaces(const std::vector<SnapshotShape> &shapes, const std::vector<SnapshotBody> &bodies) {
  Surfaces m;
  for (const SnapshotBody &b : bodies) {
    const SnapshotShape &s = shapes[static_cast<std::size_t>(b.shape)];
    const auto base = static_cast<std::int64_t>(m.points.size() / 3);
    for (const Vec3 &v : s.vertices) push(m.points, b.x + rotate(b.q, b.scale * v));
    for (const std::vector<int> &f : s.faces)
      for (std::size_t k = 1; k + 1 < f.size(); ++k) { // fan (v0, vk, vk+1): keeps the face's winding
        m.triangles.insert(m.triangles.end(), {base + f[0], base + f[k], base + f[k + 1]});
        m.gid.push_back(b.gid);
        m.shape.push_back(b.shape);
        push(m.velocity, b.v);
        m.contacts.push_back(b.contacts);
        m.radius.push_back(b.scale * s.radius);
      }
  }
  return m;
}

Centres centres(const std::vector<SnapshotShape> &shapes, const std::vector<SnapshotBody> &bodies) {
  Centres c;
  for (const SnapshotBody &b : bodies) {
    c.vertices.push_back(static_cast<std::int64_t>(c.gid.size()));
    c.gid.push_back(b.gid);
    c.shape.push_back(b.shape);
    c.contacts.push_back(b.contacts);
    push(c.position, b.x);
    c.quaternion.insert(c.quaternion.end(), {b.q.w, b.q.x, b.q.y, b.q.z});
    push(c.velocity, b.v);
    push(c.omega, b.omega);
    c.radius.push_back(b.scale * shapes[static_cast<std::size_t>(b.shape)].radius);
  }
  return c;
}

Vec3 make_vec(const std::array<Real, 3> &a) { return {a[0], a[1], a[2]}; }

/// The wall's plane clipped to the box, counter-clockwise seen from the side its normal points to.
std::array<Vec3, 4> wall_quad(const SnapshotWall &w, const Box &box) {
  const Vec3 n = normalized(w.normal);
  for (int k = 0; k < 3; ++k) {
    if (std::abs(n[k]) < 1 - 1e-12) continue;
    int a = (k + 1) % 3, b = (k + 2) % 3; // e_a x e_b = e_k
    if (n[k] < 0) std::swap(a, b);
    std::array<Vec3, 4> q{};
    const std::array<std::array<bool, 2>, 4> hi_ab{{{false, false}, {true, false}, {true, true}, {false, true}}};
    for (std::size_t c = 0; c < 4; ++c) {
      std::array<Real, 3> p{};
      p[static_cast<std::size_t>(k)] = w.point[k];
      p[static_cast<std::size_t>(a)] = hi_ab[c][0] ? box.hi[a] : box.lo[a];
      p[static_cast<std::size_t>(b)] = hi_ab[c][1] ? box.hi[b] : box.lo[b];
      q[c] = make_vec(p);
    }
    return q;
  }
  // A general plane: a square of side the box diagonal, centred at the box centre's projection.
  const Vec3 mid = Real(0.5) * (box.lo + box.hi);
  const Vec3 c = mid - dot(mid - w.point, n) * n;
  int least = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(n[k]) < std::abs(n[least])) least = k;
  std::array<Real, 3> axis{0, 0, 0};
  axis[static_cast<std::size_t>(least)] = 1;
  const Vec3 e1 = normalized(cross(n, make_vec(axis))), e2 = cross(n, e1); // e1 x e2 = n
  const Real h = Real(0.5) * norm(box.hi - box.lo);
  return {c - h * e1 - h * e2, c + h * e1 - h * e2, c + h * e1 + h * e2, c - h * e1 + h * e2};
}

WallQuads wall_quads(const std::vector<SnapshotWall> &walls, const Box &box) {
  WallQuads q;
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const auto base = static_cast<std::int64_t>(4 * i);
    for (const Vec3 &p : wall_quad(walls[i], box)) push(q.points, p);
    q.triangles.insert(q.triangles.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    q.wall.insert(q.wall.end(), 2, static_cast<std::int32_t>(i));
    q.names += walls[i].name + "\n";
  }
  return q;
}

/// Writes the snapshot file `path` and returns its index entry (without the index).
xdmf::Entry write_file(const std::string &path, Real time, std::int64_t step, const Surfaces &m, const Centres &c,
                       const WallQuads &w) {
  using h5::Kind;
  h5::Quiet quiet;
  h5::Handle file = h5::create_file(path);
  const h5::Where root{path, "/"};
  h5::write_attribute(file, root, "format", std::string(format_tag));
  h5::write_attribute(file, root, "time", time);
  h5::write_attribute(file, root, "step", step);
  auto put = [&](const std::string &name, Kind kind, std::size_t values, hsize_t cols, const void *data,
                 const char *units) {
    const hsize_t rows = cols == 0 ? values : values / cols;
    const std::vector<hsize_t> dims = cols == 0 ? std::vector<hsize_t>{rows} : std::vector<hsize_t>{rows, cols};
    h5::write_array(file, path, name, kind, dims, data, units);
  };
  h5::create_group(file, path, "/particles");
  put("/particles/points", Kind::Float64, m.points.size(), 3, m.points.data(), "m");
  put("/particles/triangles", Kind::Int64, m.triangles.size(), 3, m.triangles.data(), "1");
  put("/particles/gid", Kind::Int64, m.gid.size(), 0, m.gid.data(), "1");
  put("/particles/shape_id", Kind::Int32, m.shape.size(), 0, m.shape.data(), "1");
  put("/particles/velocity", Kind::Float64, m.velocity.size(), 3, m.velocity.data(), "m/s");
  put("/particles/contacts", Kind::Int32, m.contacts.size(), 0, m.contacts.data(), "1");
  put("/particles/radius", Kind::Float64, m.radius.size(), 0, m.radius.data(), "m");
  h5::create_group(file, path, "/centres");
  put("/centres/position", Kind::Float64, c.position.size(), 3, c.position.data(), "m");
  put("/centres/vertices", Kind::Int64, c.vertices.size(), 0, c.vertices.data(), "1");
  put("/centres/quaternion", Kind::Float64, c.quaternion.size(), 4, c.quaternion.data(), "1");
  put("/centres/velocity", Kind::Float64, c.velocity.size(), 3, c.velocity.data(), "m/s");
  put("/centres/angular_velocity", Kind::Float64, c.omega.size(), 3, c.omega.data(), "rad/s");
  put("/centres/gid", Kind::Int64, c.gid.size(), 0, c.gid.data(), "1");
  put("/centres/shape_id", Kind::Int32, c.shape.size(), 0, c.shape.data(), "1");
  put("/centres/contacts", Kind::Int32, c.contacts.size(), 0, c.contacts.data(), "1");
  put("/centres/radius", Kind::Float64, c.radius.size(), 0, c.radius.data(), "m");
  h5::create_group(file, path, "/walls");
  h5::write_attribute(file, {path, "/walls"}, "names", w.names);
  put("/walls/points", Kind::Float64, w.points.size(), 3, w.points.data(), "m");
  put("/walls/triangles", Kind::Int64, w.triangles.size(), 3, w.triangles.data(), "1");
  put("/walls/wall", Kind::Int32, w.wall.size(), 0, w.wall.data(), "1");
  file.close({path, ""});

  xdmf::Entry e;
  e.time = time;
  e.step = step;
  e.grid[xdmf::Particles] = {m.points.size() / 3, m.triangles.size() / 3};
  e.grid[xdmf::Centres] = {c.gid.size(), c.gid.size()};
  e.grid[xdmf::Walls] = {w.points.size() / 3, w.triangles.size() / 3};
  return e;
}

void rename_or_throw(const std::string &tmp, const std::string &path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw Error(fmt::format("snapshots: cannot rename '{}' to '{}': {}", tmp, path, ec.message()));
}

} // namespace

struct SnapshotWriter::Impl {
  std::string dir;
  std::vector<xdmf::Entry> entries; ///< every snapshot written, by index
};

SnapshotWriter::SnapshotWriter(std::string dir, int first_index) : impl_(std::make_unique<Impl>()) {
  impl_->dir = std::move(dir);
  POLYDEM_VERIFY(first_index >= 0, fmt::format("snapshots: '{}': first_index {} is negative", impl_->dir, first_index));
  const std::filesystem::path folder = std::filesystem::path(impl_->dir) / "snapshots";
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec || !std::filesystem::is_directory(folder))
    throw Error(fmt::format("snapshots: cannot create the directory '{}': {}", folder.string(),
                            ec ? ec.message() : "not a directory"));
  for (int i = 0; i < first_index; ++i) impl_->entries.push_back(xdmf::read_entry(snapshot_path(i), i));
  for (std::size_t i = 1; i < impl_->entries.size(); ++i)
    POLYDEM_VERIFY(impl_->entries[i].time > impl_->entries[i - 1].time,
                   fmt::format("snapshots: cannot restart the index: the time of '{}' does not follow the one before",
                               snapshot_path(static_cast<int>(i))));
}

SnapshotWriter::~SnapshotWriter() = default;
SnapshotWriter::SnapshotWriter(SnapshotWriter &&) noexcept = default;
SnapshotWriter &SnapshotWriter::operator=(SnapshotWriter &&) noexcept = default;

int SnapshotWriter::count() const { return static_cast<int>(impl_->entries.size()); }

std::string SnapshotWriter::index_path() const {
  return (std::filesystem::path(impl_->dir) / "snapshots.xmf").string();
}

std::string SnapshotWriter::snapshot_path(int index) const {
  return (std::filesystem::path(impl_->dir) / "snapshots" / xdmf::file_name(index)).string();
}

void SnapshotWriter::write(Real time, std::int64_t step, const std::vector<SnapshotShape> &shapes,
                           const std::vector<SnapshotBody> &bodies, const std::vector<SnapshotWall> &walls,
                           const Box &box) {
  const int index = count();
  const std::string path = snapshot_path(index), tmp = path + ".tmp";
  POLYDEM_VERIFY(std::isfinite(time) && (impl_->entries.empty() || time > impl_->entries.back().time),
                 fmt::format("snapshots: '{}': time {} does not follow the previous snapshot's ({})", path, time,
                             impl_->entries.empty() ? Real(0) : impl_->entries.back().time));
  check_input(path, shapes, bodies, walls);
  xdmf::Entry e;
  try {
    e = write_file(tmp, time, step, surfaces(shapes, bodies), centres(shapes, bodies), wall_quads(walls, box));
    rename_or_throw(tmp, path);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec); // never leave a half file
    throw;
  }
  e.index = index;
  std::vector<xdmf::Entry> next = impl_->entries;
  next.push_back(e);
  xdmf::write_index(index_path(), next);
  impl_->entries = std::move(next);
}

} // namespace polydem::io
