#include "polydem/domain/halo.hpp"

#include <algorithm>
#include <string>

#include "polydem/core/error.hpp"

namespace polydem::domain {

namespace {
/// floor(a / n) for n > 0.
int floor_div(int a, int n) { return a >= 0 ? a / n : -((-a + n - 1) / n); }
} // namespace

void halo_targets(const CellGrid &grid, std::span<const int> owner, int cell, int me, std::vector<Target> &out) {
  POLYDEM_VERIFY(owner.size() == static_cast<std::size_t>(grid.count()),
                 "halo_targets: owner has " + std::to_string(owner.size()) + " entries, expected one per cell (" +
                     std::to_string(grid.count()) + ")");
  POLYDEM_VERIFY(cell >= 0 && cell < grid.count(), "halo_targets: cell " + std::to_string(cell) + " is outside [0, " +
                                                       std::to_string(grid.count()) + ")");
  out.clear();
  const std::array<int, 3> c = grid.coords(cell);
  // Per axis the (wrapped cell coordinate, image) of offsets −reach … +reach; m[a] of them are valid.
  constexpr int kMax = 9;
  POLYDEM_VERIFY(grid.reach >= 1 && 2 * grid.reach + 1 <= kMax,
                 "halo_targets: stencil reach " + std::to_string(grid.reach) + " must be in [1, 4]");
  int w[3][kMax];
  std::int8_t k[3][kMax];
  int m[3];
  for (int a = 0; a < 3; ++a) {
    m[a] = 0;
    for (int o = -grid.reach; o <= grid.reach; ++o) {
      const int u = c[a] + o;
      const int q = floor_div(u, grid.n[a]);
      if (q != 0 && !grid.periodic[a]) continue; // off an open axis: no neighbour there
      w[a][m[a]] = u - q * grid.n[a];
      k[a][m[a]] = static_cast<std::int8_t>(-q);
      ++m[a];
    }
  }
  for (int iz = 0; iz < m[2]; ++iz)
    for (int iy = 0; iy < m[1]; ++iy)
      for (int ix = 0; ix < m[0]; ++ix) {
        const Target t{owner[grid.index({w[0][ix], w[1][iy], w[2][iz]})], Image{k[0][ix], k[1][iy], k[2][iz]}};
        if (t.rank == me && t.k == Image{0, 0, 0}) continue;
        // Few distinct targets, many repeats (a row of cells across a boundary): keep them unique
        // as they come rather than sort the 125 of a stencil.
        if (std::find(out.begin(), out.end(), t) == out.end()) out.push_back(t);
      }
  std::sort(out.begin(), out.end());
}

} // namespace polydem::domain
