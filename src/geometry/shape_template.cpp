// Shape templates: a core and its radius moved to the principal frame of the dilated body.

#include "polydem/geometry/shape_template.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "polydem/core/error.hpp"

namespace polydem::geometry {

namespace {

Eigen::Matrix3d to_eigen(const Mat3 &a) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = a(i, j);
  return m;
}

Mat3 to_mat3(const Eigen::Matrix3d &m) {
  Mat3 a = Mat3::zero();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a(i, j) = m(i, j);
  return a;
}

/// Flips v so that its largest-magnitude component is positive (a canonical sign).
Eigen::Vector3d canonical_sign(Eigen::Vector3d v) {
  Eigen::Index k = 0;
  v.cwiseAbs().maxCoeff(&k);
  return v(k) < 0 ? Eigen::Vector3d(-v) : v;
}

/// Principal axes (columns, ascending moments, right-handed) made canonical where moments are
/// equal within `tol` (relative): the axes are then not defined by the inertia, so they are taken
/// as close as possible to the input axes — a cube or a sphere keeps its input frame exactly.
Eigen::Matrix3d canonical_axes(const Eigen::Vector3d &m, Eigen::Matrix3d q) {
  const double tol = 1e-9 * std::max(std::abs(m(2)), 1e-300);
  const bool eq01 = m(1) - m(0) <= tol, eq12 = m(2) - m(1) <= tol;
  if (eq01 && eq12) return Eigen::Matrix3d::Identity();
  if (eq01 || eq12) {
    // One distinct axis e; the degenerate pair spans the plane ⊥ e: its first axis is the input
    // axis with the largest projection on that plane.
    const int distinct = eq01 ? 2 : 0, first = eq01 ? 0 : 1, second = eq01 ? 1 : 2;
    const Eigen::Vector3d e = canonical_sign(q.col(distinct));
    Eigen::Index k = 0;
    (Eigen::Vector3d::Ones() - e.cwiseAbs2()).maxCoeff(&k);
    const Eigen::Vector3d a = (Eigen::Vector3d::Unit(k) - e(k) * e).normalized();
    q.col(distinct) = e;
    q.col(first) = a;
    q.col(second) = e.cross(a);
  } else {
    for (int c = 0; c < 3; ++c) q.col(c) = canonical_sign(q.col(c));
  }
  if (q.determinant() < 0) q.col(2) = -q.col(2);
  return q;
}

Mat3 diagonal(const Vec3 &d) { return {{{d.x, 0, 0}, {0, d.y, 0}, {0, 0, d.z}}}; }

void check_template_inputs(const std::string &name, const ConvexCore &core, Real radius) {
  POLYDEM_VERIFY(std::isfinite(radius) && radius >= 0,
                 fmt::format("shape '{}': radius must be finite and >= 0, got {}", name, radius));
  POLYDEM_VERIFY(core.num_vertices() > 0, fmt::format("shape '{}': the core has no vertices", name));
  POLYDEM_VERIFY(core.kind == CoreKind::Polyhedron || radius > 0,
                 fmt::format("shape '{}': a {} core with radius {} has zero volume; give a radius > 0", name,
                             to_string(core.kind), radius));
  const std::string problem = check_core(core);
  POLYDEM_VERIFY(problem.empty(), fmt::format("shape '{}': invalid core: {}", name, problem));
}

} // namespace

ShapeTemplate make_template(std::string name, ConvexCore core, Real radius) {
  check_template_inputs(name, core, radius);
  const MassProperties input = dilated_mass_properties(core, radius);
  POLYDEM_VERIFY(input.volume > 0, fmt::format("shape '{}': zero volume", name));
  // Columns of Q: the principal axes (ascending moments) in the input frame; made right-handed.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(to_eigen(input.inertia));
  POLYDEM_VERIFY(eig.info() == Eigen::Success, fmt::format("shape '{}': inertia eigen-decomposition failed", name));
  const Eigen::Vector3d moments = eig.eigenvalues();
  const Eigen::Matrix3d q = canonical_axes(moments, eig.eigenvectors());

  ShapeTemplate t;
  t.name = std::move(name);
  t.radius = radius;
  t.to_input = {to_mat3(q), input.centroid};
  transform_core(core, t.to_input.inverse());
  t.core = std::move(core);
  t.principal_moments = {moments(0), moments(1), moments(2)};
  t.mass.volume = input.volume;
  t.mass.surface_area = input.surface_area;
  t.mass.centroid = {0, 0, 0};
  t.mass.inertia = diagonal(t.principal_moments);
  Real r_max = 0;
  for (const Vec3 &v : t.core.vertices) r_max = std::max(r_max, norm(v));
  t.bounding_radius = r_max + radius;
  return t;
}

MassProperties input_frame_mass_properties(const ShapeTemplate &t) {
  MassProperties m = t.mass;
  const Mat3 &r = t.to_input.rotation;
  m.centroid = t.to_input.apply(t.mass.centroid);
  m.inertia = r * t.mass.inertia * transpose(r);
  return m;
}

} // namespace polydem::geometry
