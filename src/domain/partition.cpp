#include "polydem/domain/partition.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include <metis.h>

#include "polydem/core/error.hpp"

namespace polydem::domain {

const char *to_string(Partitioner p) { return p == Partitioner::Metis ? "metis" : "bisection"; }

Partitioner partitioner_from_string(const std::string &s) {
  if (s == "metis") return Partitioner::Metis;
  if (s == "bisection") return Partitioner::Bisection;
  throw Error("unknown partitioner '" + s + "': expected one of \"metis\", \"bisection\"");
}

namespace {

bool every_part_has_cost(std::span<const int> owner, std::span<const std::int64_t> cost, int parts) {
  std::vector<char> has(parts, 0);
  for (std::size_t i = 0; i < owner.size(); ++i)
    if (cost[i] > 0) has[owner[i]] = 1;
  return std::all_of(has.begin(), has.end(), [](char h) { return h != 0; });
}

// ---- recursive coordinate bisection ------------------------------------------------------------

/// Cells [lo, hi) per axis, to be shared by ranks [first, first + parts).
struct Block {
  std::array<int, 3> lo, hi;
  int first, parts;
};

/// A cut of a block at cell plane `plane` of `axis`: ranks [first, first + left) take the cells below it.
struct Cut {
  int axis = -1, plane = 0, left = 0;
  double score = std::numeric_limits<double>::infinity();
  std::int64_t surface = 0; ///< cost of the two cell planes beside the cut: the bodies its halo copies
};

/// Cuts whose balance score is within this fraction of the best are compared by their surface:
/// a cut through a sparse region (beside the bed, not across it) halos far fewer bodies.
constexpr double kBalanceSlack = 0.02;

/// Cost and number of cells with cost > 0 in each cell plane of the block, per axis.
struct PlaneSums {
  std::array<std::vector<std::int64_t>, 3> cost, busy;
};

void plane_sums(const CellGrid &grid, std::span<const std::int64_t> cost, const Block &b, PlaneSums &s) {
  for (int a = 0; a < 3; ++a) {
    s.cost[a].assign(b.hi[a] - b.lo[a], 0);
    s.busy[a].assign(b.hi[a] - b.lo[a], 0);
  }
  for (int z = b.lo[2]; z < b.hi[2]; ++z)
    for (int y = b.lo[1]; y < b.hi[1]; ++y)
      for (int x = b.lo[0]; x < b.hi[0]; ++x) {
        const std::int64_t c = cost[grid.index({x, y, z})];
        const std::array<int, 3> r{x - b.lo[0], y - b.lo[1], z - b.lo[2]};
        for (int a = 0; a < 3; ++a) {
          s.cost[a][r[a]] += c;
          s.busy[a][r[a]] += c > 0;
        }
      }
}

/// The larger of the two sides' mean cost per rank: a lower bound on the block's worst part.
double cut_score(std::int64_t cl, std::int64_t cr, int pl, int pr) {
  return std::max(static_cast<double>(cl) / pl, static_cast<double>(cr) / pr);
}

/// The best cut of block b. With `halves`, the ranks split as floor/ceil halves (either side) and
/// each side must hold at least as many cells with cost > 0 as ranks; without, any split of the
/// ranks that satisfies that count is allowed (needed only when the busy cells crowd one plane).
/// The score is compared over all axes; ties go to the axis with the most cells (stable order),
/// then the floor half on the low side, then the lowest plane. A cut along a shorter axis can
/// balance better: 9×10×10 uniform cells for 3 ranks cut best along x (3|6 planes), not y.
Cut best_cut(const PlaneSums &s, const Block &b, bool halves) {
  std::array<int, 3> axes{0, 1, 2};
  std::stable_sort(axes.begin(), axes.end(), [&](int i, int j) { return b.hi[i] - b.lo[i] > b.hi[j] - b.lo[j]; });
  const int p = b.parts;
  std::vector<Cut> cuts;
  auto consider = [&](int axis, int plane, int pl, std::int64_t cl, std::int64_t cr) {
    const int i = plane - b.lo[axis];
    cuts.push_back({axis, plane, pl, cut_score(cl, cr, pl, p - pl), s.cost[axis][i - 1] + s.cost[axis][i]});
  };
  for (const int a : axes) {
    const int extent = b.hi[a] - b.lo[a];
    std::int64_t ctot = 0, btot = 0;
    for (int i = 0; i < extent; ++i) ctot += s.cost[a][i], btot += s.busy[a][i];
    std::int64_t cl = 0, bl = 0;
    for (int i = 1; i < extent; ++i) {
      cl += s.cost[a][i - 1];
      bl += s.busy[a][i - 1];
      const std::int64_t cr = ctot - cl, br = btot - bl;
      if (halves) {
        for (const int pl : {p / 2, p - p / 2}) {
          if (bl >= pl && br >= p - pl) consider(a, b.lo[a] + i, pl, cl, cr);
          if (p % 2 == 0) break;
        }
      } else {
        const std::int64_t pmin = std::max<std::int64_t>(1, p - br), pmax = std::min<std::int64_t>(p - 1, bl);
        if (pmin > pmax) continue;
        const double ideal = ctot > 0 ? static_cast<double>(p) * cl / ctot : p / 2.0;
        for (const double guess : {std::floor(ideal), std::ceil(ideal)}) {
          const auto pl = static_cast<int>(std::clamp<std::int64_t>(static_cast<std::int64_t>(guess), pmin, pmax));
          consider(a, b.lo[a] + i, pl, cl, cr);
        }
      }
    }
  }
  // The best balance; then, among the cuts within kBalanceSlack of it, the smallest surface (the
  // first in the order above on ties, so the choice is deterministic).
  Cut best;
  for (const Cut &c : cuts)
    if (c.score < best.score) best = c;
  const double bound = best.score * (1 + kBalanceSlack);
  for (const Cut &c : cuts)
    if (c.score <= bound && (c.surface < best.surface || (c.surface == best.surface && c.score < best.score))) best = c;
  return best;
}

std::vector<int> bisection(const CellGrid &grid, std::span<const std::int64_t> cost, int parts) {
  std::vector<int> owner(grid.count(), 0);
  std::vector<Block> todo{{{0, 0, 0}, grid.n, 0, parts}};
  PlaneSums sums;
  while (!todo.empty()) {
    const Block b = todo.back();
    todo.pop_back();
    if (b.parts == 1) {
      for (int z = b.lo[2]; z < b.hi[2]; ++z)
        for (int y = b.lo[1]; y < b.hi[1]; ++y)
          for (int x = b.lo[0]; x < b.hi[0]; ++x) owner[grid.index({x, y, z})] = b.first;
      continue;
    }
    plane_sums(grid, cost, b, sums);
    Cut cut = best_cut(sums, b, true);
    if (cut.axis < 0) cut = best_cut(sums, b, false);
    // Every block holds ≥ parts busy cells (checked at the top, kept by each cut), and two distinct
    // busy cells are separated by some plane, so a cut always exists.
    POLYDEM_VERIFY(cut.axis >= 0, "partition (bisection): no admissible cut of a block for " + std::to_string(b.parts) +
                                      " ranks (internal error)");
    Block lo = b, hi = b;
    lo.hi[cut.axis] = cut.plane;
    lo.parts = cut.left;
    hi.lo[cut.axis] = cut.plane;
    hi.first = b.first + cut.left;
    hi.parts = b.parts - cut.left;
    todo.push_back(hi);
    todo.push_back(lo);
  }
  return owner;
}

// ---- METIS ---------------------------------------------------------------------------------------

const char *metis_status_name(int rc) {
  switch (rc) {
  case METIS_OK:
    return "METIS_OK";
  case METIS_ERROR_INPUT:
    return "METIS_ERROR_INPUT";
  case METIS_ERROR_MEMORY:
    return "METIS_ERROR_MEMORY";
  case METIS_ERROR:
    return "METIS_ERROR";
  default:
    return "an unknown status";
  }
}

/// CSR graph of face-adjacent cells (wrapping on periodic axes), without self or duplicate edges
/// (METIS rejects both; they arise for n_a = 1 and periodic n_a = 2).
void cell_graph(const CellGrid &grid, std::vector<idx_t> &xadj, std::vector<idx_t> &adjncy) {
  const int nc = grid.count();
  xadj.assign(nc + 1, 0);
  adjncy.clear();
  adjncy.reserve(6 * static_cast<std::size_t>(nc));
  for (int i = 0; i < nc; ++i) {
    const std::array<int, 3> c = grid.coords(i);
    std::array<int, 6> nb;
    int m = 0;
    for (int a = 0; a < 3; ++a)
      for (const int d : {-1, 1}) {
        std::array<int, 3> e = c;
        e[a] += d;
        if (e[a] < 0 || e[a] >= grid.n[a]) {
          if (!grid.periodic[a]) continue;
          e[a] = (e[a] + grid.n[a]) % grid.n[a];
        }
        const int j = grid.index(e);
        if (j != i) nb[m++] = j;
      }
    std::sort(nb.begin(), nb.begin() + m);
    const int u = static_cast<int>(std::unique(nb.begin(), nb.begin() + m) - nb.begin());
    adjncy.insert(adjncy.end(), nb.begin(), nb.begin() + u);
    xadj[i + 1] = static_cast<idx_t>(adjncy.size());
  }
}

std::vector<int> metis(const CellGrid &grid, std::span<const std::int64_t> cost, int parts) {
  const int nc = grid.count();
  std::vector<idx_t> xadj, adjncy;
  cell_graph(grid, xadj, adjncy);
  // Vertex weights cost + 1. METIS sums them in idx_t: when the total would pass half its range,
  // divide the costs by a common integer first (same input → same weights on every rank).
  std::int64_t total = 0;
  for (const std::int64_t c : cost) total += c;
  const std::int64_t limit = std::numeric_limits<idx_t>::max() / 2;
  const std::int64_t div = total + nc <= limit ? 1 : (total + (limit - nc) - 1) / (limit - nc);
  std::vector<idx_t> vwgt(nc);
  for (int i = 0; i < nc; ++i) vwgt[i] = static_cast<idx_t>(cost[i] / div + 1);
  // Edge weights 1 + the two cells' costs: the edge cut METIS minimises is then the cost beside
  // the cuts — the bodies the halos copy — so it cuts beside the bed rather than across it.
  std::vector<idx_t> adjwgt(adjncy.size());
  // Each cell's cost enters at most 12 edge weights (6 neighbours, both directions).
  const std::int64_t esum = 12 * (total / div) + static_cast<std::int64_t>(adjncy.size());
  const std::int64_t ediv = esum <= limit ? 1 : (esum + limit - 1) / limit;
  for (int i = 0; i < nc; ++i)
    for (idx_t k = xadj[i]; k < xadj[i + 1]; ++k)
      adjwgt[k] = static_cast<idx_t>((cost[i] / div + cost[adjncy[k]] / div) / ediv + 1);

  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 20240611; // fixed: the partition is a function of its input only
  options[METIS_OPTION_CONTIG] = 0;
  options[METIS_OPTION_NUMBERING] = 0;
  idx_t nvtxs = nc, ncon = 1, nparts = parts, objval = 0;
  std::vector<idx_t> part(nc, 0);
  const int rc = METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjncy.data(), vwgt.data(), nullptr, adjwgt.data(),
                                     &nparts, nullptr, nullptr, options, &objval, part.data());
  POLYDEM_VERIFY(rc == METIS_OK, std::string("partition: METIS_PartGraphKway returned ") + metis_status_name(rc) +
                                     " (" + std::to_string(rc) + ") for " + std::to_string(nc) + " cells and " +
                                     std::to_string(parts) + " parts; expected METIS_OK");
  std::vector<int> owner(nc);
  for (int i = 0; i < nc; ++i) {
    POLYDEM_VERIFY(part[i] >= 0 && part[i] < parts, "partition: METIS put cell " + std::to_string(i) + " in part " +
                                                        std::to_string(part[i]) + ", outside [0, " +
                                                        std::to_string(parts) + ")");
    owner[i] = static_cast<int>(part[i]);
  }
  return owner;
}

} // namespace

