#include "polydem/neighbor/verlet_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "polydem/core/error.hpp"

namespace polydem::neighbor {

Real skin_from_velocity(Real safety, Real v_max, Real dt, int steps_between_builds) {
  POLYDEM_VERIFY(safety >= 1 && v_max >= 0 && dt > 0 && steps_between_builds >= 1,
                 fmt::format("skin_from_velocity: expected safety >= 1, v_max >= 0, dt > 0, steps >= 1; got "
                             "{}, {}, {}, {}",
                             safety, v_max, dt, steps_between_builds));
  return safety * v_max * dt * steps_between_builds;
}

namespace {

/// Particles binned into cells (CSR: cell_start, ids), cells of size `cell` over [lo, lo + n·cell).
struct CellGrid {
  Vec3 lo{0, 0, 0};
  Real cell = 1;
  std::array<int, 3> n{1, 1, 1};
  std::vector<int> cell_start, ids;

  int coord(Real v, Real l, int axis) const { return std::clamp(static_cast<int>((v - l) / cell), 0, n[axis] - 1); }
  int index(const Vec3 &p) const {
    return (coord(p.z, lo.z, 2) * n[1] + coord(p.y, lo.y, 1)) * n[0] + coord(p.x, lo.x, 0);
  }
};

CellGrid bin(std::span<const Vec3> x, Real cell) {
  CellGrid g;
  g.cell = cell;
  Vec3 hi = x[0];
  g.lo = x[0];
  for (const Vec3 &p : x) {
    g.lo = {std::min(g.lo.x, p.x), std::min(g.lo.y, p.y), std::min(g.lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const Vec3 extent = hi - g.lo;
  for (int a = 0; a < 3; ++a) g.n[a] = std::max(1, std::min(1024, static_cast<int>(extent[a] / cell) + 1));
  std::vector<int> cell_of(x.size());
  g.cell_start.assign(static_cast<size_t>(g.n[0]) * g.n[1] * g.n[2] + 1, 0);
  for (size_t i = 0; i < x.size(); ++i) ++g.cell_start[(cell_of[i] = g.index(x[i])) + 1];
  for (size_t c = 1; c < g.cell_start.size(); ++c) g.cell_start[c] += g.cell_start[c - 1];
  g.ids.resize(x.size());
  std::vector<int> fill(g.cell_start.begin(), g.cell_start.end() - 1);
  for (size_t i = 0; i < x.size(); ++i) g.ids[fill[cell_of[i]]++] = static_cast<int>(i);
  return g;
}

} // namespace

void VerletList::build(std::span<const Vec3> x, std::span<const Real> bound_radius, Real skin) {
  POLYDEM_VERIFY(x.size() == bound_radius.size(), "VerletList::build: positions and radii differ in length");
  POLYDEM_VERIFY(skin >= 0 && std::isfinite(skin), fmt::format("Verlet skin must be finite and >= 0, got {}", skin));
  pairs_.clear();
  skin_ = skin;
  x_at_build_.assign(x.begin(), x.end());
  ++builds_;
  if (x.empty()) return;
  Real r_max = 0;
  for (const Real r : bound_radius) r_max = std::max(r_max, r);
  const CellGrid g = bin(x, std::max(2 * r_max + skin, Real(1e-300)));
  for (int cz = 0; cz < g.n[2]; ++cz)
    for (int cy = 0; cy < g.n[1]; ++cy)
      for (int cx = 0; cx < g.n[0]; ++cx) {
        const int c = (cz * g.n[1] + cy) * g.n[0] + cx;
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int nx = cx + dx, ny = cy + dy, nz = cz + dz;
              if (nx < 0 || ny < 0 || nz < 0 || nx >= g.n[0] || ny >= g.n[1] || nz >= g.n[2]) continue;
              const int d = (nz * g.n[1] + ny) * g.n[0] + nx;
              if (d < c) continue; // each cell pair once
              for (int a = g.cell_start[c]; a < g.cell_start[c + 1]; ++a)
                for (int b = (d == c ? a + 1 : g.cell_start[d]); b < g.cell_start[d + 1]; ++b) {
                  const int i = g.ids[a], j = g.ids[b];
                  const Real reach = bound_radius[i] + bound_radius[j] + skin;
                  if (norm2(x[i] - x[j]) < reach * reach) pairs_.emplace_back(std::min(i, j), std::max(i, j));
                }
            }
      }
  std::sort(pairs_.begin(), pairs_.end());
}

bool VerletList::needs_rebuild(std::span<const Vec3> x) const {
  if (builds_ == 0 || x.size() != x_at_build_.size()) return true;
  const Real limit2 = 0.25 * skin_ * skin_;
  for (size_t i = 0; i < x.size(); ++i)
    if (norm2(x[i] - x_at_build_[i]) > limit2) return true;
  return false;
}

} // namespace polydem::neighbor
