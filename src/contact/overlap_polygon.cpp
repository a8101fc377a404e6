#include "overlap_polygon.hpp"

#include <algorithm>
#include <cmath>

namespace polydem::contact::detail {

namespace {

/// ∫₀¹ τ^k δ(τ)^{3/2} dτ (k = 0, 1, 2) and ∫₀¹ τ^k δ(τ)^{5/2} dτ (k = 0, 1) for δ linear from a²
/// to b² (a, b ≥ 0).
struct SlabMoments {
  Real f0 = 0, f1 = 0, f2 = 0, e0 = 0, e1 = 0;
};

SlabMoments slab_moments(Real a, Real b) {
  SlabMoments m;
  const Real s = a + b;
  if (!(s > 0)) return m;
  const Real a2 = a * a, b2 = b * b, a3 = a2 * a, b3 = b2 * b, a4 = a2 * a2, b4 = b2 * b2;
  m.f0 = 2 * (a4 + a3 * b + a2 * b2 + a * b3 + b4) / (5 * s);
  m.f1 = 2 * (2 * a4 * a + 4 * a4 * b + 6 * a3 * b2 + 8 * a2 * b3 + 10 * a * b4 + 5 * b4 * b) / (35 * s * s);
  m.f2 =
      2 *
      (8 * a3 * a3 + 24 * a4 * a * b + 48 * a4 * b2 + 80 * a3 * b3 + 120 * a2 * b4 + 105 * a * b4 * b + 35 * b3 * b3) /
      (315 * s * s * s);
  m.e0 = 2 * (a3 * a3 + a4 * a * b + a4 * b2 + a3 * b3 + a2 * b4 + a * b4 * b + b3 * b3) / (7 * s);
  m.e1 = 2 *
         (2 * a4 * a3 + 4 * a3 * a3 * b + 6 * a4 * a * b2 + 8 * a4 * b3 + 10 * a3 * b4 + 12 * a2 * b4 * b +
          14 * a * b3 * b3 + 7 * b4 * b3) /
         (63 * s * s);
  return m;
}

/// The chords of a convex polygon at the sorted values cuts[0..m) of s = ê·x: their ends' mean (3D)
/// and their lengths along ê₂. Each edge adds its points to the chords its s-range spans, edges in
/// polygon order (so each chord sees its edges in the same order whatever the other chords).
void chords(const OverlapPolygon &poly, const Real *s, const Vec3 &e2, const Real *cuts, int m, Vec3 *mid,
            Real *width) {
  Real lo[OverlapPolygon::kMax], hi[OverlapPolygon::kMax];
  Vec3 x_lo[OverlapPolygon::kMax], x_hi[OverlapPolygon::kMax];
  bool any[OverlapPolygon::kMax] = {};
  const auto take = [&](int j, const Vec3 &x) {
    const Real t = dot(e2, x);
    if (!any[j] || t < lo[j]) lo[j] = t, x_lo[j] = x;
    if (!any[j] || t > hi[j]) hi[j] = t, x_hi[j] = x;
    any[j] = true;
  };
  for (int k = 0; k < poly.n; ++k) {
    const int l = (k + 1) % poly.n;
    const Real s_min = std::min(s[k], s[l]), s_max = std::max(s[k], s[l]);
    for (int j = static_cast<int>(std::lower_bound(cuts, cuts + m, s_min) - cuts); j < m && cuts[j] <= s_max; ++j) {
      if (s[k] == s[l]) {
        take(j, poly.p[k]);
        take(j, poly.p[l]);
      } else {
        take(j, poly.p[k] + ((cuts[j] - s[k]) / (s[l] - s[k])) * (poly.p[l] - poly.p[k]));
      }
    }
  }
  for (int j = 0; j < m; ++j) {
    mid[j] = any[j] ? Real(0.5) * (x_lo[j] + x_hi[j]) : Vec3{0, 0, 0};
    width[j] = any[j] ? hi[j] - lo[j] : 0;
  }
}

} // namespace

void clip_polygon(OverlapPolygon &poly, const Vec3 &g, Real c, bool cut) {
  Real side[OverlapPolygon::kMax];
  bool inside = true;
  for (int k = 0; k < poly.n; ++k) {
    side[k] = dot(g, poly.p[k]) + c;
    inside = inside && side[k] >= 0;
  }
  if (inside) return; // nothing to cut (as often as not: a face's edge that P lies within)
  Vec3 p[OverlapPolygon::kMax];
  bool flag[OverlapPolygon::kMax];
  int n = 0;
  for (int k = 0; k < poly.n; ++k) {
    const int l = k + 1 < poly.n ? k + 1 : 0;
    const Real sk = side[k], sl = side[l];
    if (sk >= 0 && n < OverlapPolygon::kMax) {
      p[n] = poly.p[k];
      flag[n++] = poly.cut[k];
    }
    if ((sk >= 0) != (sl >= 0) && n < OverlapPolygon::kMax) {
      p[n] = poly.p[k] + (sk / (sk - sl)) * (poly.p[l] - poly.p[k]);
      flag[n++] = cut;
    }
  }
  std::copy(p, p + n, poly.p);
  std::copy(flag, flag + n, poly.cut);
  poly.n = n;
}

Real polygon_area(const OverlapPolygon &poly, const Vec3 &n) {
  Real area = 0;
  for (int k = 1; k + 1 < poly.n; ++k) area += dot(cross(poly.p[k] - poly.p[0], poly.p[k + 1] - poly.p[0]), n);
  return Real(0.5) * std::abs(area);
}

PatchIntegrals integrate_patch(const OverlapPolygon &poly, const Vec3 &n, const Vec3 &g, Real c) {
  PatchIntegrals r;
  if (poly.n < 3) return r;
  // Slabs across the in-plane gradient of δ (any in-plane direction when δ is uniform).
  Vec3 e = g - dot(g, n) * n;
  if (!(dot(e, e) > 1e-24 * dot(g, g))) e = poly.p[1] - poly.p[0] - dot(poly.p[1] - poly.p[0], n) * n;
  if (!(dot(e, e) > 0)) return r;
  e = normalized(e);
  const Vec3 e2 = cross(n, e);
  Real s[OverlapPolygon::kMax], cuts[OverlapPolygon::kMax];
  for (int k = 0; k < poly.n; ++k) cuts[k] = s[k] = dot(e, poly.p[k]);
  std::sort(cuts, cuts + poly.n);
  const int m = static_cast<int>(std::unique(cuts, cuts + poly.n) - cuts);
  Vec3 mid[OverlapPolygon::kMax], moment{0, 0, 0};
  Real width[OverlapPolygon::kMax], root[OverlapPolygon::kMax];
  chords(poly, s, e2, cuts, m, mid, width);
  for (int j = 0; j < m; ++j) root[j] = std::sqrt(std::max(Real(0), dot(g, mid[j]) + c));
  for (int j = 0; j + 1 < m; ++j) {
    const Real h = cuts[j + 1] - cuts[j], w0 = width[j], dw = width[j + 1] - w0;
    const SlabMoments q = slab_moments(root[j], root[j + 1]);
    const Vec3 dm = mid[j + 1] - mid[j];
    r.area += h * Real(0.5) * (w0 + width[j + 1]);
    r.integral += h * (w0 * q.f0 + dw * q.f1);
    r.energy += h * (w0 * q.e0 + dw * q.e1);
    moment += h * ((w0 * q.f0) * mid[j] + q.f1 * (w0 * dm + dw * mid[j]) + (dw * q.f2) * dm);
  }
  if (r.integral > 0) r.centre = moment / r.integral;
  return r;
}

Real smooth_step(Real x, Real lo, Real hi, Real &slope) {
  const Real t = (x - lo) / (hi - lo);
  if (t <= 0 || t >= 1) {
    slope = 0;
    return t >= 1 ? 1 : 0;
  }
  slope = 6 * t * (1 - t) / (hi - lo);
  return t * t * (3 - 2 * t);
}

bool share_patch(const OverlapPolygon &positive, const Vec3 &n, const Vec3 &g, Real c, Real full_area,
                 std::span<const Vec3> points, std::span<FeatureContact *const> members, FacePatch &patch, Vec3 &centre,
                 PatchCut &cut) {
  if (positive.n < 3 || members.empty()) return false;
  const PatchIntegrals in = integrate_patch(positive, n, g, c);
  if (!(in.integral > 0 && in.area > 0)) return false;
  // Fan shares about the area centroid (that of the polygon's corners' fan from corner 0).
  Vec3 centroid{0, 0, 0};
  Real area = 0;
  for (int k = 1; k + 1 < positive.n; ++k) {
    const Real a = dot(cross(positive.p[k] - positive.p[0], positive.p[k + 1] - positive.p[0]), n);
    area += a;
    centroid += a * (positive.p[0] + positive.p[k] + positive.p[k + 1]);
  }
  if (!(std::abs(area) > 0)) return false;
  centroid = centroid / (3 * area);
  Real tri[OverlapPolygon::kMax], share[kMaxPairContacts] = {};
  for (int k = 0; k < positive.n; ++k)
    tri[k] = std::abs(dot(cross(positive.p[k] - centroid, positive.p[(k + 1) % positive.n] - centroid), n));
  Real total = 0;
  for (int k = 0; k < positive.n; ++k) {
    if (positive.cut[k]) continue;
    const Real d = std::max(Real(0), dot(g, positive.p[k]) + c);
    const Real w = (tri[(k + positive.n - 1) % positive.n] + tri[k]) * d * std::sqrt(d);
    if (!(w > 0)) continue;
    size_t best = 0;
    Real best_d2 = -1;
    for (size_t j = 0; j < points.size(); ++j) {
      Vec3 v = points[j] - positive.p[k];
      v -= dot(v, n) * n;
      if (best_d2 < 0 || dot(v, v) < best_d2) best = j, best_d2 = dot(v, v);
    }
    share[best] += w;
    total += w;
  }
  if (!(total > 0)) return false;
  for (size_t j = 0; j < members.size(); ++j) members[j]->weight = share[j] / total;
  patch = FacePatch{};
  patch.area = full_area;
  patch.positive_area = in.area;
  patch.integral = in.integral;
  patch.energy = in.energy;
  centre = in.centre;
  // The cut at δ = 0: the segment between P₊'s two cut corners (a convex polygon, affine δ).
  cut = PatchCut{};
  Vec3 ends[2];
  int found = 0;
  for (int k = 0; k < positive.n && found < 2; ++k)
    if (positive.cut[k]) ends[found++] = positive.p[k];
  if (found == 2) {
    cut.length = norm(ends[1] - ends[0]);
    cut.middle = Real(0.5) * (ends[0] + ends[1]);
    cut.gradient = norm(g - dot(g, n) * n);
  }
  return true;
}

bool patch_bears(const OverlapPolygon &positive, const Vec3 &n, Real full_area) {
  return positive.n >= 3 && polygon_area(positive, n) > kPatchFractionLow * full_area;
}

void set_patch_blend(FacePatch &patch, const Vec3 &n, const Vec3 &m, Real sin_tol, Real sin_half_tol,
                     const Vec3 &centre, const PatchCut &cut, const Quat &q, const Vec3 &x_a, const Vec3 &x_b,
                     bool pair) {
  const Vec3 axis = cross(m, n);
  const Real sin_theta = norm(axis), cos_theta = -dot(n, m);
  Real slope_angle = 0, slope_area = 0;
  const Real lambda_angle = smooth_step(sin_theta, sin_tol, sin_half_tol, slope_angle);
  const Real lambda_area =
      smooth_step(patch.positive_area / patch.area, kPatchFractionLow, kPatchFractionHigh, slope_area);
  // ∂θ/∂φ_B = (m × n)/sin θ; ∂A₊/∂δ(cut's middle) = length / |∇δ|.
  patch.blend = lambda_angle * lambda_area;
  patch.blend_gradient =
      sin_theta > 0 ? rotate(q, (lambda_area * slope_angle * cos_theta / sin_theta) * axis) : Vec3{0, 0, 0};
  patch.blend_line = cut.gradient > 0 ? lambda_angle * slope_area / patch.area * cut.length / cut.gradient : 0;
  const Vec3 lever_centre = rotate(q, centre), lever_cut = rotate(q, cut.middle);
  const Real nm = dot(n, m);
  patch.normal = rotate(q, -m);
  patch.secant = pair ? 1 / std::abs(nm) : Real(1);
  patch.twist = pair ? rotate(q, (-1 / nm) * axis) : Vec3{0, 0, 0};
  patch.lever_a = lever_centre;
  patch.lever_b = x_a + lever_centre - x_b;
  patch.line_lever_a = lever_cut;
  patch.line_lever_b = x_a + lever_cut - x_b;
}

} // namespace polydem::contact::detail
