#include <gtest/gtest.h>

#include <random>
#include <string>

#include "polydem/core/error.hpp"
#include "polydem/domain/partition.hpp"

namespace polydem::domain {
namespace {

CellGrid grid_of(int nx, int ny, int nz, std::array<bool, 3> periodic = {false, false, false}) {
  return CellGrid::of({{0, 0, 0}, {Real(nx), Real(ny), Real(nz)}, periodic}, 1.0);
}

/// Every owner in range and every part holding a cell with cost > 0.
void expect_valid(const std::vector<int> &owner, const std::vector<std::int64_t> &cost, int parts) {
  ASSERT_EQ(owner.size(), cost.size());
  std::vector<std::int64_t> part_cost(parts, 0);
  for (std::size_t i = 0; i < owner.size(); ++i) {
    ASSERT_GE(owner[i], 0);
    ASSERT_LT(owner[i], parts);
    part_cost[owner[i]] += cost[i];
  }
  for (int p = 0; p < parts; ++p) EXPECT_GT(part_cost[p], 0) << "part " << p << " of " << parts;
}

std::vector<std::int64_t> bed_cost(const CellGrid &g, std::int64_t c) {
  std::vector<std::int64_t> cost(g.count(), 0);
  for (int i = 0; i < g.count(); ++i)
    if (3 * g.coords(i)[2] < g.n[2]) cost[i] = c; // the lowest third of z
  return cost;
}

class PartitionTest : public ::testing::TestWithParam<Partitioner> {};

TEST_P(PartitionTest, UniformCostIsBalancedValidAndDeterministic) {
  const CellGrid g = grid_of(20, 10, 10);
  const std::vector<std::int64_t> cost(g.count(), 3);
  // RCB of 2000 equal cells: 3 or 7 ranks cannot do better than 700 or 300 cells, i.e. exactly 1.05.
  const double bound = GetParam() == Partitioner::Metis ? 1.1 : 1.05 + 1e-12;
  for (const int parts : {2, 3, 4, 7}) {
    const std::vector<int> owner = partition(g, cost, parts, GetParam());
    expect_valid(owner, cost, parts);
    EXPECT_LE(imbalance(owner, cost, parts), bound) << "parts " << parts;
    EXPECT_EQ(partition(g, cost, parts, GetParam()), owner) << "parts " << parts;
  }
}

TEST_P(PartitionTest, BedLikeCostIsBalanced) {
  for (const bool periodic : {false, true}) {
    const CellGrid g = grid_of(20, 10, 10, {periodic, periodic, false});
    const std::vector<std::int64_t> cost = bed_cost(g, 40);
    for (const int parts : {2, 3, 4, 7}) {
      const std::vector<int> owner = partition(g, cost, parts, GetParam());
      expect_valid(owner, cost, parts);
      EXPECT_LE(imbalance(owner, cost, parts), 1.3) << "parts " << parts;
      EXPECT_EQ(partition(g, cost, parts, GetParam()), owner) << "parts " << parts;
    }
  }
}

TEST_P(PartitionTest, RandomSparseCostsGiveEveryPartABusyCell) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    std::uniform_int_distribution<int> n(1, 6), pick(0, 3);
    const CellGrid g = grid_of(n(rng), n(rng), n(rng), {pick(rng) == 0, pick(rng) == 0, pick(rng) == 0});
    std::vector<std::int64_t> cost(g.count(), 0);
    for (auto &c : cost) c = pick(rng) == 0 ? 1 + pick(rng) * 100 : 0;
    int busy = 0;
    for (const auto c : cost) busy += c > 0;
    if (busy == 0) continue;
    const int parts = 1 + std::uniform_int_distribution<int>(0, busy - 1)(rng);
    const std::vector<int> owner = partition(g, cost, parts, GetParam());
    expect_valid(owner, cost, parts);
    EXPECT_EQ(partition(g, cost, parts, GetParam()), owner);
  }
}

TEST_P(PartitionTest, BusyCellsInOnePlaneStillGiveEveryPartOne) {
  // All busy cells in the plane x = 0 of a grid long in x: only cuts along y or z can separate them.
  const CellGrid g = grid_of(12, 2, 2);
  std::vector<std::int64_t> cost(g.count(), 0);
  for (int y = 0; y < 2; ++y)
    for (int z = 0; z < 2; ++z) cost[g.index({0, y, z})] = 5;
  for (const int parts : {2, 3, 4}) expect_valid(partition(g, cost, parts, GetParam()), cost, parts);
}

