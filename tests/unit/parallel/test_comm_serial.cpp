// A default Comm is serial (rank 0 of 1) and makes no MPI call: this executable never calls
// MPI_Init, so any MPI call below would abort it (DESIGN.md §7, label unit).

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "polydem/core/error.hpp"
#include "polydem/parallel/comm.hpp"

namespace polydem::parallel {
namespace {

TEST(CommSerialTest, IsRankZeroOfOne) {
  const Comm c;
  EXPECT_EQ(c.rank(), 0);
  EXPECT_EQ(c.size(), 1);
  EXPECT_TRUE(c.serial());
  EXPECT_TRUE(c.root());
  c.barrier();
}

TEST(CommSerialTest, ReductionsAreTheIdentity) {
  const Comm c;
  EXPECT_EQ(c.max(-2.5), -2.5);
  EXPECT_EQ(c.min(0.1), 0.1);
  EXPECT_EQ(c.max(std::int64_t{-7}), -7);
  EXPECT_EQ(c.min(std::numeric_limits<std::int64_t>::max()), std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(c.sum(std::int64_t{1} << 40), std::int64_t{1} << 40);
  EXPECT_TRUE(c.any(true));
  EXPECT_FALSE(c.any(false));
  EXPECT_EQ(c.first(true), 0);
  EXPECT_EQ(c.first(false), -1);
}

TEST(CommSerialTest, BroadcastKeepsTheRootValue) {
  const Comm c;
  std::string s = "ballast";
  c.broadcast(s, 0);
  EXPECT_EQ(s, "ballast");
  std::vector<double> v = {1.0, -0.0, 3.5};
  c.broadcast(v, 0);
  EXPECT_EQ(v, (std::vector<double>{1.0, -0.0, 3.5}));
  std::vector<int> empty;
  c.broadcast(empty, 0);
  EXPECT_TRUE(empty.empty());
  EXPECT_THROW(c.broadcast(s, 1), Error);
}

TEST(CommSerialTest, AllgatherReturnsMine) {
  const Comm c;
  const std::vector<std::int64_t> mine = {4, 5, 6};
  EXPECT_EQ(c.allgather(std::span<const std::int64_t>(mine)), mine);
  EXPECT_TRUE(c.allgather(std::span<const int>()).empty());
}

TEST(CommSerialTest, ExchangeToSelfIsACopy) {
  const Comm c;
  const std::vector<std::vector<int>> out = {{3, 1, 2}};
  EXPECT_EQ(c.exchange(out), out);
  const std::vector<std::vector<int>> none = {{}};
  EXPECT_EQ(c.exchange(none), none);
}

TEST(CommSerialTest, ExchangeNeedsOneListPerRank) {
  const Comm c;
  for (std::size_t n : {0, 2}) {
    const std::vector<std::vector<int>> out(n);
    try {
      c.exchange(out);
      ADD_FAILURE() << "exchange with " << n << " lists on 1 rank did not throw";
    } catch (const Error &e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("Comm::exchange"), std::string::npos) << what;
      EXPECT_NE(what.find(std::to_string(n) + " lists"), std::string::npos) << what;
      EXPECT_NE(what.find("size 1"), std::string::npos) << what;
    }
  }
}

TEST(CommSerialTest, WorldWithoutEnvironmentThrows) {
  // MPI_Initialized is the one call allowed before MPI_Init: world() must say what is missing.
  try {
    (void)Comm::world();
    ADD_FAILURE() << "Comm::world() without an Environment did not throw";
  } catch (const Error &e) {
    EXPECT_NE(std::string(e.what()).find("Environment"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace polydem::parallel
