// Comm over MPI_COMM_WORLD, run at np = 1..4 (label mpi). Every test makes the same collective
// calls on every rank and asserts only afterwards with EXPECT_*, so a failure cannot hang the job.

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "polydem/core/error.hpp"
#include "polydem/parallel/comm.hpp"

namespace polydem::parallel {
namespace {

TEST(CommMPITest, WorldHasEveryRank) {
  const Comm c = Comm::world();
  EXPECT_GE(c.rank(), 0);
  EXPECT_LT(c.rank(), c.size());
  EXPECT_EQ(c.sum(std::int64_t{1}), c.size());
  EXPECT_EQ(c.sum(std::int64_t{c.rank()}), std::int64_t{c.size()} * (c.size() - 1) / 2);
  EXPECT_EQ(c.root(), c.rank() == 0);
  c.barrier();
  const Comm again = Comm::world(); // a second handle on the same communicator
  EXPECT_EQ(again.rank(), c.rank());
  EXPECT_EQ(again.max(std::int64_t{again.rank()}), again.size() - 1);
}

TEST(CommMPITest, SecondEnvironmentNeitherInitialisesNorFinalizes) {
  {
    int argc = 1;
    char name[] = "test_comm";
    char *args[] = {name, nullptr};
    char **argv = args;
    const Environment nested(argc, argv); // MPI is running already (mpi_main's Environment)
  }
  const Comm c = Comm::world(); // still running: the nested one did not finalize
  EXPECT_EQ(c.sum(std::int64_t{1}), c.size());
}

TEST(CommMPITest, MaxAndMinAreExact) {
  const Comm c = Comm::world();
  const int r = c.rank(), p = c.size();
  EXPECT_EQ(c.max(0.1 * r - 3), 0.1 * (p - 1) - 3);
  EXPECT_EQ(c.min(0.1 * r - 3), -3.0);
  EXPECT_EQ(c.max(r == p - 1 ? -0.0 : -1e300), -0.0);
  const std::int64_t big = std::int64_t{1} << 62; // not representable exactly as double + rank
  EXPECT_EQ(c.max(big + r), big + (p - 1));
  EXPECT_EQ(c.min(-big - r), -big - (p - 1));
}

TEST(CommMPITest, Int64SumIsExact) {
  const Comm c = Comm::world();
  const std::int64_t unit = (std::int64_t{1} << 53) + 1; // rounds if summed in double
  std::int64_t expected = 0;
  for (int q = 0; q < c.size(); ++q) expected += unit * (q + 1);
  EXPECT_EQ(c.sum(unit * (c.rank() + 1)), expected);
  EXPECT_EQ(c.sum(std::int64_t{-5}), -5 * std::int64_t{c.size()});
}

TEST(CommMPITest, AnyAndFirst) {
  const Comm c = Comm::world();
  const int r = c.rank(), p = c.size();
  EXPECT_FALSE(c.any(false));
  EXPECT_TRUE(c.any(true));
  EXPECT_EQ(c.first(false), -1);
  EXPECT_EQ(c.first(true), 0);
  for (int k = 0; k < p; ++k) {
    EXPECT_TRUE(c.any(r == k)) << "only rank " << k;
    EXPECT_EQ(c.first(r == k), k);
    EXPECT_EQ(c.first(r >= k), k);
    EXPECT_EQ(c.first(r > k), k + 1 < p ? k + 1 : -1);
  }
}

TEST(CommMPITest, BroadcastStringFromEveryRoot) {
  const Comm c = Comm::world();
  for (int root = 0; root < c.size(); ++root) {
    const std::string expected = "from rank " + std::to_string(root) + std::string(100 * root, 'x');
    std::string s = c.rank() == root ? expected : std::string(7 * c.rank(), 'y');
    c.broadcast(s, root);
    EXPECT_EQ(s, expected) << "root " << root;
    std::string empty = c.rank() == root ? "" : "not empty";
    c.broadcast(empty, root);
    EXPECT_EQ(empty, "") << "root " << root;
  }
}

TEST(CommMPITest, BroadcastVectorOfDouble) {
  const Comm c = Comm::world();
  const int root = c.size() - 1;
  std::vector<double> expected;
  for (int k = 0; k < 1000 + root; ++k) expected.push_back(1.0 / (k + 1) - 0.5);
  std::vector<double> v = c.rank() == root ? expected : std::vector<double>(c.rank(), 42.0);
  c.broadcast(v, root);
  EXPECT_EQ(v, expected);
}

TEST(CommMPITest, BroadcastRootOutOfRangeThrowsEverywhere) {
  const Comm c = Comm::world();
  std::string s = "x";
  EXPECT_THROW(c.broadcast(s, c.size()), Error);
  EXPECT_THROW(c.broadcast(s, -1), Error);
}

TEST(CommMPITest, AllgatherWithRankDependentSizes) {
  const Comm c = Comm::world();
  const int p = c.size();
  for (int variant = 0; variant < 3; ++variant) {
    // variant 0: rank r has 2r items (rank 0 none); 1: only the last rank has items; 2: nobody.
    auto count = [&](int q) { return variant == 0 ? 2 * q : variant == 1 ? (q == p - 1 ? 5 : 0) : 0; };
    std::vector<std::int64_t> mine, expected;
    for (int q = 0; q < p; ++q)
      for (int k = 0; k < count(q); ++k) {
        expected.push_back(1000 * q + k);
        if (q == c.rank()) mine.push_back(1000 * q + k);
      }
    EXPECT_EQ(c.allgather(std::span<const std::int64_t>(mine)), expected) << "variant " << variant;
  }
}

/// The value item k of the list from rank `from` to rank `to` holds in trial t.
std::int64_t tag_value(int t, int from, int to, int k) { return ((std::int64_t{t} * 8 + from) * 8 + to) * 100000 + k; }

TEST(CommMPITest, ExchangeRandomSparsePatterns) {
  const Comm c = Comm::world();
  const int p = c.size(), me = c.rank();
  std::mt19937_64 rng(20240611); // the same sequence on every rank: every rank knows the whole pattern
  for (int t = 0; t < 40; ++t) {
    std::vector<std::vector<int>> counts(p, std::vector<int>(p));
    for (auto &row : counts)
      for (int &n : row) {
        const std::uint64_t u = rng();
        n = u % 100 < 45   ? 0
            : u % 100 < 95 ? static_cast<int>(1 + (u >> 8) % 40)
                           : static_cast<int>(20000 + (u >> 8) % 5000);
      }
    std::vector<std::vector<std::int64_t>> out(p);
    for (int to = 0; to < p; ++to)
      for (int k = 0; k < counts[me][to]; ++k) out[to].push_back(tag_value(t, me, to, k));
    const std::vector<std::vector<std::int64_t>> in = c.exchange(out);
    if (in.size() != static_cast<std::size_t>(p)) { // no ASSERT: the next trial's exchange must still run
      ADD_FAILURE() << "trial " << t << ": " << in.size() << " lists back";
      continue;
    }
    for (int from = 0; from < p; ++from) {
      std::vector<std::int64_t> expected;
      for (int k = 0; k < counts[from][me]; ++k) expected.push_back(tag_value(t, from, me, k));
      EXPECT_EQ(in[from], expected) << "trial " << t << ", from rank " << from << " to rank " << me;
    }
  }
}

TEST(CommMPITest, PlannedExchangeNeedsNoCountsAndDeliversTheSame) {
  const Comm c = Comm::world();
  const int p = c.size(), me = c.rank();
  std::mt19937_64 rng(7);
  std::vector<std::vector<std::int64_t>> planned;
  for (int t = 0; t < 20; ++t) {
    std::vector<std::vector<int>> counts(p, std::vector<int>(p));
    for (auto &row : counts)
      for (int &n : row) n = rng() % 3 == 0 ? 0 : static_cast<int>(1 + rng() % 30);
    std::vector<std::vector<std::int64_t>> out(p);
    for (int to = 0; to < p; ++to)
      for (int k = 0; k < counts[me][to]; ++k) out[to].push_back(tag_value(t, me, to, k));
    std::vector<int> plan(p);
    for (int from = 0; from < p; ++from) plan[from] = counts[from][me];
    c.exchange(out, plan, planned); // into the buffers of the trial before
    EXPECT_EQ(planned, c.exchange(out)) << "trial " << t;
  }
}

TEST(CommMPITest, ExchangeAllEmpty) {
  const Comm c = Comm::world();
  const auto in = c.exchange(std::vector<std::vector<double>>(c.size()));
  ASSERT_EQ(in.size(), static_cast<std::size_t>(c.size()));
  for (const auto &v : in) EXPECT_TRUE(v.empty());
}

struct Item {
  std::int64_t gid;
  double x[3];
  std::int32_t feature;
  char kind; // padding follows: only the fields are compared
};

TEST(CommMPITest, ExchangeOfAStruct) {
  const Comm c = Comm::world();
  const int p = c.size(), me = c.rank();
  auto make = [](int from, int to, int k) {
    return Item{std::int64_t{1} << 40 | (from * 16 + to) << 8 | k,
                {0.5 * from, -1.0 / (to + 1), 1e300 * k},
                -k,
                static_cast<char>('a' + from)};
  };
  std::vector<std::vector<Item>> out(p);
  for (int to = 0; to < p; ++to)
    for (int k = 0; k < (me + to) % 3 + (to == me); ++k) out[to].push_back(make(me, to, k));
  const auto in = c.exchange(out);
  ASSERT_EQ(in.size(), static_cast<std::size_t>(p));
  for (int from = 0; from < p; ++from) {
    const int n = (from + me) % 3 + (from == me);
    ASSERT_EQ(in[from].size(), static_cast<std::size_t>(n)) << "from rank " << from;
    for (int k = 0; k < n; ++k) {
      const Item e = make(from, me, k), &g = in[from][k];
      EXPECT_EQ(g.gid, e.gid);
      EXPECT_EQ(g.x[0], e.x[0]);
      EXPECT_EQ(g.x[1], e.x[1]);
      EXPECT_EQ(g.x[2], e.x[2]);
      EXPECT_EQ(g.feature, e.feature);
      EXPECT_EQ(g.kind, e.kind);
    }
  }
}

TEST(CommMPITest, ExchangeNeedsOneListPerRank) {
  const Comm c = Comm::world(); // every rank passes the wrong size: all throw before any MPI call
  EXPECT_THROW(c.exchange(std::vector<std::vector<int>>(c.size() + 1)), Error);
  std::vector<std::vector<int>> in;
  EXPECT_THROW(c.exchange(std::vector<std::vector<int>>(c.size()), std::vector<int>(c.size() + 1), in), Error);
}

} // namespace
} // namespace polydem::parallel
