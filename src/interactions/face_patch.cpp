#include "face_patch.hpp"

#include <algorithm>
#include <cmath>

namespace polydem::interactions {

namespace {

/// A unit vector ⊥ n.
Vec3 any_perpendicular(const Vec3 &n) {
  const Vec3 t = std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  return normalized(cross(n, t));
}

/// A monotone stand-in for the polar angle of (x, y) in [0, 4) (the "diamond angle"): the same
/// cyclic order as atan2, without its cost.
Real pseudo_angle(Real x, Real y) {
  const Real l1 = std::abs(x) + std::abs(y);
  if (!(l1 > 0)) return 0;
  if (y >= 0) return x >= 0 ? y / l1 : 1 - x / l1;
  return x < 0 ? 2 - y / l1 : 3 + x / l1;
}

} // namespace

void make_face_patch(std::span<const contact::FeatureContact> contacts, FacePatch &p) {
  p = FacePatch{};
  Vec3 n_sum{0, 0, 0}, centre{0, 0, 0};
  for (int k = 0; k < static_cast<int>(contacts.size()); ++k) {
    if (!contacts[k].face_face) continue;
    p.index[p.n++] = k;
    n_sum += contacts[k].normal;
    centre += contacts[k].lever_a;
  }
  p.normal = normalized(n_sum);
  centre = centre / static_cast<Real>(p.n);
  // Corners in angular order about the centroid (lever arms from A's centre: a common origin).
  const Vec3 e1 = any_perpendicular(p.normal), e2 = cross(p.normal, e1);
  Real angle[contact::kMaxPairContacts];
  for (int k = 0; k < p.n; ++k) {
    const Vec3 d = contacts[p.index[k]].lever_a - centre;
    angle[k] = pseudo_angle(dot(d, e1), dot(d, e2));
  }
  int order[contact::kMaxPairContacts];
  for (int k = 0; k < p.n; ++k) order[k] = k;
  std::sort(order, order + p.n, [&](int x, int y) { return angle[x] < angle[y] || (angle[x] == angle[y] && x < y); });
  int sorted[contact::kMaxPairContacts];
  for (int k = 0; k < p.n; ++k) sorted[k] = p.index[order[k]];
  std::copy(sorted, sorted + p.n, p.index);
  // Fan triangles centroid–c_k–c_{k+1}.
  Real tri[contact::kMaxPairContacts];
  for (int k = 0; k < p.n; ++k) {
    const Vec3 a = contacts[p.index[k]].lever_a - centre, b = contacts[p.index[(k + 1) % p.n]].lever_a - centre;
    tri[k] = Real(0.5) * std::abs(dot(cross(a, b), p.normal));
    p.area += tri[k];
  }
  for (int k = 0; k < p.n; ++k)
    p.weight[k] = p.area > 0 ? Real(0.5) * (tri[(k + p.n - 1) % p.n] + tri[k]) / p.area : Real(1) / p.n;
}

} // namespace polydem::interactions