TEST_P(PartitionTest, OnePartIsAllZeros) {
  const CellGrid g = grid_of(4, 3, 2);
  std::vector<std::int64_t> cost(g.count(), 0);
  EXPECT_EQ(partition(g, cost, 1, GetParam()), std::vector<int>(g.count(), 0)); // even with no particles
  cost[5] = 9;
  EXPECT_EQ(partition(g, cost, 1, GetParam()), std::vector<int>(g.count(), 0));
}

TEST_P(PartitionTest, MoreRanksThanBusyCellsThrowsNamingBoth) {
  const CellGrid g = grid_of(4, 4, 4);
  std::vector<std::int64_t> cost(g.count(), 0);
  cost[0] = cost[17] = cost[63] = 1;
  EXPECT_NO_THROW(partition(g, cost, 3, GetParam()));
  try {
    partition(g, cost, 5, GetParam());
    FAIL() << "expected an Error";
  } catch (const Error &e) {
    EXPECT_NE(std::string(e.what()).find("more ranks (5) than cells with particles (3)"), std::string::npos)
        << e.what();
  }
}

TEST_P(PartitionTest, BadInputThrows) {
  const CellGrid g = grid_of(3, 3, 3);
  const std::vector<std::int64_t> short_cost(g.count() - 1, 1);
  try {
    partition(g, short_cost, 2, GetParam());
    FAIL() << "expected an Error";
  } catch (const Error &e) {
    EXPECT_NE(std::string(e.what()).find("26 entries"), std::string::npos) << e.what();
  }
  std::vector<std::int64_t> cost(g.count(), 1);
  EXPECT_THROW(partition(g, cost, 0, GetParam()), Error);
  cost[4] = -1;
  EXPECT_THROW(partition(g, cost, 2, GetParam()), Error);
}

INSTANTIATE_TEST_SUITE_P(Partitioners, PartitionTest, ::testing::Values(Partitioner::Metis, Partitioner::Bisection),
                         [](const auto &param_info) { return std::string(to_string(param_info.param)); });

TEST(PartitionMiscTest, MetisHandlesTinyPeriodicGrids) {
  // n_a = 1 and periodic n_a = 2 would give self and duplicate edges; METIS must accept the graph.
  for (const auto &n : {std::array<int, 3>{1, 2, 2}, {2, 2, 2}, {1, 1, 4}, {2, 1, 3}}) {
    const CellGrid g = grid_of(n[0], n[1], n[2], {true, true, true});
    const std::vector<std::int64_t> cost(g.count(), 2);
    expect_valid(partition(g, cost, 2, Partitioner::Metis), cost, 2);
  }
}

TEST(PartitionMiscTest, MetisHandlesHugeCosts) {
  // Total cost beyond idx_t: the weights are scaled down, not overflowed.
  const CellGrid g = grid_of(8, 4, 4);
  std::vector<std::int64_t> cost(g.count(), std::int64_t(1) << 40);
  const std::vector<int> owner = partition(g, cost, 4, Partitioner::Metis);
  expect_valid(owner, cost, 4);
  EXPECT_LE(imbalance(owner, cost, 4), 1.1);
}

TEST(PartitionMiscTest, PartitionerNamesRoundTrip) {
  for (const Partitioner p : {Partitioner::Metis, Partitioner::Bisection})
    EXPECT_EQ(partitioner_from_string(to_string(p)), p);
  try {
    partitioner_from_string("scotch");
    FAIL() << "expected an Error";
  } catch (const Error &e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("scotch"), std::string::npos) << m;
    EXPECT_NE(m.find("metis"), std::string::npos) << m;
    EXPECT_NE(m.find("bisection"), std::string::npos) << m;
  }
}

TEST(ImbalanceTest, MaxOverMean) {
  const std::vector<std::int64_t> cost{4, 0, 2, 2};
  EXPECT_DOUBLE_EQ(imbalance(std::vector<int>{0, 0, 1, 1}, cost, 2), 4.0 / 4.0);
  EXPECT_DOUBLE_EQ(imbalance(std::vector<int>{0, 1, 0, 1}, cost, 2), 6.0 / 4.0);
  EXPECT_DOUBLE_EQ(imbalance(std::vector<int>{0, 0, 0, 0}, cost, 3), 8.0 / (8.0 / 3));
  EXPECT_DOUBLE_EQ(imbalance(std::vector<int>{0, 1, 0, 1}, std::vector<std::int64_t>(4, 0), 2), 1.0);
  EXPECT_THROW(imbalance(std::vector<int>{0, 2, 0, 1}, cost, 2), Error);
  EXPECT_THROW(imbalance(std::vector<int>{0, 1}, cost, 2), Error);
}

} // namespace
} // namespace polydem::domain
