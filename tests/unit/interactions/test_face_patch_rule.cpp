// The face–face area rule (polydem/interactions/pair_forces.hpp): a uniform overlap gives
// F_n(δ; R_c(A)) whatever the number of corners of the overlap polygon, R_c from its area, and the
// corner weights are positive and sum to 1.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "face_patch.hpp"
#include "pair_forces_fixture.hpp"
#include "polydem/laws/normal.hpp"
#include "random_pose.hpp"

using namespace polydem;
using namespace polydem::interactions;
using contact::ContactType;
using contact::FeatureContact;
using contact::FeatureKind;
using test::evaluate;
using test::granite_law;
using test::make_setup;

namespace {

constexpr Real kPi = std::numbers::pi_v<Real>;

Real rel(Real got, Real want) { return std::abs(got - want) / std::abs(want); }

// ---------------------------------------------------------------------------------------------------
// Face–face: the area rule

struct Polygon {
  std::vector<Vec3> corners; ///< in the plane z = 0 of the patch frame
};

/// Shoelace area of a convex polygon given in any order (sorted about its vertex mean).
Real convex_area(std::vector<Vec3> p) {
  Vec3 m{0, 0, 0};
  for (const Vec3 &c : p) m += c;
  m = m / static_cast<Real>(p.size());
  std::sort(p.begin(), p.end(), [&](const Vec3 &x, const Vec3 &y) {
    return std::atan2(x.y - m.y, x.x - m.x) < std::atan2(y.y - m.y, y.x - m.x);
  });
  Real a = 0;
  for (size_t k = 0; k < p.size(); ++k) {
    const Vec3 &u = p[k], &v = p[(k + 1) % p.size()];
    a += u.x * v.y - v.x * u.y;
  }
  return std::abs(a) / 2;
}

/// The face–face corner contacts of a flat polygon posed by (q, origin), uniform overlap δ; A's
/// centre below the plane, B's above; corners handed over in a shuffled order.
std::vector<FeatureContact> patch_contacts(const std::vector<Vec3> &poly, const Quat &q, const Vec3 &origin,
                                           Real overlap, test::Rng &rng) {
  const Vec3 n = rotate(q, Vec3{0, 0, 1});
  const Vec3 xa = origin - 0.011 * n + rotate(q, Vec3{0.001, -0.002, 0}), xb = origin + 0.013 * n;
  std::vector<FeatureContact> out;
  for (size_t k = 0; k < poly.size(); ++k) {
    FeatureContact c;
    c.kind_a = k % 2 ? FeatureKind::Vertex : FeatureKind::Edge;
    c.kind_b = k % 2 ? FeatureKind::Face : FeatureKind::Edge;
    c.type = k % 2 ? ContactType::VertexFace : ContactType::EdgeEdge;
    c.id_a = static_cast<int>(k);
    c.id_b = static_cast<int>(2 * k);
    c.face_face = true;
    c.face_a = 4;
    c.face_b = 1;
    c.normal = n;
    c.overlap = overlap;
    c.point = origin + rotate(q, poly[k]);
    c.lever_a = c.point - xa;
    c.lever_b = c.point - xb;
    out.push_back(c);
  }
  for (size_t k = out.size() - 1; k > 0; --k)
    std::swap(out[k], out[static_cast<size_t>(test::uniform(rng, 0, static_cast<Real>(k + 1) - 1e-9))]);
  return out;
}

std::vector<Vec3> square(Real side) {
  const Real h = side / 2;
  return {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
}

/// The square with 1–3 extra corners at random places along each side (collinear).
std::vector<Vec3> square_with_extra_corners(Real side, test::Rng &rng) {
  const std::vector<Vec3> sq = square(side);
  std::vector<Vec3> out;
  for (int k = 0; k < 4; ++k) {
    out.push_back(sq[k]);
    const int extra = 1 + static_cast<int>(test::uniform(rng, 0, 3 - 1e-9));
    std::vector<Real> t;
    for (int e = 0; e < extra; ++e) t.push_back(test::uniform(rng, 0.05, 0.95));
    std::sort(t.begin(), t.end());
    for (const Real s : t) out.push_back(sq[k] + s * (sq[(k + 1) % 4] - sq[k]));
  }
  return out;
}

/// The regular octagon of area `area`, turned by `angle` in its plane.
std::vector<Vec3> octagon(Real area, Real angle) {
  const Real r = std::sqrt(area / (2 * std::sqrt(2.0))); // area = 2√2 r² (circumradius r)
  std::vector<Vec3> out;
  for (int k = 0; k < 8; ++k) out.push_back({r * std::cos(angle + k * kPi / 4), r * std::sin(angle + k * kPi / 4), 0});
  return out;
}

/// Total normal force of a pair's face–face contact at zero relative velocity.
Real patch_force(const std::vector<FeatureContact> &c, const laws::PairLaw &law, Real rho) {
  ContactHistory h;
  const PairResult r = evaluate(c, make_setup(law, rho, rho), h);
  EXPECT_EQ(r.contacts, 1); // one contact, whatever the number of corners
  EXPECT_LE(norm(r.force_a + dot(-r.force_a, c[0].normal) * c[0].normal), 1e-15 * norm(r.force_a)); // no friction
  return -dot(r.force_a, c[0].normal);
}

TEST(FaceFaceAreaRule, UniformOverlapForceIsIndependentOfTheNumberOfCorners) {
  const laws::PairLaw law = granite_law();
  const Real side = 0.02, rho = 1e-4, overlap = 1.5e-5, area = side * side;
  const Real r_c = std::sqrt(area / kPi);
  ASSERT_GT(r_c, 2 * rho); // the area, not the radius, sets R_c here
  const Real want = laws::hertz_force(law.k_hertz, r_c, overlap);
  test::Rng rng(21);
  for (int trial = 0; trial < 10; ++trial) {
    const Quat q = test::random_rotation(rng);
    const Vec3 origin = test::random_in_ball(rng, 1);
    const std::vector<Vec3> shapes[3] = {square(side), square_with_extra_corners(side, rng),
                                         octagon(area, test::uniform(rng, 0, kPi))};
    for (const std::vector<Vec3> &poly : shapes) {
      const std::vector<FeatureContact> c = patch_contacts(poly, q, origin, overlap, rng);
      EXPECT_LE(rel(patch_force(c, law, rho), want), 1e-12) << poly.size() << " corners, trial " << trial;
    }
  }
}

TEST(FaceFaceAreaRule, ForceFollowsTheAreaOfAnyConvexPolygon) {
  const laws::PairLaw law = granite_law();
  const Real rho = 5e-4, overlap = 2e-5;
  test::Rng rng(22);
  int area_bound = 0, radius_bound = 0;
  for (int trial = 0; trial < 60; ++trial) {
    // Random convex polygon: 3–20 points on an ellipse (tiny ones: R_c = 2ρ wins).
    const int n = 3 + trial % 18;
    const Real a = (trial % 4 == 0 ? 1e-4 : 1e-2) * test::uniform(rng, 0.3, 1.5), b = a * test::uniform(rng, 0.2, 1);
    std::vector<Real> angles;
    for (int k = 0; k < n; ++k) angles.push_back(test::uniform(rng, 0, 2 * kPi));
    std::vector<Vec3> poly;
    for (const Real t : angles) poly.push_back({a * std::cos(t), b * std::sin(t), 0});
    const Real area = convex_area(poly);
    if (area < 1e-3 * a * b) continue; // nearly degenerate draw
    const Real r_c = std::max(2 * rho, std::sqrt(area / kPi));
    (r_c == 2 * rho ? radius_bound : area_bound)++;
    const std::vector<FeatureContact> c =
        patch_contacts(poly, test::random_rotation(rng), test::random_in_ball(rng, 1), overlap, rng);
    EXPECT_LE(rel(patch_force(c, law, rho), laws::hertz_force(law.k_hertz, r_c, overlap)), 1e-12)
        << n << " corners, area " << area;
    FacePatch p;
    make_face_patch(c, p);
    EXPECT_EQ(p.n, n);
    EXPECT_LE(rel(p.area, area), 1e-9) << n << " corners";
  }
  EXPECT_GT(area_bound, 20);
  EXPECT_GT(radius_bound, 5);
}

TEST(FaceFaceAreaRule, WeightsArePositiveAndSumToOne) {
  test::Rng rng(23);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Vec3> poly;
    if (trial % 3 == 0) {
      poly = square_with_extra_corners(0.03, rng);
    } else {
      const int n = 3 + trial % 30;
      for (int k = 0; k < n; ++k) {
        const Real t = test::uniform(rng, 0, 2 * kPi);
        poly.push_back({0.02 * std::cos(t), 0.01 * std::sin(t), 0});
      }
    }
    const std::vector<FeatureContact> c =
        patch_contacts(poly, test::random_rotation(rng), test::random_in_ball(rng, 1), 1e-5, rng);
    FacePatch p;
    make_face_patch(c, p);
    ASSERT_EQ(p.n, static_cast<int>(poly.size()));
    Real sum = 0;
    for (int k = 0; k < p.n; ++k) {
      EXPECT_GE(p.weight[k], 0);
      sum += p.weight[k];
    }
    EXPECT_NEAR(sum, 1, 1e-14) << p.n << " corners";
    EXPECT_LE(norm(p.normal - c[0].normal), 1e-15);
    // Each corner's share is half the two fan triangles (vertex mean, corner, neighbour) at it.
    const Vec3 n = c[0].normal, e1 = normalized(cross(n, Vec3{0.3, -0.5, 0.8})), e2 = cross(n, e1);
    Vec3 mean{0, 0, 0};
    for (const FeatureContact &x : c) mean += x.point;
    mean = mean / static_cast<Real>(c.size());
    std::vector<std::pair<Real, int>> by_angle;
    for (int k = 0; k < p.n; ++k)
      by_angle.emplace_back(std::atan2(dot(c[k].point - mean, e2), dot(c[k].point - mean, e1)), k);
    std::sort(by_angle.begin(), by_angle.end());
    std::vector<Real> fan(p.n), share(p.n);
    Real area = 0;
    for (int k = 0; k < p.n; ++k) {
      const Vec3 u = c[by_angle[k].second].point - mean, v = c[by_angle[(k + 1) % p.n].second].point - mean;
      fan[k] = std::abs(dot(cross(u, v), n)) / 2;
      area += fan[k];
    }
    for (int k = 0; k < p.n; ++k) share[by_angle[k].second] = (fan[(k + p.n - 1) % p.n] + fan[k]) / (2 * area);
    for (int k = 0; k < p.n; ++k) EXPECT_NEAR(p.weight[k], share[p.index[k]], 1e-12) << "corner " << p.index[k];
    std::vector<int> seen(p.index, p.index + p.n); // every corner exactly once
    std::sort(seen.begin(), seen.end());
    for (int k = 0; k < p.n; ++k) EXPECT_EQ(seen[k], k);
  }
  // A square's four corners share it equally; so do eight corners at its corners and midpoints.
  test::Rng r2(24);
  std::vector<Vec3> eight = square(0.02);
  for (int k = 0; k < 4; ++k) eight.push_back(0.5 * (eight[k] + eight[(k + 1) % 4]));
  for (const auto &poly : {square(0.02), eight}) {
    const std::vector<FeatureContact> c = patch_contacts(poly, test::random_rotation(r2), {0.1, 0.2, 0.3}, 1e-5, r2);
    FacePatch p;
    make_face_patch(c, p);
    for (int k = 0; k < p.n; ++k) EXPECT_NEAR(p.weight[k], 1.0 / p.n, 1e-15);
  }
}

TEST(FaceFaceAreaRule, OnePatchPlusSingleContactsInOnePair) {
  const laws::PairLaw law = granite_law();
  const Real rho = 1e-4, overlap = 1e-5;
  test::Rng rng(25);
  std::vector<FeatureContact> c = patch_contacts(square(0.02), Quat::identity(), {0, 0, 0}, overlap, rng);
  FeatureContact single; // a vertex–vertex contact elsewhere on the pair
  single.type = ContactType::VertexVertex;
  single.normal = {0, 0, 1};
  single.overlap = 4e-6;
  single.point = {0.05, 0, 0};
  single.lever_a = single.point - Vec3{0, 0, -0.011};
  single.lever_b = single.point - Vec3{0, 0, 0.013};
  c.insert(c.begin() + 2, single);
  ContactHistory h;
  const PairResult r = evaluate(c, make_setup(law, rho, rho), h);
  EXPECT_EQ(r.contacts, 2);
  const Real want = laws::hertz_force(law.k_hertz, std::sqrt(0.02 * 0.02 / kPi), overlap) +
                    laws::hertz_force(law.k_hertz, rho, single.overlap); // VV of equal spheres: R_c = ρ
  EXPECT_LE(rel(-r.force_a.z, want), 1e-12);
}

} // namespace
