// Random Voronoi shapes: cells of a Poisson point process in the unit box (voro++), in batches.
//
// Batch b holds kSeedsPerBatch points; point i of batch b is Philox4x64 of the counter (b, i) under
// the key (seed, kPurposeSeeds), so every shape depends only on (seed, its place in the sequence):
// the first n shapes of a request for m > n are the same n shapes.
// A cell is kept only when it is genuine: its Voronoi flower (the union of the balls centred on its
// vertices through its seed) lies inside the box. No point outside the box could then change the
// cell, so it is an exact cell of the unbounded process; in particular it touches no wall.
// Kept cells are visited in seed index order, stretched along x, y, z by opt.stretch (an affine
// image of a convex cell is convex; its volume is V·s_x·s_y·s_z), scaled to unit equivalent diameter
// (6V/π)^(1/3) = 1, eroded by r = radius_fraction and turned into templates; a cell too thin to
// erode is skipped.

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Random123/philox.h>
#include <Random123/uniform.hpp>
#include <fmt/format.h>
#include <voro++.hh>

#include "polydem/core/error.hpp"
#include "polydem/geometry/hull.hpp"
#include "polydem/geometry/voronoi.hpp"

namespace polydem::geometry {
namespace {

constexpr std::uint64_t kPurposeSeeds = 0x766f726f6e6f6931; ///< "voronoi1": Voronoi seed points
constexpr int kSeedsPerBatch = 4096;
constexpr int kBlocksPerSide = 9; ///< voro++ grid: about 5-6 points per block
constexpr Real kMaxRadiusFraction = 0.25;

void validate(const VoronoiOptions &opt) {
  POLYDEM_VERIFY(opt.count >= 1,
                 fmt::format("voronoi: count = {} is out of range; expected an integer >= 1", opt.count));
  POLYDEM_VERIFY(std::isfinite(opt.radius_fraction) && opt.radius_fraction >= 0 &&
                     opt.radius_fraction < kMaxRadiusFraction,
                 fmt::format("voronoi: radius_fraction = {} is out of range; expected 0 <= radius_fraction < {}",
                             opt.radius_fraction, kMaxRadiusFraction));
  const Vec3 &s = opt.stretch;
  const Real lo = std::min({s.x, s.y, s.z}), hi = std::max({s.x, s.y, s.z});
  POLYDEM_VERIFY(std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.z) && lo > 0 &&
                     hi <= kMaxStretchRatio * lo,
                 fmt::format("voronoi: stretch = [{}, {}, {}] is out of range; expected three factors > 0, the largest "
                             "at most {} times the smallest",
                             s.x, s.y, s.z, kMaxStretchRatio));
}

Vec3 seed_point(std::uint64_t seed, std::uint64_t batch, std::uint64_t index) {
  r123::Philox4x64 rng;
  const r123::Philox4x64::ctr_type ctr = {{batch, index, 0, 0}};
  const r123::Philox4x64::key_type key = {{seed, kPurposeSeeds}};
  const auto u = rng(ctr, key);
  return {r123::u01fixedpt<Real>(u[0]), r123::u01fixedpt<Real>(u[1]), r123::u01fixedpt<Real>(u[2])};
}

/// True when the flower of the cell of s (vertex offsets rel from s, flattened xyz) lies in [0,1]³.
bool genuine(const Vec3 &s, const std::vector<double> &rel) {
  for (std::size_t k = 0; k + 2 < rel.size(); k += 3) {
    const Vec3 d{rel[k], rel[k + 1], rel[k + 2]};
    const Real rho = norm(d);
    for (int i = 0; i < 3; ++i) {
      const Real c = s[i] + d[i];
      if (c - rho <= 0 || c + rho >= 1) return false;
    }
  }
  return true;
}

/// The cell (vertex offsets from its seed, of volume `volume`) stretched and scaled to unit
/// equivalent diameter.
ConvexCore unit_cell(const std::vector<double> &rel, Real volume, const Vec3 &stretch) {
  const Real scale = std::cbrt(std::numbers::pi / (6 * volume * (stretch.x * stretch.y * stretch.z)));
  std::vector<Vec3> pts;
  pts.reserve(rel.size() / 3);
  for (std::size_t k = 0; k + 2 < rel.size(); k += 3)
    pts.push_back(scale * Vec3{stretch.x * rel[k], stretch.y * rel[k + 1], stretch.z * rel[k + 2]});
  return convex_hull(pts);
}

/// Appends the shapes of batch `batch` to `out` until it holds opt.count; returns how many it added.
int add_batch(const VoronoiOptions &opt, std::uint64_t batch, std::vector<ShapeTemplate> &out) {
  voro::container con(0, 1, 0, 1, 0, 1, kBlocksPerSide, kBlocksPerSide, kBlocksPerSide, false, false, false, 8);
  voro::particle_order order;
  std::vector<Vec3> seeds(kSeedsPerBatch);
  for (int i = 0; i < kSeedsPerBatch; ++i) {
    seeds[i] = seed_point(opt.seed, batch, static_cast<std::uint64_t>(i));
    con.put(order, i, seeds[i].x, seeds[i].y, seeds[i].z);
  }
  const std::size_t before = out.size();
  const Real r = opt.radius_fraction; // the cells have unit equivalent diameter
  voro::c_loop_order loop(con, order);
  voro::voronoicell cell;
  std::vector<double> rel;
  if (!loop.start()) return 0;
  do {
    if (!con.compute_cell(cell, loop)) continue;
    const Vec3 &s = seeds[loop.pid()];
    cell.vertices(rel);
    if (!genuine(s, rel)) continue;
    ConvexCore core = unit_cell(rel, cell.volume(), opt.stretch);
    try {
      core = erode(core, r);
    } catch (const Error &) {
      continue; // thinner than 2r: no solid core remains
    }
    out.push_back(make_template(fmt::format("voronoi-{}-{}", opt.seed, out.size()), std::move(core), r));
  } while (out.size() < static_cast<std::size_t>(opt.count) && loop.inc());
  return static_cast<int>(out.size() - before);
}

} // namespace

std::vector<ShapeTemplate> voronoi_shapes(const VoronoiOptions &opt) {
  validate(opt);
  std::vector<ShapeTemplate> out;
  out.reserve(opt.count);
  for (std::uint64_t batch = 0; out.size() < static_cast<std::size_t>(opt.count); ++batch) {
    const int added = add_batch(opt, batch, out);
    POLYDEM_VERIFY(added > 0, fmt::format("voronoi: batch {} gave no erodable cell at radius_fraction = {}; expected "
                                          "a smaller radius_fraction",
                                          batch, opt.radius_fraction));
  }
  return out;
}

} // namespace polydem::geometry
