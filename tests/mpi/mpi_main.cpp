// The main of every MPI test (tools/cmake/PolydemModule.cmake polydem_mpi_test): one
// parallel::Environment, gtest's usual output on rank 0 only, each failure on another rank printed
// with its rank, and a non-zero exit status on every rank when a test failed on any rank.
// Tests must make the same collective calls on every rank whatever they assert, or they hang.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>

#include "polydem/parallel/comm.hpp"

namespace {

/// Replaces gtest's printer on ranks other than 0: prints failures only, naming the rank.
class RankFailurePrinter : public ::testing::EmptyTestEventListener {
public:
  explicit RankFailurePrinter(int rank) : rank_(rank) {}
  void OnTestPartResult(const ::testing::TestPartResult &result) override {
    if (!result.failed()) return;
    std::fprintf(stderr, "[rank %d] %s:%d: Failure\n%s\n", rank_, result.file_name() ? result.file_name() : "?",
                 result.line_number(), result.message());
  }

private:
  int rank_;
};

} // namespace

// No try/catch: an exception escaping here (from the Environment) terminates this rank without
// MPI_Finalize, and mpiexec then ends the whole job instead of leaving the other ranks waiting.
int main(int argc, char **argv) {
  polydem::parallel::Environment environment(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  const polydem::parallel::Comm world = polydem::parallel::Comm::world();
  if (!world.root()) {
    ::testing::TestEventListeners &listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
    listeners.Append(new RankFailurePrinter(world.rank()));
  }
  const bool failed_here = RUN_ALL_TESTS() != 0;
  const std::int64_t failed_ranks = world.sum(std::int64_t{failed_here});
  const int first_failed = world.first(failed_here);
  if (world.root() && failed_ranks > 0)
    std::fprintf(stderr, "FAILED on %lld of %d ranks (lowest: rank %d)\n", static_cast<long long>(failed_ranks),
                 world.size(), first_failed);
  return failed_ranks > 0 ? 1 : 0;
}
