#include "template_group.hpp"

#include <fmt/format.h>

namespace polydem::io {

void write_templates(const h5::Handle &file, const std::string &path, const std::vector<PackedTemplate> &templates) {
  using h5::Kind;
  std::vector<std::string> names;
  std::vector<Real> radius, vertices;
  std::vector<std::int64_t> offsets{0};
  for (const PackedTemplate &t : templates) {
    names.push_back(t.name);
    radius.push_back(t.radius);
    for (const Vec3 &v : t.vertices) vertices.insert(vertices.end(), {v.x, v.y, v.z});
    offsets.push_back(offsets.back() + static_cast<std::int64_t>(t.vertices.size()));
  }
  const hsize_t n_t = templates.size(), n_v = vertices.size() / 3;
  h5::create_group(file, path, "/templates");
  h5::write_strings(file, path, "/templates/name", names, "1");
  h5::write_array(file, path, "/templates/radius", Kind::Float64, {n_t}, radius.data(), "m");
  h5::write_array(file, path, "/templates/vertex_offsets", Kind::Int64, {n_t + 1}, offsets.data(), "1");
  h5::write_array(file, path, "/templates/vertices", Kind::Float64, {n_v, 3}, vertices.data(), "m");
}

std::vector<PackedTemplate> read_templates(const h5::Reader &r) {
  using h5::any;
  std::vector<PackedTemplate> out;
  r.require_group("/templates");
  const auto radius = r.dataset<Real>("/templates/radius", {any});
  const hsize_t n_t = radius.dims[0];
  const auto names = r.strings("/templates/name", n_t);
  const auto offsets = r.dataset<std::int64_t>("/templates/vertex_offsets", {n_t + 1});
  const auto vertices = r.dataset<Real>("/templates/vertices", {any, 3});
  const auto n_v = static_cast<std::int64_t>(vertices.dims[0]);
  if (offsets.data[0] != 0) r.fail("/templates/vertex_offsets[0]", fmt::format("= {}, expected 0", offsets.data[0]));
  for (hsize_t t = 0; t < n_t; ++t)
    if (offsets.data[t + 1] < offsets.data[t] || offsets.data[t + 1] > n_v)
      r.fail(fmt::format("/templates/vertex_offsets[{}]", t + 1),
             fmt::format("= {} is not within [{}, {}]: the offsets must be monotone and end at the {} vertices",
                         offsets.data[t + 1], offsets.data[t], n_v, n_v));
  if (offsets.data[n_t] != n_v)
    r.fail(fmt::format("/templates/vertex_offsets[{}]", n_t),
           fmt::format("= {}, but /templates/vertices has {} rows", offsets.data[n_t], n_v));
  out.resize(n_t);
  for (hsize_t t = 0; t < n_t; ++t) {
    PackedTemplate &tp = out[t];
    tp.name = names[t];
    tp.radius = radius.data[t];
    for (auto v = offsets.data[t]; v < offsets.data[t + 1]; ++v)
      tp.vertices.push_back({vertices.data[3 * v], vertices.data[3 * v + 1], vertices.data[3 * v + 2]});
  }
  return out;
}

} // namespace polydem::io
