#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "polydem/core/error.hpp"
#include "polydem/domain/halo.hpp"

namespace polydem::domain {
namespace {

/// The definition, by brute force: (owner[c'], k) for every cell c' and image k (periodic axes
/// only) such that cell `cell` shifted by k·n lies in the (2·reach + 1)³ stencil of c'; less (me, 0).
std::set<Target> brute_force(const CellGrid &g, const std::vector<int> &owner, int cell, int me) {
  std::set<Target> out;
  const auto c = g.coords(cell);
  for (int j = 0; j < g.count(); ++j) {
    const auto d = g.coords(j);
    const int r = g.reach;
    for (int kx = -r; kx <= r; ++kx)
      for (int ky = -r; ky <= r; ++ky)
        for (int kz = -r; kz <= r; ++kz) {
          const std::array<int, 3> k{kx, ky, kz};
          bool near = true;
          for (int a = 0; a < 3; ++a) {
            if (k[a] != 0 && !g.periodic[a]) near = false;
            if (std::abs(c[a] + k[a] * g.n[a] - d[a]) > r) near = false;
          }
          const Target t{owner[j], Image{std::int8_t(kx), std::int8_t(ky), std::int8_t(kz)}};
          if (near && !(t.rank == me && t.k == Image{0, 0, 0})) out.insert(t);
        }
  }
  return out;
}

CellGrid random_grid(std::mt19937 &rng) {
  std::uniform_int_distribution<int> n(1, 5), coin(0, 1), reach(1, 3);
  const Box box{
      {-1, 0, 2}, {Real(n(rng)) - 1, Real(n(rng)), Real(n(rng)) + 2}, {coin(rng) == 1, coin(rng) == 1, coin(rng) == 1}};
  const int r = reach(rng);
  return CellGrid::of(box, Real(r), r); // unit cells, stencil reach r
}

std::vector<int> random_owners(std::mt19937 &rng, int cells) {
  const int ranks = std::uniform_int_distribution<int>(1, 4)(rng);
  std::uniform_int_distribution<int> r(0, ranks - 1);
  std::vector<int> owner(cells);
  for (auto &o : owner) o = r(rng);
  return owner;
}

TEST(HaloTest, MatchesBruteForceOnRandomGrids) {
  std::mt19937 rng(42);
  std::vector<Target> out;
  for (int trial = 0; trial < 400; ++trial) {
    const CellGrid g = random_grid(rng);
    const std::vector<int> owner = random_owners(rng, g.count());
    for (int s = 0; s < 6; ++s) {
      const int cell = std::uniform_int_distribution<int>(0, g.count() - 1)(rng);
      halo_targets(g, owner, cell, owner[cell], out);
      ASSERT_TRUE(std::is_sorted(out.begin(), out.end()));
      ASSERT_TRUE(std::adjacent_find(out.begin(), out.end()) == out.end()) << "duplicates";
      const std::set<Target> ref = brute_force(g, owner, cell, owner[cell]);
      ASSERT_EQ(std::set<Target>(out.begin(), out.end()), ref)
          << "trial " << trial << " n = " << g.n[0] << "," << g.n[1] << "," << g.n[2] << " periodic " << g.periodic[0]
          << g.periodic[1] << g.periodic[2] << " cell " << cell;
    }
  }
}

TEST(HaloTest, SingleRankFullyPeriodicOneCellHasAllTwentySixImages) {
  const CellGrid g = CellGrid::of({{0, 0, 0}, {1, 1, 1}, {true, true, true}}, 1.0);
  std::vector<Target> out{{7, {0, 0, 0}}}; // replaced, not appended to
  halo_targets(g, std::vector<int>{0}, 0, 0, out);
  ASSERT_EQ(out.size(), 26u);
  for (const Target &t : out) EXPECT_EQ(t.rank, 0);
  EXPECT_EQ(out.front().k, (Image{-1, -1, -1}));
  EXPECT_EQ(out.back().k, (Image{1, 1, 1}));
}

TEST(HaloTest, OpenBoxInteriorCellOnOneRankHasNoTargets) {
  const CellGrid g = CellGrid::of({{0, 0, 0}, {3, 3, 3}, {false, false, false}}, 1.0);
  std::vector<Target> out;
  halo_targets(g, std::vector<int>(27, 0), 13, 0, out);
  EXPECT_TRUE(out.empty());
}

TEST(HaloTest, BadInputThrows) {
  const CellGrid g = CellGrid::of({{0, 0, 0}, {2, 2, 2}, {false, false, false}}, 1.0);
  std::vector<Target> out;
  EXPECT_THROW(halo_targets(g, std::vector<int>(7, 0), 0, 0, out), Error);
  EXPECT_THROW(halo_targets(g, std::vector<int>(8, 0), 8, 0, out), Error);
  EXPECT_THROW(halo_targets(g, std::vector<int>(8, 0), -1, 0, out), Error);
}

/// Every pair of points closer than h (over periodic images) is seen: the second point's copy at
/// the right image is sent to the first point's owner, or the two are on one rank at image 0.
TEST(HaloTest, EveryPairWithinHaloWidthIsCovered) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<Real> u(0, 1);
  std::uniform_int_distribution<int> coin(0, 1);
  std::vector<Target> out;
  int pairs = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const Real h = 0.3 + u(rng);
    const Vec3 lo{u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5};
    const Vec3 len{h * (1 + 4 * u(rng)), h * (1 + 4 * u(rng)), h * (1 + 4 * u(rng))};
    const Box box{lo, lo + len, {coin(rng) == 1, coin(rng) == 1, coin(rng) == 1}};
    const CellGrid g = CellGrid::of(box, h);
    const std::vector<int> owner = random_owners(rng, g.count());
    std::vector<Vec3> x(40);
    for (auto &p : x) p = {lo.x + u(rng) * len.x, lo.y + u(rng) * len.y, lo.z + u(rng) * len.z};
    for (const Vec3 &xj : x) {
      const int cj = g.cell_of(xj);
      halo_targets(g, owner, cj, owner[cj], out);
      for (const Vec3 &xi : x) {
        const int ci = g.cell_of(xi);
        for (int kx = -1; kx <= 1; ++kx)
          for (int ky = -1; ky <= 1; ++ky)
            for (int kz = -1; kz <= 1; ++kz) {
              const Image k{std::int8_t(kx), std::int8_t(ky), std::int8_t(kz)};
              if ((kx != 0 && !box.periodic[0]) || (ky != 0 && !box.periodic[1]) || (kz != 0 && !box.periodic[2]))
                continue;
              if (norm(xj + box.shift(k) - xi) > h) continue;
              ++pairs;
              const Target want{owner[ci], k};
              const bool local = want.rank == owner[cj] && k == Image{0, 0, 0};
              EXPECT_TRUE(local || std::binary_search(out.begin(), out.end(), want))
                  << "trial " << trial << " cells " << ci << " <- " << cj << " image " << kx << ky << kz;
            }
      }
    }
  }
  EXPECT_GT(pairs, 1000); // the test sees many pairs, periodic ones included
}

} // namespace
} // namespace polydem::domain
