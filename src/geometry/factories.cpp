// Core factories: vertex lists centred on the origin, built through convex_hull so that every
// core has the same numbering and orientation conventions as a hull of user points.

#include "polydem/geometry/factories.hpp"

#include <cmath>
#include <string>

#include "polydem/core/error.hpp"
#include "polydem/geometry/hull.hpp"

namespace polydem::geometry {

namespace {

void require_positive(Real value, const char *what) {
  if (!(value > 0 && std::isfinite(value)))
    throw Error(std::string(what) + " must be positive and finite, got " + std::to_string(value));
}

} // namespace

ConvexCore point_core() { return convex_hull({{0, 0, 0}}); }

ConvexCore segment_core(Real length) {
  require_positive(length, "segment_core: length");
  const Real h = length / 2;
  return convex_hull({{-h, 0, 0}, {h, 0, 0}});
}

ConvexCore box_core(Real a, Real b, Real c) {
  require_positive(a, "box_core: a");
  require_positive(b, "box_core: b");
  require_positive(c, "box_core: c");
  std::vector<Vec3> v;
  for (int i = 0; i < 8; ++i) v.push_back({(i & 1 ? a : -a) / 2, (i & 2 ? b : -b) / 2, (i & 4 ? c : -c) / 2});
  return convex_hull(v);
}

ConvexCore tetrahedron_core(Real edge) {
  require_positive(edge, "tetrahedron_core: edge");
  const Real s = edge / (2 * std::sqrt(Real(2))); // (±1, ±1, ±1) with even parity has edge 2√2
  return convex_hull({{s, s, s}, {s, -s, -s}, {-s, s, -s}, {-s, -s, s}});
}

ConvexCore octahedron_core(Real edge) {
  require_positive(edge, "octahedron_core: edge");
  const Real s = edge / std::sqrt(Real(2)); // (±1, 0, 0) and permutations have edge √2
  return convex_hull({{s, 0, 0}, {-s, 0, 0}, {0, s, 0}, {0, -s, 0}, {0, 0, s}, {0, 0, -s}});
}

ConvexCore icosahedron_core(Real edge) {
  require_positive(edge, "icosahedron_core: edge");
  const Real s = edge / 2, t = s * (1 + std::sqrt(Real(5))) / 2; // (0, ±1, ±φ) cyclic: edge 2
  std::vector<Vec3> v;
  for (const Real a : {-s, s})
    for (const Real b : {-t, t}) {
      v.push_back({0, a, b});
      v.push_back({a, b, 0});
      v.push_back({b, 0, a});
    }
  return convex_hull(v);
}

} // namespace polydem::geometry
