#include "polydem/neighbor/verlet_list.hpp"

#include <algorithm>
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

constexpr int kMaxCellsPerAxis = 1024;

/// Particles binned into cells (CSR: cell_start, ids); per axis origin, cell size and count.
struct CellGrid {
  std::array<Real, 3> lo{0, 0, 0}, cell{1, 1, 1}, length{0, 0, 0};
  std::array<int, 3> n{1, 1, 1};
  std::array<bool, 3> periodic{false, false, false};
  std::vector<int> cell_start, ids;

  int coord(const Vec3 &p, int a) const { return std::clamp(static_cast<int>((p[a] - lo[a]) / cell[a]), 0, n[a] - 1); }
  int index(int cx, int cy, int cz) const { return (cz * n[1] + cy) * n[0] + cx; }
};

/// Axis a of the grid: periodic axes span the box, open ones the particles' extent.
void set_axis(CellGrid &g, int a, std::span<const Vec3> x, Real cell, const Box *box) {
  if (box && box->periodic[a]) {
    const Real length = box->hi[a] - box->lo[a];
    g.n[a] = std::min(kMaxCellsPerAxis, static_cast<int>(length / cell));
    POLYDEM_VERIFY(g.n[a] >= 3, fmt::format("periodic box axis {} is {} long; it must be at least 3 × (2 R_max + "
                                            "skin) = {}",
                                            "xyz"[a], length, 3 * cell));
    g.lo[a] = box->lo[a];
    g.cell[a] = length / g.n[a];
    g.length[a] = length;
    g.periodic[a] = true;
    for (const Vec3 &p : x)
      POLYDEM_VERIFY(p[a] >= box->lo[a] && p[a] < box->hi[a],
                     fmt::format("a particle at {} = {} lies outside the periodic box [{}, {})", "xyz"[a], p[a],
                                 box -> lo[a], box -> hi[a]));
    return;
  }
  Real lo = x[0][a], hi = x[0][a];
  for (const Vec3 &p : x) lo = std::min(lo, p[a]), hi = std::max(hi, p[a]);
  g.lo[a] = lo;
  g.cell[a] = std::max(cell, (hi - lo) / kMaxCellsPerAxis);
  g.n[a] = std::max(1, static_cast<int>((hi - lo) / g.cell[a]) + 1);
}

CellGrid bin(std::span<const Vec3> x, Real cell, const Box *box) {
  CellGrid g;
  for (int a = 0; a < 3; ++a) set_axis(g, a, x, cell, box);
  std::vector<int> cell_of(x.size());
  g.cell_start.assign(static_cast<size_t>(g.n[0]) * g.n[1] * g.n[2] + 1, 0);
  for (size_t i = 0; i < x.size(); ++i)
    ++g.cell_start[(cell_of[i] = g.index(g.coord(x[i], 0), g.coord(x[i], 1), g.coord(x[i], 2))) + 1];
  for (size_t c = 1; c < g.cell_start.size(); ++c) g.cell_start[c] += g.cell_start[c - 1];
  g.ids.resize(x.size());
  std::vector<int> fill(g.cell_start.begin(), g.cell_start.end() - 1);
  for (size_t i = 0; i < x.size(); ++i) g.ids[fill[cell_of[i]]++] = static_cast<int>(i);
  return g;
}

/// Neighbour cell coordinate c + d on axis a: false when outside an open axis; `image` gets the
/// wrap of a periodic one (−1, 0, +1).
bool neighbour(const CellGrid &g, int a, int c, int d, int &out, int &image) {
  out = c + d;
  image = 0;
  if (out >= 0 && out < g.n[a]) return true;
  if (!g.periodic[a]) return false;
  image = out < 0 ? -1 : 1;
  out -= image * g.n[a];
  return true;
}

} // namespace

void VerletList::build(std::span<const Vec3> x, std::span<const Real> bound_radius, Real skin) {
  build_impl(x, bound_radius, skin, nullptr);
}

void VerletList::build(std::span<const Vec3> x, std::span<const Real> bound_radius, Real skin, const Box &box) {
  build_impl(x, bound_radius, skin, &box);
}

void VerletList::build_impl(std::span<const Vec3> x, std::span<const Real> bound_radius, Real skin, const Box *box) {
  POLYDEM_VERIFY(x.size() == bound_radius.size(), "VerletList::build: positions and radii differ in length");
  POLYDEM_VERIFY(skin >= 0 && std::isfinite(skin), fmt::format("Verlet skin must be finite and >= 0, got {}", skin));
  pairs_.clear();
  skin_ = skin;
  x_at_build_.assign(x.begin(), x.end());
  ++builds_;
  if (x.empty()) return;
  Real r_max = 0;
  for (const Real r : bound_radius) r_max = std::max(r_max, r);
  const CellGrid g = bin(x, std::max(2 * r_max + skin, Real(1e-300)), box);
  for (int c = 0; c + 1 < static_cast<int>(g.cell_start.size()); ++c) {
    const int cx = c % g.n[0], cy = (c / g.n[0]) % g.n[1], cz = c / (g.n[0] * g.n[1]);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          int nx, ny, nz, kx, ky, kz;
          if (!neighbour(g, 0, cx, dx, nx, kx) || !neighbour(g, 1, cy, dy, ny, ky) || !neighbour(g, 2, cz, dz, nz, kz))
            continue;
          const Vec3 shift{kx * g.length[0], ky * g.length[1], kz * g.length[2]};
          const int d = g.index(nx, ny, nz);
          for (int a = g.cell_start[c]; a < g.cell_start[c + 1]; ++a)
            for (int b = g.cell_start[d]; b < g.cell_start[d + 1]; ++b) {
              const int i = g.ids[a], j = g.ids[b];
              if (!(i < j)) continue; // each pair once: from the cell of its lower index
              const Real reach = bound_radius[i] + bound_radius[j] + skin;
              if (norm2(x[j] + shift - x[i]) < reach * reach)
                pairs_.push_back(
                    {i, j, {static_cast<std::int8_t>(kx), static_cast<std::int8_t>(ky), static_cast<std::int8_t>(kz)}});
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
