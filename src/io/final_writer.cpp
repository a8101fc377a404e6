#include "polydem/io/final_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <numeric>
#include <type_traits>

#include <fmt/format.h>

#include "h5_handle.hpp"
#include "polydem/core/error.hpp"

namespace polydem::io {

static_assert(std::is_same_v<Real, double> && std::is_same_v<Gid, std::int64_t>, "the datasets are float64 and int64");

namespace {

constexpr const char *format_tag = "polydem-final-1";

template <class T, class F> std::vector<T> gather(const std::vector<int> &order, F value) {
  std::vector<T> out;
  out.reserve(order.size());
  for (int i : order) out.push_back(static_cast<T>(value(i)));
  return out;
}

std::vector<Real> gather3(const std::vector<int> &order, const std::vector<Vec3> &field) {
  std::vector<Real> out;
  out.reserve(3 * order.size());
  for (int i : order) out.insert(out.end(), {field[i].x, field[i].y, field[i].z});
  return out;
}

void write_file(const std::string &path, const particles::ParticleStore &s, const std::vector<int> &order, Real time,
                std::int64_t step, const std::string &deck_text) {
  using h5::Kind;
  h5::Quiet quiet;
  h5::Handle file = h5::create_file(path);
  const h5::Where root{path, "/"};
  h5::write_attribute(file, root, "format", std::string(format_tag));
  h5::write_attribute(file, root, "deck", deck_text);
  h5::write_attribute(file, root, "time", time);
  h5::write_attribute(file, root, "step", step);

  const hsize_t n = order.size();
  h5::create_group(file, path, "/particles");
  const auto gid = gather<std::int64_t>(order, [&](int i) { return s.gid[i]; });
  h5::write_array(file, path, "/particles/gid", Kind::Int64, {n}, gid.data(), "1");
  const auto shape = gather<std::int32_t>(order, [&](int i) { return s.shape[i]; });
  h5::write_array(file, path, "/particles/shape_id", Kind::Int32, {n}, shape.data(), "1");
  h5::write_array(file, path, "/particles/position", Kind::Float64, {n, 3}, gather3(order, s.x).data(), "m");
  std::vector<Real> q;
  q.reserve(4 * n);
  for (int i : order) q.insert(q.end(), {s.q[i].w, s.q[i].x, s.q[i].y, s.q[i].z});
  h5::write_array(file, path, "/particles/quaternion", Kind::Float64, {n, 4}, q.data(), "1");
  h5::write_array(file, path, "/particles/velocity", Kind::Float64, {n, 3}, gather3(order, s.v).data(), "m/s");
  h5::write_array(file, path, "/particles/angular_velocity", Kind::Float64, {n, 3}, gather3(order, s.omega).data(),
                  "rad/s");
  const auto scale = gather<Real>(order, [&](int i) { return s.scale[i]; });
  h5::write_array(file, path, "/particles/scale", Kind::Float64, {n}, scale.data(), "1");
  const auto mass = gather<Real>(order, [&](int i) { return s.mass[i]; });
  h5::write_array(file, path, "/particles/mass", Kind::Float64, {n}, mass.data(), "kg");
  file.close({path, ""});
}

/// fsync(2) of a closed file, so the rename publishes complete data.
void sync_file(const std::string &path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  POLYDEM_VERIFY(fd >= 0, fmt::format("final: cannot open '{}' to sync it: {}", path, std::strerror(errno)));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  POLYDEM_VERIFY(rc == 0, fmt::format("final: cannot sync '{}': {}", path, std::strerror(err)));
}

} // namespace

void write_final(const std::string &path, const particles::ParticleStore &store, Real time, std::int64_t step,
                 const std::string &deck_text) {
  std::vector<int> order(static_cast<std::size_t>(store.n_owned()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return store.gid[a] < store.gid[b]; });

  const std::string tmp = path + ".tmp";
  std::error_code ec;
  try {
    write_file(tmp, store, order, time, step, deck_text);
    sync_file(tmp);
    std::filesystem::rename(tmp, path, ec);
    POLYDEM_VERIFY(!ec, fmt::format("final: cannot rename '{}' to '{}': {}", tmp, path, ec.message()));
  } catch (...) {
    if (std::filesystem::is_regular_file(tmp, ec)) std::filesystem::remove(tmp, ec); // never leave a half file
    throw;
  }
}

} // namespace polydem::io
