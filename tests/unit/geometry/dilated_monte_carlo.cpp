#include "dilated_monte_carlo.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "random_pose.hpp"

namespace polydem::test {

using geometry::ConvexCore;
using geometry::CoreKind;

namespace {

Real distance_to_segment(const Vec3 &p, const Vec3 &a, const Vec3 &b) {
  const Vec3 d = b - a;
  const Real t = std::clamp(dot(p - a, d) / norm2(d), Real(0), Real(1));
  return norm(p - (a + t * d));
}

// The projection of p onto the plane of face f lies inside the (convex) face.
bool projects_inside(const ConvexCore &c, int f, const Vec3 &p) {
  const int begin = c.face_offsets[f], n = c.face_size(f);
  for (int k = 0; k < n; ++k) {
    const Vec3 &a = c.vertices[c.face_vertices[begin + k]];
    const Vec3 &b = c.vertices[c.face_vertices[begin + (k + 1) % n]];
    if (dot(cross(b - a, p - a), c.face_normals[f]) < 0) return false;
  }
  return true;
}

Real height_above(const ConvexCore &c, int f, const Vec3 &p) {
  return dot(c.face_normals[f], p - c.vertices[c.face_vertices[c.face_offsets[f]]]);
}

} // namespace

Real distance_to_core(const ConvexCore &c, const Vec3 &p) {
  if (c.kind == CoreKind::Point) return norm(p - c.vertices[0]);
  if (c.kind == CoreKind::Polyhedron) {
    Real h = -std::numeric_limits<Real>::infinity();
    for (int f = 0; f < c.num_faces(); ++f) h = std::max(h, height_above(c, f, p));
    if (h <= 0) return 0;
  }
  // Outside (or a flat core): the nearest point is inside a face or on an edge.
  Real d = std::numeric_limits<Real>::infinity();
  for (int f = 0; f < c.num_faces(); ++f)
    if (projects_inside(c, f, p)) d = std::min(d, std::abs(height_above(c, f, p)));
  for (const auto &e : c.edges) d = std::min(d, distance_to_segment(p, c.vertices[e[0]], c.vertices[e[1]]));
  return d;
}

bool inside_dilated(const ConvexCore &c, const Vec3 &p, Real radius) {
  if (c.kind == CoreKind::Polyhedron) { // cheap answers from the face planes first
    Real h = -std::numeric_limits<Real>::infinity();
    for (int f = 0; f < c.num_faces() && h <= radius; ++f) h = std::max(h, height_above(c, f, p));
    if (h > radius) return false; // the distance is at least the largest height
    if (h <= 0) return true;
  }
  return distance_to_core(c, p) <= radius;
}

MonteCarloMoments monte_carlo_moments(const ConvexCore &core, Real radius, const Vec3 &about, int samples,
                                      std::uint64_t seed) {
  Vec3 lo = core.vertices[0], hi = core.vertices[0];
  for (const Vec3 &v : core.vertices) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  lo -= Vec3{radius, radius, radius};
  hi += Vec3{radius, radius, radius};
  const Real box = (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
  Rng rng(seed);
  std::array<Real, 10> sum{}, sum2{};
  for (int i = 0; i < samples; ++i) {
    const Vec3 x{uniform(rng, lo.x, hi.x), uniform(rng, lo.y, hi.y), uniform(rng, lo.z, hi.z)};
    if (!inside_dilated(core, x, radius)) continue;
    const Vec3 y = x - about;
    const Real y2 = norm2(y);
    const std::array<Real, 10> f{1,          y.x,        y.y,       y.z, y2 - y.x * y.x, y2 - y.y * y.y, y2 - y.z * y.z,
                                 -y.x * y.y, -y.x * y.z, -y.y * y.z};
    for (int k = 0; k < 10; ++k) {
      sum[k] += f[k];
      sum2[k] += f[k] * f[k];
    }
  }
  MonteCarloMoments out;
  const Real n = samples;
  for (int k = 0; k < 10; ++k) {
    const Real mean = sum[k] / n, var = std::max(Real(0), sum2[k] / n - mean * mean);
    out.value[k] = box * mean;
    out.sigma[k] = box * std::sqrt(var / (n - 1));
  }
  return out;
}

} // namespace polydem::test
