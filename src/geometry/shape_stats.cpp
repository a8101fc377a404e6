// Zingg shape statistics of a template: extents of the dilated particle along its principal axes.

#include <algorithm>
#include <functional>

#include "polydem/geometry/voronoi.hpp"

namespace polydem::geometry {

ShapeStats shape_stats(const ShapeTemplate &t) {
  ShapeStats s;
  s.vertices = t.core.num_vertices();
  s.edges = t.core.num_edges();
  s.faces = t.core.num_faces();
  if (t.core.vertices.empty()) return s;
  // The core is stored in its principal frame: its extent along axis i is the spread of coordinate i.
  Real ext[3];
  for (int i = 0; i < 3; ++i) {
    Real lo = t.core.vertices.front()[i], hi = lo;
    for (const Vec3 &v : t.core.vertices) {
      lo = std::min(lo, v[i]);
      hi = std::max(hi, v[i]);
    }
    ext[i] = hi - lo + 2 * t.radius;
  }
  std::sort(ext, ext + 3, std::greater<>());
  s.length_l = ext[0];
  s.length_i = ext[1];
  s.length_s = ext[2];
  s.elongation = s.length_l > 0 ? s.length_i / s.length_l : 0;
  s.flatness = s.length_i > 0 ? s.length_s / s.length_i : 0;
  return s;
}

} // namespace polydem::geometry
