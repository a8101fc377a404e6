#pragma once
// The narrow-phase benchmark behind `polydem bench narrowphase` and tests/bench: ns per pair for
// the reference and the fast detector on ballast-like Voronoi shapes, for pairs whose bounding
// spheres overlap but whose cores are apart, and for touching pairs. Each pair is revisited after
// a small random motion, as in a running simulation, so per-pair caches count.

#include <cstdint>

namespace polydem::bench {

struct NarrowphaseBenchOptions {
  int pairs = 2000;        ///< distinct pairs per category
  int revisits = 50;       ///< visits per pair (each after a small random motion)
  std::uint64_t seed = 7;
};

struct NarrowphaseBenchResult {
  double reference_apart_ns = 0, fast_apart_ns = 0;
  double reference_touching_ns = 0, fast_touching_ns = 0;
  double vertices = 0; ///< mean core vertices of the shapes used
  double contacts_per_touching_pair = 0;
};

NarrowphaseBenchResult run_narrowphase_bench(const NarrowphaseBenchOptions &opt);

} // namespace polydem::bench
