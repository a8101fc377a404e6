// Erosion of a convex polyhedron by r: every face plane n·x ≤ h moved to n·x ≤ h − r.
//
// Algorithm: the eroded body E = ∩_f {n_f·x ≤ h_f − r} is a subset of the core P, so E is P cut by
// the moved planes. P is held as its face polygons and cut by one plane at a time
// (Sutherland–Hodgman on every polygon; the points on the plane close the cut with a cap polygon).
// Vertices within tol of a plane are projected onto it; a crossing is interpolated from the inside
// endpoint of an edge to the outside one, so both faces of the edge get the same point and no 3×3
// solve of nearly parallel planes is needed. One convex hull of the surviving vertices then gives
// the core; faces that vanish simply drop out. A remnant below 1e-6 of the core's diameter, or
// one that is not a solid (fewer than 4 non-coplanar points), means r reached the inradius.
// h_f is the support value max_v n_f·v over all vertices (not only the face's own), so the core
// lies inside every plane and core_eroded ⊕ B(r) lies inside the core.

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "polydem/core/error.hpp"
#include "polydem/geometry/hull.hpp"
#include "polydem/geometry/voronoi.hpp"

namespace polydem::geometry {
namespace {

struct Plane {
  Vec3 n;
  Real h; ///< n·x ≤ h
};

/// Relative tolerance of the clipping (points this close to a plane are on it), times the diameter.
constexpr Real kRelTol = 1e-10;
/// A remnant smaller than this times the core's diameter counts as nothing (r at the inradius): its
/// hull would be dominated by rounding.
constexpr Real kMinRelExtent = 1e-6;

std::vector<Plane> support_planes(const ConvexCore &core) {
  std::vector<Plane> planes;
  planes.reserve(core.face_normals.size());
  for (const Vec3 &n : core.face_normals) {
    Real h = dot(n, core.vertices.front());
    for (const Vec3 &v : core.vertices) h = std::max(h, dot(n, v));
    planes.push_back({n, h});
  }
  return planes;
}

/// Appends p unless a point within tol is already there.
void add_unique(std::vector<Vec3> &pts, const Vec3 &p, Real tol) {
  for (const Vec3 &q : pts)
    if (norm2(p - q) <= tol * tol) return;
  pts.push_back(p);
}

using Polygon = std::vector<Vec3>;

std::vector<Polygon> face_polygons(const ConvexCore &core) {
  std::vector<Polygon> faces(core.num_faces());
  for (int f = 0; f < core.num_faces(); ++f)
    for (int k = core.face_offsets[f]; k < core.face_offsets[f + 1]; ++k)
      faces[f].push_back(core.vertices[core.face_vertices[k]]);
  return faces;
}

/// Cuts one polygon by n·x ≤ h (d: signed distances of its vertices); the points it leaves on the
/// plane go to cap.
Polygon clip_polygon(const Polygon &poly, const std::vector<Real> &d, const Plane &p, Real tol, Polygon &cap) {
  Polygon out;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (d[i] < -tol)
      out.push_back(poly[i]); // inside
    else if (d[i] <= tol) {   // on the plane
      out.push_back(poly[i] - d[i] * p.n);
      cap.push_back(out.back());
    }
    if ((d[i] < -tol && d[j] > tol) || (d[i] > tol && d[j] < -tol)) {
      const std::size_t in = d[i] < 0 ? i : j, outside = d[i] < 0 ? j : i;
      const Real t = d[in] / (d[in] - d[outside]);
      out.push_back(poly[in] + t * (poly[outside] - poly[in]));
      cap.push_back(out.back());
    }
  }
  return out;
}

/// Orders the points of a planar convex set (normal n) by angle about their centroid.
Polygon cap_polygon(const Polygon &points, const Vec3 &n, Real tol) {
  Polygon cap;
  for (const Vec3 &q : points) add_unique(cap, q, tol);
  if (cap.size() < 3) return {};
  Vec3 c{0, 0, 0};
  for (const Vec3 &q : cap) c += q;
  c = c / static_cast<Real>(cap.size());
  const Vec3 u = normalized(cross(n, std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0})), v = cross(n, u);
  const auto angle = [&](const Vec3 &q) { return std::atan2(dot(q - c, v), dot(q - c, u)); };
  std::sort(cap.begin(), cap.end(), [&](const Vec3 &a, const Vec3 &b) { return angle(a) < angle(b); });
  return cap;
}

