#include "polydem/scenario/ballast_stones.hpp"

#include <cmath>

#include <fmt/format.h>

#include "polydem/core/error.hpp"
#include "polydem/core/keyed_random.hpp"
#include "polydem/geometry/voronoi.hpp"

namespace polydem::scenario {

Real sieve_size(const geometry::ShapeTemplate &t, Real s) {
  const geometry::ShapeStats st = geometry::shape_stats(t);
  return s * std::sqrt((st.length_i * st.length_i + st.length_s * st.length_s) / 2);
}

StoneSet make_stones(const StoneOptions &opt) {
  validate(opt.gradation);
  POLYDEM_VERIFY(opt.count >= 1 && opt.shapes >= 1,
                 fmt::format("stones: expected count >= 1 and shapes >= 1, got {} and {}", opt.count, opt.shapes));
  geometry::VoronoiOptions vo;
  vo.seed = opt.seed;
  vo.count = opt.shapes;
  vo.radius_fraction = opt.radius > 0 ? 0 : opt.radius_fraction;
  vo.stretch = opt.stretch;
  const std::vector<geometry::ShapeTemplate> cells = geometry::voronoi_shapes(vo);
  std::vector<Real> unit_size;
  for (const geometry::ShapeTemplate &t : cells) unit_size.push_back(sieve_size(t, 1));

  StoneSet out;
  out.size = sample_sizes(opt.gradation, opt.count, opt.seed);
  const int k_count = static_cast<int>(cells.size());
  if (opt.radius <= 0) out.templates = cells;
  for (int i = 0; i < opt.count; ++i) {
    const Real u = keyed_uniforms(opt.seed, i, Purpose::Shape)[0];
    const int k = std::min(k_count - 1, static_cast<int>(u * k_count));
    const Real s = out.size[i] / unit_size[k];
    if (opt.radius <= 0) {
      out.shape.push_back(k);
      out.scale.push_back(s);
      continue;
    }
    // Absolute radius: scale the cell, erode by r, dilate — and rescale until the dilated stone's
    // sieve size is d (erosion rounds the corners and may turn the principal axes).
    geometry::ShapeTemplate stone;
    Real si = s;
    for (int iter = 0; iter < 4; ++iter) {
      geometry::ConvexCore core = cells[k].core;
      for (Vec3 &v : core.vertices) v = si * v;
      try {
        stone = geometry::make_template(fmt::format("stone{}#{}", k, i), geometry::erode(core, opt.radius), opt.radius);
      } catch (const Error &e) {
        throw Error(fmt::format("stone {} ({:.4g} m, template {}): the dilation radius {:g} m leaves no core: {}", i,
                                out.size[i], k, opt.radius, e.what()));
      }
      si *= out.size[i] / sieve_size(stone, 1);
    }
    out.templates.push_back(std::move(stone));
    out.shape.push_back(i);
    out.scale.push_back(1);
  }
  return out;
}

} // namespace polydem::scenario
