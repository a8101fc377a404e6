#include "polydem/bench/narrowphase_bench.hpp"

#include <chrono>

#include "polydem/bench/pose_pairs.hpp"
#include "polydem/core/error.hpp"
#include "polydem/geometry/voronoi.hpp"

namespace polydem::bench {

namespace {

constexpr int kShapes = 12;
constexpr Real kStep = 2e-4; ///< motion per visit, relative to the size (a DEM step moves little)

/// Target core distance as a multiple of r_A + r_B: apart pairs (bounding spheres overlapping);
/// touching pairs with a DEM-like overlap δ up to 10 % of r_A + r_B (here ≤ 1 % of the size);
/// deep pairs, overlapping by 5–70 % of r_A + r_B (far deeper than a stable DEM run allows).
Real target_factor(PairCategory category, Rng &rng) {
  switch (category) {
  case PairCategory::Apart:
    return uniform(rng, 1.1, 4.0);
  case PairCategory::Touching:
    return uniform(rng, 0.9, 0.999);
  case PairCategory::Deep:
    return uniform(rng, 0.3, 0.95);
  }
  return 1;
}

} // namespace

NarrowphaseWorkload::NarrowphaseWorkload(const NarrowphaseBenchOptions &opt, PairCategory category)
    : visits_(opt.revisits), buffer_(contact::kMaxPairContacts) {
  POLYDEM_VERIFY(opt.pairs >= 1 && opt.revisits >= 1, "narrowphase bench: pairs and revisits must be >= 1");
  geometry::VoronoiOptions vo;
  vo.seed = opt.seed;
  vo.count = kShapes;
  std::vector<Real> bound;
  for (const auto &t : geometry::voronoi_shapes(vo)) {
    cores_.push_back(std::make_unique<contact::PackedCore>(t.core, t.radius));
    bound.push_back(t.bounding_radius);
    views_.push_back(cores_.back()->view());
  }
  Rng rng(opt.seed * 7919 + static_cast<std::uint64_t>(category));
  while (static_cast<int>(pairs_.size()) < opt.pairs) {
    Pair p{static_cast<int>(uniform(rng, 0, kShapes)), static_cast<int>(uniform(rng, 0, kShapes)), {}, {}, {}};
    const contact::CoreView &a = views_[p.a], &b = views_[p.b];
    p.pa = {random_in_ball(rng, 1), random_rotation(rng), 1};
    contact::Pose pb{{0, 0, 0}, random_rotation(rng), 1};
    const Real reach = a.radius + b.radius, extent = bound[p.a] + bound[p.b];
    pb = place_at_distance(a, p.pa, b, pb, {0, 0, 0}, random_unit(rng), reach * target_factor(category, rng), extent);
    if (norm(pb.x - p.pa.x) >= extent) continue; // bounding spheres must overlap
    for (int v = 0; v < opt.revisits; ++v) {
      p.pb.push_back(pb);
      pb = nudge(pb, bound[p.b], kStep, rng);
    }
    pairs_.push_back(std::move(p));
  }
}

NarrowphaseWorkload::~NarrowphaseWorkload() = default;

double NarrowphaseWorkload::mean_vertices() const {
  double n = 0;
  for (const auto &v : views_) n += v.num_vertices;
  return n / static_cast<double>(views_.size());
}

long NarrowphaseWorkload::step_reference(int visit) {
  long found = 0;
  const contact::DetectorOptions opt;
  for (const Pair &p : pairs_) {
    contact::ContactBuffer out{buffer_.data(), contact::kMaxPairContacts};
    contact::detect_reference(views_[p.a], p.pa, views_[p.b], p.pb[visit], opt, out);
    found += out.count;
  }
  return found;
}

long NarrowphaseWorkload::step_fast(int visit) {
  long found = 0;
  const contact::DetectorOptions opt;
  for (Pair &p : pairs_) {
    contact::ContactBuffer out{buffer_.data(), contact::kMaxPairContacts};
    contact::detect_fast(views_[p.a], p.pa, views_[p.b], p.pb[visit], opt, p.cache, lists_, out, 0);
    found += out.count;
  }
  return found;
}

namespace {

/// ns per pair visit over all visits; `contacts` gets the contacts per pair visit.
template <class Step> double time_steps(NarrowphaseWorkload &w, Step step, double &contacts) {
  long found = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int v = 0; v < w.visits(); ++v) found += step(v);
  const auto t1 = std::chrono::steady_clock::now();
  const double visits = static_cast<double>(w.visits()) * w.pairs();
  contacts = static_cast<double>(found) / visits;
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / visits;
}

} // namespace

NarrowphaseBenchResult run_narrowphase_bench(const NarrowphaseBenchOptions &opt) {
  NarrowphaseBenchResult r;
  double contacts = 0, ref_contacts = 0;
  NarrowphaseWorkload apart(opt, PairCategory::Apart), touching(opt, PairCategory::Touching),
      deep(opt, PairCategory::Deep);
  r.vertices = apart.mean_vertices();
  r.reference_apart_ns = time_steps(
      apart, [&](int v) { return apart.step_reference(v); }, contacts);
  r.fast_apart_ns = time_steps(
      apart, [&](int v) { return apart.step_fast(v); }, contacts);
  r.reference_touching_ns = time_steps(
      touching, [&](int v) { return touching.step_reference(v); }, ref_contacts);
  r.fast_touching_ns = time_steps(
      touching, [&](int v) { return touching.step_fast(v); }, contacts);
  POLYDEM_VERIFY(contacts == ref_contacts, "narrowphase bench: fast and reference detectors disagree");
  r.contacts_per_touching_pair = contacts;
  r.reference_deep_ns = time_steps(
      deep, [&](int v) { return deep.step_reference(v); }, ref_contacts);
  r.fast_deep_ns = time_steps(
      deep, [&](int v) { return deep.step_fast(v); }, contacts);
  POLYDEM_VERIFY(contacts == ref_contacts, "narrowphase bench: fast and reference detectors disagree");
  return r;
}

} // namespace polydem::bench
