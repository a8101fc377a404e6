#include "polydem/domain/cell_grid.hpp"

#include <cmath>
#include <cstdint>
#include <string>

#include "polydem/core/error.hpp"

namespace polydem::domain {

namespace {
constexpr std::int64_t max_cells = std::int64_t(1) << 24; // 16.7 M cells: far beyond any sensible grid
constexpr const char *axis_name[3] = {"x", "y", "z"};
} // namespace

CellGrid CellGrid::of(const Box &box, Real min_width) {
  POLYDEM_VERIFY(std::isfinite(min_width) && min_width > 0,
                 "CellGrid: min_width = " + std::to_string(min_width) + " must be finite and > 0");
  const Vec3 len = box.length();
  CellGrid g;
  g.lo = box.lo;
  g.periodic = box.periodic;
  Real width[3];
  std::int64_t total = 1;
  for (int a = 0; a < 3; ++a) {
    const Real l = len[a];
    POLYDEM_VERIFY(std::isfinite(l) && l > 0, std::string("CellGrid: box length along ") + axis_name[a] + " = " +
                                                  std::to_string(l) + " must be finite and > 0 (hi > lo)");
    const Real cells = std::floor(l / min_width);
    POLYDEM_VERIFY(cells <= Real(max_cells), std::string("CellGrid: ") + std::to_string(cells) + " cells along " +
                                                 axis_name[a] + " (box length " + std::to_string(l) + " / min_width " +
                                                 std::to_string(min_width) + ") exceed the cap of " +
                                                 std::to_string(max_cells) + " cells");
    int n = cells < 1 ? 1 : static_cast<int>(cells);
    while (n > 1 && l / n < min_width) --n; // l / floor(l / w) can round below w by an ulp
    g.n[a] = n;
    width[a] = l / n;
    total *= n;
  }
  POLYDEM_VERIFY(total <= max_cells, "CellGrid: " + std::to_string(g.n[0]) + " x " + std::to_string(g.n[1]) + " x " +
                                         std::to_string(g.n[2]) + " = " + std::to_string(total) +
                                         " cells exceed the cap of " + std::to_string(max_cells) +
                                         "; use a larger min_width");
  g.cell = {width[0], width[1], width[2]};
  return g;
}

CellGrid CellGrid::of(const Box &box, Real halo, int reach) {
  POLYDEM_VERIFY(reach >= 1 && reach <= 4, "CellGrid: stencil reach " + std::to_string(reach) + " must be in [1, 4]");
  CellGrid g = of(box, halo / reach);
  g.reach = reach;
  return g;
}

std::array<int, 3> CellGrid::coords(int index) const {
  POLYDEM_ASSERT(index >= 0 && index < count());
  return {index % n[0], (index / n[0]) % n[1], index / (n[0] * n[1])};
}

int CellGrid::cell_of(const Vec3 &x) const {
  std::array<int, 3> c;
  for (int a = 0; a < 3; ++a) {
    POLYDEM_VERIFY(std::isfinite(x[a]), std::string("CellGrid::cell_of: position ") + axis_name[a] + " = " +
                                            std::to_string(x[a]) + " is not finite");
    const Real t = std::floor((x[a] - lo[a]) / cell[a]); // clamp as a Real: no int overflow far outside
    c[a] = t < 0 ? 0 : (t > n[a] - 1 ? n[a] - 1 : static_cast<int>(t));
  }
  return index(c);
}

} // namespace polydem::domain