std::vector<int> partition(const CellGrid &grid, std::span<const std::int64_t> cost, int parts, Partitioner how) {
  POLYDEM_VERIFY(parts >= 1, "partition: parts = " + std::to_string(parts) + ", expected ≥ 1");
  POLYDEM_VERIFY(cost.size() == static_cast<std::size_t>(grid.count()),
                 "partition: cost has " + std::to_string(cost.size()) + " entries, expected one per cell (" +
                     std::to_string(grid.count()) + ")");
  std::int64_t busy = 0;
  for (std::size_t i = 0; i < cost.size(); ++i) {
    POLYDEM_VERIFY(cost[i] >= 0,
                   "partition: cost of cell " + std::to_string(i) + " = " + std::to_string(cost[i]) + ", expected ≥ 0");
    busy += cost[i] > 0;
  }
  // One rank owns everything, even an empty grid.
  if (parts == 1) return std::vector<int>(grid.count(), 0);
  POLYDEM_VERIFY(busy >= parts, "more ranks (" + std::to_string(parts) + ") than cells with particles (" +
                                    std::to_string(busy) + "): every rank must own at least one; run on at most " +
                                    std::to_string(busy) + " ranks");
  if (how == Partitioner::Metis) {
    std::vector<int> owner = metis(grid, cost, parts);
    // METIS balances cost + 1, so it may leave a part empty or holding only empty cells (all weight
    // 1). A rank without particles is legal but wasteful and breaks the "every rank owns a busy
    // cell" promise; fall back to bisection, which keeps that promise by construction.
    if (every_part_has_cost(owner, cost, parts)) return owner;
  }
  return bisection(grid, cost, parts);
}

double imbalance(std::span<const int> owner, std::span<const std::int64_t> cost, int parts) {
  POLYDEM_VERIFY(parts >= 1, "imbalance: parts = " + std::to_string(parts) + ", expected ≥ 1");
  POLYDEM_VERIFY(owner.size() == cost.size(), "imbalance: owner has " + std::to_string(owner.size()) +
                                                  " entries but cost has " + std::to_string(cost.size()) +
                                                  "; expected one of each per cell");
  std::vector<std::int64_t> sum(parts, 0);
  std::int64_t total = 0;
  for (std::size_t i = 0; i < owner.size(); ++i) {
    POLYDEM_VERIFY(owner[i] >= 0 && owner[i] < parts, "imbalance: owner of cell " + std::to_string(i) + " = " +
                                                          std::to_string(owner[i]) + ", expected in [0, " +
                                                          std::to_string(parts) + ")");
    sum[owner[i]] += cost[i];
    total += cost[i];
  }
  if (total == 0) return 1.0;
  const std::int64_t worst = *std::max_element(sum.begin(), sum.end());
  return static_cast<double>(worst) / (static_cast<double>(total) / parts);
}

} // namespace polydem::domain
