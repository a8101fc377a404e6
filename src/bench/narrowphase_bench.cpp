#include "polydem/bench/narrowphase_bench.hpp"

#include "polydem/core/error.hpp"

namespace polydem::bench {

NarrowphaseBenchResult run_narrowphase_bench(const NarrowphaseBenchOptions &) {
  POLYDEM_VERIFY(false, "TEMPORARY: narrowphase bench not written yet");
  return {};
}

} // namespace polydem::bench