/// Cuts the polytope (its face polygons) by n·x ≤ h; false when nothing solid is left.
bool clip(std::vector<Polygon> &faces, const Plane &p, Real tol) {
  bool cuts = false;
  for (const Polygon &f : faces)
    for (const Vec3 &q : f) cuts = cuts || dot(p.n, q) - p.h > tol;
  if (!cuts) return true;
  std::vector<Polygon> kept;
  Polygon on_plane;
  std::vector<Real> d;
  for (const Polygon &f : faces) {
    d.clear();
    for (const Vec3 &q : f) d.push_back(dot(p.n, q) - p.h);
    Polygon q = clip_polygon(f, d, p, tol, on_plane);
    if (q.size() >= 3) kept.push_back(std::move(q));
  }
  Polygon cap = cap_polygon(on_plane, p.n, tol);
  if (cap.empty() || kept.size() < 3) return false;
  kept.push_back(std::move(cap));
  faces = std::move(kept);
  return true;
}

/// The eroded core, or nullopt when less than a solid polyhedron remains.
std::optional<ConvexCore> try_erode(const ConvexCore &core, const std::vector<Plane> &planes, Real r, Real tol,
                                    Real min_extent) {
  std::vector<Polygon> faces = face_polygons(core);
  for (const Plane &p : planes)
    if (!clip(faces, {p.n, p.h - r}, tol)) return std::nullopt;
  std::vector<Vec3> pts;
  for (const Polygon &f : faces)
    for (const Vec3 &q : f) add_unique(pts, q, tol);
  if (pts.size() < 4) return std::nullopt;
  Real extent = 0;
  for (const Vec3 &q : pts) extent = std::max(extent, norm(q - pts.front()));
  if (extent < min_extent) return std::nullopt;
  ConvexCore eroded = convex_hull(pts);
  if (eroded.kind != CoreKind::Polyhedron) return std::nullopt;
  return eroded;
}

/// The largest erosion radius that still leaves a solid (about the inradius), by bisection.
Real erosion_limit(const ConvexCore &core, const std::vector<Plane> &planes, Real r_fail, Real tol, Real min_extent) {
  Real lo = 0, hi = r_fail;
  for (int it = 0; it < 40; ++it) {
    const Real mid = 0.5 * (lo + hi);
    bool solid = false;
    try {
      solid = try_erode(core, planes, mid, tol, min_extent).has_value();
    } catch (const Error &) { // a remnant the hull cannot resolve: count it as none
    }
    (solid ? lo : hi) = mid;
  }
  return lo;
}

} // namespace

ConvexCore erode(const ConvexCore &core, Real r) {
  POLYDEM_VERIFY(core.kind == CoreKind::Polyhedron,
                 fmt::format("erode: the core must be a polyhedron, got a {}", to_string(core.kind)));
  POLYDEM_VERIFY(std::isfinite(r) && r >= 0, fmt::format("erode: radius r = {} must be finite and >= 0", r));
  if (r == 0) return core;
  const std::vector<Plane> planes = support_planes(core);
  const Real size = diameter(core), tol = kRelTol * size, min_extent = kMinRelExtent * size;
  auto eroded = try_erode(core, planes, r, tol, min_extent);
  if (!eroded) {
    const Real limit = erosion_limit(core, planes, r, tol, min_extent);
    fail_verify(__FILE__, __LINE__,
                fmt::format("erode: radius r = {} leaves no solid core; r must be below the core's inradius "
                            "(the largest inscribed ball's radius), about {:.6g}",
                            r, limit));
  }
  return std::move(*eroded);
}

} // namespace polydem::geometry
