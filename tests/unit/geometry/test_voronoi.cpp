// Unit tests: erosion of convex cores, random Voronoi shapes, Zingg shape statistics.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "polydem/core/error.hpp"
#include "polydem/geometry/factories.hpp"
#include "polydem/geometry/hull.hpp"
#include "polydem/geometry/mass_properties.hpp"
#include "polydem/geometry/voronoi.hpp"
#include "random_pose.hpp"

namespace polydem::geometry {
namespace {

struct Plane {
  Vec3 n;
  Real h;
};

/// Support planes of the core's faces (n·x ≤ max over vertices of n·v).
std::vector<Plane> planes_of(const ConvexCore &core) {
  std::vector<Plane> planes;
  for (const Vec3 &n : core.face_normals) {
    Real h = -1e300;
    for (const Vec3 &v : core.vertices) h = std::max(h, dot(n, v));
    planes.push_back({n, h});
  }
  return planes;
}

Vec3 bbox_lo(const ConvexCore &c) {
  Vec3 lo = c.vertices.front();
  for (const Vec3 &v : c.vertices) lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
  return lo;
}
Vec3 bbox_hi(const ConvexCore &c) {
  Vec3 hi = c.vertices.front();
  for (const Vec3 &v : c.vertices) hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  return hi;
}

std::string error_of(auto &&f) {
  try {
    f();
  } catch (const Error &e) {
    return e.what();
  }
  return "";
}

TEST(ErodeTest, BoxShrinksByTwoRPerDimensionAndKeepsEnvelope) {
  const Real a = 2, b = 3, c = 5, r = 0.25;
  const ConvexCore box = box_core(a, b, c);
  const ConvexCore e = erode(box, r);
  EXPECT_EQ(check_core(e), "");
  ASSERT_EQ(e.num_vertices(), 8);
  EXPECT_EQ(e.num_faces(), 6);
  for (const Vec3 &v : e.vertices) {
    EXPECT_NEAR(std::abs(v.x), a / 2 - r, 1e-13);
    EXPECT_NEAR(std::abs(v.y), b / 2 - r, 1e-13);
    EXPECT_NEAR(std::abs(v.z), c / 2 - r, 1e-13);
  }
  // The dilated eroded box: rounded edges, so less volume, but the same bounding box.
  EXPECT_LE(dilated_mass_properties(e, r).volume, a * b * c);
  const Vec3 lo = bbox_lo(e), hi = bbox_hi(e);
  EXPECT_NEAR(lo.x - r, -a / 2, 1e-13);
  EXPECT_NEAR(lo.y - r, -b / 2, 1e-13);
  EXPECT_NEAR(lo.z - r, -c / 2, 1e-13);
  EXPECT_NEAR(hi.x + r, a / 2, 1e-13);
  EXPECT_NEAR(hi.y + r, b / 2, 1e-13);
  EXPECT_NEAR(hi.z + r, c / 2, 1e-13);
}

TEST(ErodeTest, ZeroRadiusGivesTheSameCore) {
  const ConvexCore box = box_core(1, 2, 3);
  const ConvexCore e = erode(box, 0);
  EXPECT_EQ(e.vertices, box.vertices);
  EXPECT_EQ(e.num_faces(), box.num_faces());
}

TEST(ErodeTest, RegularPolyhedraShrinkAboutTheirCentre) {
  // Degree-3, 4 and 5 vertices: the eroded solid is the original scaled by (ρ − r)/ρ, ρ the inradius.
  for (const ConvexCore &core : {tetrahedron_core(2), octahedron_core(2), icosahedron_core(2)}) {
    Real rho = 1e300;
    for (const Plane &p : planes_of(core)) rho = std::min(rho, p.h);
    const Real r = 0.3 * rho, s = (rho - r) / rho;
    const ConvexCore e = erode(core, r);
    EXPECT_EQ(check_core(e), "");
    ASSERT_EQ(e.num_vertices(), core.num_vertices());
    EXPECT_EQ(e.num_faces(), core.num_faces());
    for (const Vec3 &v : e.vertices) {
      Real best = 1e300;
      for (const Vec3 &w : core.vertices) best = std::min(best, norm(v - s * w));
      EXPECT_LT(best, 1e-12);
    }
  }
}

TEST(ErodeTest, RandomHullStaysInsideTheMovedPlanes) {
  test::Rng rng(12345);
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<Vec3> pts;
    for (int i = 0; i < 40; ++i) pts.push_back(test::random_in_ball(rng, 1.0));
    const ConvexCore core = convex_hull(pts);
    const Real r = 0.15, tol = 1e-10;
    const ConvexCore e = erode(core, r);
    ASSERT_EQ(check_core(e), "") << "trial " << trial;
    const std::vector<Plane> planes = planes_of(core);
    for (const Vec3 &v : e.vertices) {
      int tight = 0;
      for (const Plane &p : planes) {
        const Real gap = p.h - r - dot(p.n, v); // >= 0: v inside the moved plane
        EXPECT_GE(gap, -tol);
        tight += gap <= tol;
      }
      EXPECT_GE(tight, 3) << "an eroded vertex lies on at least three moved planes (no over-erosion)";
      // Points of the dilated surface: v + r u for the eroded face normals and random directions u.
      std::vector<Vec3> dirs = e.face_normals;
      for (int k = 0; k < 8; ++k) dirs.push_back(test::random_unit(rng));
      for (const Vec3 &u : dirs)
        for (const Plane &p : planes) EXPECT_LE(dot(p.n, v + r * u), p.h + tol);
    }
    EXPECT_LT(dilated_mass_properties(e, r).volume, dilated_mass_properties(core, 0).volume);
  }
}

TEST(ErodeTest, BeyondInradiusThrowsNamingTheLimit) {
  const ConvexCore box = box_core(2, 4, 6); // inradius 1
  EXPECT_NO_THROW(erode(box, 0.99));
  const std::string msg = error_of([&] { erode(box, 1.5); });
  EXPECT_NE(msg.find("r = 1.5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("inradius"), std::string::npos) << msg;
  EXPECT_NE(msg.find("about 1"), std::string::npos) << msg;
  EXPECT_THROW(erode(box, 1.0), Error); // a segment is left: not a solid core
  EXPECT_THROW(erode(box, -0.1), Error);
  EXPECT_THROW(erode(segment_core(1), 0.1), Error);
}

TEST(VoronoiTest, ShapesAreValidUnitCells) {
  VoronoiOptions opt;
  opt.seed = 7;
  opt.count = 20;
  opt.radius_fraction = 0.05;
  const std::vector<ShapeTemplate> shapes = voronoi_shapes(opt);
  ASSERT_EQ(shapes.size(), 20u);
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const ShapeTemplate &t = shapes[k];
    EXPECT_EQ(t.name, "voronoi-7-" + std::to_string(k));
    EXPECT_EQ(check_core(t.core), "") << t.name;
    EXPECT_EQ(t.radius, 0.05);
    // The dilated eroded particle lies inside the cell of volume π/6 and loses only its edges.
    EXPECT_LE(t.mass.volume, std::numbers::pi / 6 * (1 + 1e-12)) << t.name;
    EXPECT_GT(t.mass.volume, 0.9 * std::numbers::pi / 6) << t.name;
  }
}

TEST(VoronoiTest, UnerodedCellsHaveUnitEquivalentDiameter) {
  VoronoiOptions opt;
  opt.count = 10;
  opt.radius_fraction = 0;
  for (const ShapeTemplate &t : voronoi_shapes(opt)) {
    EXPECT_EQ(t.radius, 0);
    EXPECT_NEAR(std::cbrt(6 * t.mass.volume / std::numbers::pi), 1.0, 1e-12) << t.name;
  }
}

bool same_bits(const ShapeTemplate &a, const ShapeTemplate &b) {
  const auto &va = a.core.vertices, &vb = b.core.vertices;
  return a.core.face_vertices == b.core.face_vertices && va.size() == vb.size() &&
         std::memcmp(va.data(), vb.data(), va.size() * sizeof(Vec3)) == 0 &&
         std::memcmp(&a.mass, &b.mass, sizeof(MassProperties)) == 0 && a.radius == b.radius;
}

TEST(VoronoiTest, ReproducibleFromTheSeed) {
  VoronoiOptions opt;
  opt.seed = 42;
  opt.count = 12;
  const auto a = voronoi_shapes(opt), b = voronoi_shapes(opt);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_TRUE(same_bits(a[k], b[k])) << k;
  opt.count = 5; // a shorter request gives the same first shapes
  const auto prefix = voronoi_shapes(opt);
  for (std::size_t k = 0; k < prefix.size(); ++k) EXPECT_TRUE(same_bits(prefix[k], a[k])) << k;
  opt.seed = 43;
  const auto c = voronoi_shapes(opt);
  for (std::size_t k = 0; k < c.size(); ++k) EXPECT_FALSE(same_bits(c[k], a[k])) << k;
}

TEST(VoronoiTest, ShapeStatisticsArePlausibleForBallast) {
  VoronoiOptions opt;
  opt.seed = 3;
  opt.count = 100;
  opt.radius_fraction = 0.05;
  Real nv = 0, nf = 0, el = 0, fl = 0;
  for (const ShapeTemplate &t : voronoi_shapes(opt)) {
    const ShapeStats s = shape_stats(t);
    EXPECT_GE(s.length_l, s.length_i);
    EXPECT_GE(s.length_i, s.length_s);
    EXPECT_EQ(s.vertices - s.edges + s.faces, 2);
    nv += s.vertices;
    nf += s.faces;
    el += s.elongation;
    fl += s.flatness;
  }
  nv /= opt.count;
  nf /= opt.count;
  el /= opt.count;
  fl /= opt.count;
  // Poisson-Voronoi cells average 27.1 vertices and 15.5 faces; erosion drops the smallest faces.
  EXPECT_GT(nv, 15);
  EXPECT_LT(nv, 30);
  EXPECT_GT(nf, 9);
  EXPECT_LT(nf, 16);
  EXPECT_GT(el, 0.6);
  EXPECT_LT(el, 0.95);
  EXPECT_GT(fl, 0.6);
  EXPECT_LT(fl, 0.95);
  std::printf("100 Voronoi shapes, radius_fraction 0.05: mean vertices %.2f faces %.2f elongation %.3f flatness "
              "%.3f\n",
              nv, nf, el, fl);
}

Real mean_of(const std::vector<ShapeTemplate> &shapes, Real ShapeStats::*field) {
  Real sum = 0;
  for (const ShapeTemplate &t : shapes) sum += shape_stats(t).*field;
  return sum / static_cast<Real>(shapes.size());
}

// A stretch is an affine map of each cell: [1, 1, 1] leaves every shape bit for bit; [2, 1, 0.5]
// gives the same cells (as many vertices and faces: an affine image of a convex polytope) longer
// and flatter (Zingg I/L and S/I fall), still of unit equivalent diameter.
TEST(VoronoiTest, StretchMakesLongerFlatterCells) {
  VoronoiOptions opt;
  opt.seed = 5;
  opt.count = 40;
  const std::vector<ShapeTemplate> plain = voronoi_shapes(opt);
  opt.stretch = {1, 1, 1};
  const std::vector<ShapeTemplate> same = voronoi_shapes(opt);
  for (std::size_t k = 0; k < plain.size(); ++k) EXPECT_TRUE(same_bits(plain[k], same[k])) << k;
  opt.radius_fraction = 0;
  const std::vector<ShapeTemplate> cells = voronoi_shapes(opt);
  opt.stretch = {2, 1, 0.5};
  const std::vector<ShapeTemplate> long_flat = voronoi_shapes(opt);
  ASSERT_EQ(long_flat.size(), cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k) {
    EXPECT_EQ(check_core(long_flat[k].core), "") << k;
    EXPECT_EQ(long_flat[k].core.vertices.size(), cells[k].core.vertices.size()) << k;
    EXPECT_EQ(long_flat[k].core.num_faces(), cells[k].core.num_faces()) << k;
    EXPECT_NEAR(std::cbrt(6 * long_flat[k].mass.volume / std::numbers::pi), 1.0, 1e-12) << k;
  }
  const Real el = mean_of(long_flat, &ShapeStats::elongation), el0 = mean_of(cells, &ShapeStats::elongation);
  const Real fl = mean_of(long_flat, &ShapeStats::flatness), fl0 = mean_of(cells, &ShapeStats::flatness);
  EXPECT_LT(el, el0 - 0.15);
  EXPECT_LT(fl, fl0 - 0.15);
  std::printf("stretch [2, 1, 0.5]: mean elongation %.3f (cells %.3f), flatness %.3f (cells %.3f)\n", el, el0, fl, fl0);
}

TEST(VoronoiTest, RejectsOutOfRangeOptions) {
  VoronoiOptions opt;
  opt.count = 0;
  EXPECT_NE(error_of([&] { voronoi_shapes(opt); }).find("count"), std::string::npos);
  opt.count = 1;
  for (const Real bad : {-0.01, 0.25, 0.5, std::nan("")}) {
    opt.radius_fraction = bad;
    const std::string msg = error_of([&] { voronoi_shapes(opt); });
    EXPECT_NE(msg.find("radius_fraction"), std::string::npos) << bad;
    EXPECT_NE(msg.find("0 <= radius_fraction < 0.25"), std::string::npos) << msg;
  }
  opt.radius_fraction = 0.05;
  for (const Vec3 &bad : {Vec3{0, 1, 1}, Vec3{1, -1, 1}, Vec3{4.5, 1, 1}, Vec3{1, 1, std::nan("")}}) {
    opt.stretch = bad;
    const std::string msg = error_of([&] { voronoi_shapes(opt); });
    EXPECT_NE(msg.find("stretch"), std::string::npos) << msg;
    EXPECT_NE(msg.find("at most 4 times the smallest"), std::string::npos) << msg;
  }
}

TEST(ShapeStatsTest, BoxGivesSortedDilatedSizes) {
  const Real r = 0.1;
  const ShapeTemplate t = make_template("box", box_core(1, 3, 2), r);
  const ShapeStats s = shape_stats(t);
  EXPECT_EQ(s.vertices, 8);
  EXPECT_EQ(s.edges, 12);
  EXPECT_EQ(s.faces, 6);
  EXPECT_NEAR(s.length_l, 3 + 2 * r, 1e-9);
  EXPECT_NEAR(s.length_i, 2 + 2 * r, 1e-9);
  EXPECT_NEAR(s.length_s, 1 + 2 * r, 1e-9);
  EXPECT_NEAR(s.elongation, 2.2 / 3.2, 1e-9);
  EXPECT_NEAR(s.flatness, 1.2 / 2.2, 1e-9);
}

} // namespace
} // namespace polydem::geometry
