// Shape templates from the deck's shape specs: one per spec, `count` for a Voronoi group.

#include <fmt/format.h>

#include "polydem/geometry/factories.hpp"
#include "polydem/geometry/hull.hpp"
#include "polydem/geometry/voronoi.hpp"
#include "setup_internal.hpp"

namespace polydem::sim::detail {

namespace {

geometry::ConvexCore core_of(const io::ShapeSpec &s) {
  using io::ShapeKind;
  switch (s.kind) {
  case ShapeKind::Sphere:
    return geometry::point_core();
  case ShapeKind::Box:
    return geometry::box_core(s.size.x, s.size.y, s.size.z);
  case ShapeKind::Tetrahedron:
    return geometry::tetrahedron_core(s.edge);
  case ShapeKind::Octahedron:
    return geometry::octahedron_core(s.edge);
  case ShapeKind::Icosahedron:
    return geometry::icosahedron_core(s.edge);
  case ShapeKind::Points:
    return geometry::convex_hull(s.points);
  case ShapeKind::Voronoi:
    break;
  }
  throw Error(fmt::format("{}: not a single-core shape", s.where));
}

} // namespace

ShapeTable add_shapes(World &w, const std::vector<io::ShapeSpec> &specs, std::vector<std::string> &names) {
  ShapeTable table;
  for (const io::ShapeSpec &s : specs) {
    std::vector<int> &ids = table[s.name];
    try {
      if (s.kind != io::ShapeKind::Voronoi) {
        ids.push_back(w.add_shape(geometry::make_template(s.name, core_of(s), s.radius)));
        names.push_back(s.name);
        continue;
      }
      geometry::VoronoiOptions opt;
      opt.seed = s.seed;
      opt.count = s.count;
      opt.radius_fraction = s.radius_fraction;
      int k = 0;
      for (const geometry::ShapeTemplate &unit : geometry::voronoi_shapes(opt)) {
        geometry::ConvexCore core = unit.core;
        for (Vec3 &v : core.vertices) v = s.diameter * v;
        const std::string name = fmt::format("{}#{}", s.name, k++);
        ids.push_back(w.add_shape(geometry::make_template(name, core, s.diameter * unit.radius)));
        names.push_back(name);
      }
    } catch (const Error &e) {
      throw Error(fmt::format("{}: {}", s.where, e.what()));
    }
  }
  return table;
}

} // namespace polydem::sim::detail
