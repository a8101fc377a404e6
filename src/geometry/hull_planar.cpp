// Planar hulls: project onto the best-fit plane, 2-d hull with qhull, order counter-clockwise
// about the normal, and build the two-faced Polygon core (front +n, back -n).

#include <algorithm>
#include <cmath>
#include <numeric>

#include "hull_internal.hpp"
#include "polydem/core/error.hpp"

namespace polydem::geometry::detail {

namespace {

// Hull vertex ids ordered counter-clockwise in the (x, y) plane, by angle about their mean.
void sort_counter_clockwise(std::vector<int> &ids, const std::vector<double> &xy) {
  double cx = 0, cy = 0;
  for (int id : ids) {
    cx += xy[2 * id];
    cy += xy[2 * id + 1];
  }
  cx /= static_cast<double>(ids.size());
  cy /= static_cast<double>(ids.size());
  std::vector<std::pair<double, int>> keyed;
  keyed.reserve(ids.size());
  for (int id : ids) keyed.emplace_back(std::atan2(xy[2 * id + 1] - cy, xy[2 * id] - cx), id);
  std::sort(keyed.begin(), keyed.end());
  for (std::size_t k = 0; k < ids.size(); ++k) ids[k] = keyed[k].second;
}

} // namespace

ConvexCore planar_hull(const std::vector<Vec3> &points, const Vec3 &c, const Vec3 &n, const Vec3 &u, const Vec3 &v,
                       Real tol) {
  std::vector<double> xy;
  xy.reserve(2 * points.size());
  for (const Vec3 &p : points) {
    xy.push_back(dot(p - c, u));
    xy.push_back(dot(p - c, v));
  }
  std::vector<HullFace> polygon(1);
  polygon[0].ids = qhull_2d_vertices(xy);
  sort_counter_clockwise(polygon[0].ids, xy);
  polygon[0].normal = n;
  remove_collinear_vertices(polygon, points, tol);
  if (polygon.empty()) throw Error("convex_hull: the planar hull collapsed to a line");
  const std::vector<int> &ids = polygon[0].ids;
  const int m = static_cast<int>(ids.size());

  ConvexCore core;
  core.kind = CoreKind::Polygon;
  for (int id : ids) core.vertices.push_back(points[id]);
  core.face_vertices.resize(2 * m);
  std::iota(core.face_vertices.begin(), core.face_vertices.begin() + m, 0);
  std::reverse_copy(core.face_vertices.begin(), core.face_vertices.begin() + m, core.face_vertices.begin() + m);
  core.face_offsets = {0, m, 2 * m};
  Vec3 front = normalized(newell_normal(ids, points));
  if (dot(front, n) <= 0) front = n; // cannot happen for a counter-clockwise polygon; keep +n
  core.face_normals = {front, -front};
  build_adjacency(core);
  return core;
}

} // namespace polydem::geometry::detail
