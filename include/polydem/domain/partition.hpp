#pragma once
// Partitioning the cell grid among ranks. Input: a cost per cell (its bodies' measured work,
// docs/architecture.md §9.3; integers, so every rank computes the same partition from the same
// weights); output: the owner rank of every cell. Both partitioners are deterministic functions
// of (grid, weights, parts). Results of a run never depend on the partition (DESIGN.md §4) —
// only its speed does.
//  - Metis: METIS_PartGraphKway on the graph of face-adjacent cells (periodic axes wrap), vertex
//    weights = cost + 1 (an empty cell still costs a little), fixed seed. Where METIS leaves a part
//    without a cell of cost > 0, the result is Bisection's instead.
//  - Bisection: recursive coordinate bisection of boxes of cells; each cut is the cell plane, on any
//    axis, that minimises the larger of the two sides' cost per rank (ties: the axis with the most
//    cells), ranks split as floor/ceil halves, each side keeping ≥ as many cells of cost > 0 as ranks.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "polydem/domain/cell_grid.hpp"

namespace polydem::domain {

enum class Partitioner { Metis, Bisection };
/// "metis" / "bisection"; from_string throws (naming the value and the valid ones) otherwise.
const char *to_string(Partitioner p);
Partitioner partitioner_from_string(const std::string &s);

/// owner[c] ∈ [0, parts) for every cell. Throws polydem::Error when fewer cells carry cost > 0
/// than there are parts ("more ranks than cells with particles": names both counts), except that
/// parts == 1 always gives all zeros.
std::vector<int> partition(const CellGrid &grid, std::span<const std::int64_t> cost, int parts, Partitioner how);

/// max over parts of the part's cost / mean part cost (1 = perfect; ≥ 1).
double imbalance(std::span<const int> owner, std::span<const std::int64_t> cost, int parts);

} // namespace polydem::domain
