#pragma once
// The narrow-phase benchmark behind `polydem bench narrowphase` and tests/bench: ns per pair for
// the reference and the fast detector on ballast-like Voronoi shapes (15–30 core vertices), for
// (a) pairs whose bounding spheres overlap but whose cores are farther apart than r_A + r_B, and
// (b) touching pairs (core distance 0.9–0.999 × (r_A + r_B): a DEM-like overlap), and, for
// reference, (c) deep pairs (core distance 0.3–0.95 × (r_A + r_B)). Each pair is revisited after a small random motion,
// as in a running simulation (every pair once per step, the steps in turn), so per-pair caches count.

#include <cstdint>
#include <memory>
#include <vector>

#include "polydem/contact/detector.hpp"
#include "polydem/contact/packed_core.hpp"

namespace polydem::bench {

struct NarrowphaseBenchOptions {
  int pairs = 2000;  ///< distinct pairs per category
  int revisits = 50; ///< visits per pair (each after a small random motion)
  std::uint64_t seed = 7;
};

struct NarrowphaseBenchResult {
  double reference_apart_ns = 0, fast_apart_ns = 0;
  double reference_touching_ns = 0, fast_touching_ns = 0;
  double vertices = 0; ///< mean core vertices of the shapes used
  double contacts_per_touching_pair = 0;
  double reference_deep_ns = 0, fast_deep_ns = 0;
};

enum class PairCategory { Apart, Touching, Deep };

/// Pairs of one category with their precomputed poses for every visit.
class NarrowphaseWorkload {
public:
  NarrowphaseWorkload(const NarrowphaseBenchOptions &opt, PairCategory category);
  ~NarrowphaseWorkload();
  NarrowphaseWorkload(const NarrowphaseWorkload &) = delete;
  NarrowphaseWorkload &operator=(const NarrowphaseWorkload &) = delete;

  /// One simulated step: every pair once, at visit `visit`; returns the contacts found.
  long step_reference(int visit);
  long step_fast(int visit);
  int pairs() const { return static_cast<int>(pairs_.size()); }
  int visits() const { return visits_; }
  double mean_vertices() const;

private:
  struct Pair {
    int a, b;
    contact::Pose pa;
    std::vector<contact::Pose> pb; ///< one per visit
    contact::PairCache cache;
  };
  std::vector<std::unique_ptr<contact::PackedCore>> cores_;
  std::vector<contact::CoreView> views_;
  std::vector<Pair> pairs_;
  contact::PairListStore lists_;
  int visits_ = 0;
  std::vector<contact::FeatureContact> buffer_;
};

NarrowphaseBenchResult run_narrowphase_bench(const NarrowphaseBenchOptions &opt);

} // namespace polydem::bench
