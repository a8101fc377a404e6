// convex_hull: validate, classify by affine dimension (principal axes of the covariance), then
// build a point, segment, polygon (hull_planar.cpp) or polyhedron (qhull, hull_qhull.cpp).

#include "polydem/geometry/hull.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "hull_internal.hpp"
#include "polydem/core/error.hpp"

namespace polydem::geometry {

namespace {

void validate(const std::vector<Vec3> &points) {
  if (points.empty()) throw Error("convex_hull: no points");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 &p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Error(fmt::format("convex_hull: point {} has a non-finite coordinate ({}, {}, {})", i, p.x, p.y, p.z));
  }
}

// Sign convention for an axis: its largest-magnitude component is positive (deterministic).
Vec3 canonical_sign(const Vec3 &a) {
  const Real ax = std::abs(a.x), ay = std::abs(a.y), az = std::abs(a.z);
  const Real lead = (ax >= ay && ax >= az) ? a.x : (ay >= az ? a.y : a.z);
  return lead < 0 ? -a : a;
}

// Centroid and principal axes: major (largest spread), normal (smallest), minor = normal x major.
struct PrincipalFrame {
  Vec3 centre, major, minor, normal;
};

PrincipalFrame principal_frame(const std::vector<Vec3> &points) {
  Vec3 c{0, 0, 0};
  for (const Vec3 &p : points) c += p;
  c = c / static_cast<Real>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3 &p : points) {
    const Eigen::Vector3d d(p.x - c.x, p.y - c.y, p.z - c.z);
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov); // eigenvalues ascending
  const auto axis = [&](int i) {
    const Eigen::Vector3d e = eig.eigenvectors().col(i);
    return canonical_sign(normalized(Vec3{e(0), e(1), e(2)}));
  };
  const Vec3 major = axis(2), normal = axis(0);
  return {c, major, cross(normal, major), normal};
}

ConvexCore point_hull(const Vec3 &p) {
  ConvexCore core;
  core.kind = CoreKind::Point;
  core.vertices = {p};
  build_adjacency(core);
  return core;
}

// The two extreme points along the major axis (the first of equal ones), lower end first.
ConvexCore segment_hull(const std::vector<Vec3> &points, const PrincipalFrame &fr) {
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Real s = dot(points[i] - fr.centre, fr.major);
    if (s < dot(points[lo] - fr.centre, fr.major)) lo = i;
    if (s > dot(points[hi] - fr.centre, fr.major)) hi = i;
  }
  ConvexCore core;
  core.kind = CoreKind::Segment;
  core.vertices = {points[lo], points[hi]};
  build_adjacency(core);
  return core;
}

// Representatives of the points, in input order: a point within tol of an earlier representative
// is welded to it, so any two representatives are more than tol apart.
std::vector<Vec3> weld_points(const std::vector<Vec3> &points, Real tol) {
  std::vector<Vec3> reps;
  std::multimap<Real, int> by_x; // representatives by x coordinate
  for (const Vec3 &p : points) {
    bool welded = false;
    for (auto it = by_x.lower_bound(p.x - tol); it != by_x.end() && it->first <= p.x + tol && !welded; ++it)
      welded = norm(reps[it->second] - p) <= tol;
    if (welded) continue;
    by_x.emplace(p.x, static_cast<int>(reps.size()));
    reps.push_back(p);
  }
  return reps;
}

ConvexCore assemble_polyhedron(const std::vector<detail::HullFace> &faces, const std::vector<Vec3> &points) {
  std::vector<int> used;
  for (const auto &f : faces) used.insert(used.end(), f.ids.begin(), f.ids.end());
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  std::vector<int> new_id(points.size(), -1);
  ConvexCore core;
  core.kind = CoreKind::Polyhedron;
  for (int id : used) {
    new_id[id] = core.num_vertices();
    core.vertices.push_back(points[id]);
  }
  for (const auto &f : faces) {
    for (int id : f.ids) core.face_vertices.push_back(new_id[id]);
    core.face_offsets.push_back(static_cast<int>(core.face_vertices.size()));
    core.face_normals.push_back(normalized(detail::newell_normal(f.ids, points)));
  }
  build_adjacency(core);
  return core;
}

// qhull's facets, then clean-up: merging can expose collinear vertices and dropping slivers can
// expose coplanar neighbours. Should the cleaned core fail check_core (points scattered at about
// the tolerance), qhull's own facets are used instead.
ConvexCore polyhedron_hull(const std::vector<Vec3> &points, const Vec3 &centre, Real tol) {
  std::vector<Vec3> centred(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) centred[i] = points[i] - centre; // better conditioned for qhull
  const std::vector<detail::HullFace> raw = detail::qhull_3d_facets(centred);
  std::vector<detail::HullFace> faces = raw;
  for (int pass = 0; pass < 16; ++pass) {
    const bool merged = detail::merge_coplanar_faces(faces, points, tol);
    const bool removed = detail::remove_collinear_vertices(faces, points, tol);
    if (!merged && !removed) break;
  }
  ConvexCore core = assemble_polyhedron(faces, points);
  if (check_core(core).empty()) return core;
  core = assemble_polyhedron(raw, points);
  const std::string msg = check_core(core);
  if (!msg.empty()) throw Error("convex_hull: the hull of the points fails the core checks: " + msg);
  return core;
}

} // namespace

ConvexCore convex_hull(const std::vector<Vec3> &points, HullOptions opt) {
  validate(points);
  const PrincipalFrame fr = principal_frame(points);
  Real extent = 0, magnitude = 0, off_line = 0, off_plane = 0;
  for (const Vec3 &p : points) {
    const Vec3 d = p - fr.centre;
    extent = std::max(extent, norm(d));
    magnitude = std::max(magnitude, norm(p));
    off_line = std::max(off_line, norm(d - dot(d, fr.major) * fr.major));
    off_plane = std::max(off_plane, std::abs(dot(d, fr.normal)));
  }
  // Coordinates carry rounding of a few ulps of their magnitude: never resolve below that.
  const Real floor = 64 * std::numeric_limits<Real>::epsilon() * magnitude;
  if (extent <= std::max(opt.rel_tol * magnitude, floor)) return point_hull(points.front());
  const Real tol = std::max(opt.rel_tol * extent, floor);
  if (off_line <= tol) return segment_hull(points, fr);
  const std::vector<Vec3> reps = weld_points(points, tol);
  if (off_plane <= tol) return detail::planar_hull(reps, fr.centre, fr.normal, fr.major, fr.minor, tol);
  return polyhedron_hull(reps, fr.centre, tol);
}

} // namespace polydem::geometry
