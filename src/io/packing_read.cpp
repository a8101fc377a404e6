// read_packing: every object of packing.h5 (packing_file.hpp) checked for presence, type and
// shape, the CSR offsets for consistency, then the packing for the rules write_packing applies.

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string_view>
#include <type_traits>

#include <fmt/format.h>

#include "h5_reader.hpp"
#include "packing_check.hpp"
#include "polydem/core/error.hpp"
#include "polydem/io/packing_file.hpp"
#include "template_group.hpp"

namespace polydem::io {

namespace {

using h5::any;
using h5::Reader;

Vec3 vec3(const std::vector<Real> &a, std::size_t row) { return {a[3 * row], a[3 * row + 1], a[3 * row + 2]}; }

void read_box(const Reader &r, Packing &p) {
  r.require_group("/box");
  const auto lo = r.num_attr<Real>("/box", "lo", 3), hi = r.num_attr<Real>("/box", "hi", 3);
  const auto periodic = r.num_attr<std::int64_t>("/box", "periodic", 3);
  p.box.lo = vec3(lo, 0);
  p.box.hi = vec3(hi, 0);
  for (int a = 0; a < 3; ++a) {
    if (periodic[a] != 0 && periodic[a] != 1)
      r.fail("attribute 'periodic' of /box", fmt::format("has [{}] = {}, expected 0 or 1", a, periodic[a]));
    p.box.periodic[a] = periodic[a] == 1;
  }
}

void read_stones(const Reader &r, Packing &p) {
  r.require_group("/stones");
  const auto gid = r.dataset<std::int64_t>("/stones/gid", {any});
  const hsize_t n = gid.dims[0];
  const auto shape = r.dataset<std::int64_t>("/stones/shape", {n});
  const auto scale = r.dataset<Real>("/stones/scale", {n});
  const auto position = r.dataset<Real>("/stones/position", {n, 3});
  const auto q = r.dataset<Real>("/stones/quaternion", {n, 4});
  p.stones.resize(n);
  for (hsize_t i = 0; i < n; ++i) {
    PackedStone &s = p.stones[i];
    s.gid = gid.data[i];
    const std::int64_t sh = shape.data[i];
    if (sh < 0 || sh >= static_cast<std::int64_t>(p.templates.size()))
      r.fail(fmt::format("/stones/shape[{}]", i),
             fmt::format("= {} (stone gid {}) is outside [0, {}): not one of the {} templates", sh, s.gid,
                         p.templates.size(), p.templates.size()));
    s.shape = static_cast<int>(sh);
    s.scale = scale.data[i];
    s.x = vec3(position.data, i);
    s.q = {q.data[4 * i], q.data[4 * i + 1], q.data[4 * i + 2], q.data[4 * i + 3]};
  }
}

void read_report(const Reader &r, Packing &p) {
  r.require_group("/report");
  PackingReport &rep = p.report;
  const std::int64_t count = r.num_attr<std::int64_t>("/report", "count", 1)[0];
  if (count < 0 || count > std::numeric_limits<int>::max())
    r.fail("attribute 'count' of /report", fmt::format("= {} is out of range", count));
  rep.count = static_cast<int>(count);
  for (const auto &[name, member] : packing::report_scalars) rep.*member = r.num_attr<Real>("/report", name, 1)[0];
  const auto sieve = r.dataset<Real>("/report/sieve", {any});
  const hsize_t k = sieve.dims[0];
  rep.sieve = sieve.data;
  rep.target_passing = r.dataset<Real>("/report/target_passing", {k}).data;
  rep.achieved_passing = r.dataset<Real>("/report/achieved_passing", {k}).data;
}

} // namespace

Packing read_packing(const std::string &path) {
  h5::Quiet quiet;
  const Reader r(path, "packing");
  const std::string format = [&] {
    try {
      return r.str_attr("/", "format");
    } catch (const Error &e) {
      throw Error(fmt::format("{} (not a polydem packing file)", e.what()));
    }
  }();
  if (format != packing::format_tag)
    r.fail("", fmt::format("has format '{}', expected '{}' (not a polydem packing file)", format, packing::format_tag));
  Packing p;
  p.deck = r.str_attr("/", "deck");
  p.material = r.str_attr("/", "material");
  read_box(r, p);
  p.templates = read_templates(r);
  read_stones(r, p);
  read_report(r, p);
  packing::check(p, path);
  return p;
}

} // namespace polydem::io
