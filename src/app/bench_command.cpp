#include "bench_command.hpp"

#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "json_writer.hpp"
#include "polydem/bench/narrowphase_bench.hpp"
#include "polydem/bench/settle_bench.hpp"
#include "polydem/core/error.hpp"

namespace polydem::app {
namespace {

double speed_up(double reference_ns, double fast_ns) { return fast_ns > 0 ? reference_ns / fast_ns : 0.0; }

void print_table(const bench::NarrowphaseBenchResult &r, const bench::NarrowphaseBenchOptions &opt, std::ostream &out) {
  out << fmt::format("narrow phase: {} pairs per category, {} visits each, seed {}, {:.1f} core vertices on average\n",
                     opt.pairs, opt.revisits, opt.seed, r.vertices);
  out << fmt::format("{:<10} {:>16} {:>16} {:>9}\n", "pairs", "reference ns", "fast ns", "speed-up");
  out << fmt::format("{:<10} {:>16.1f} {:>16.1f} {:>8.2f}x\n", "apart", r.reference_apart_ns, r.fast_apart_ns,
                     speed_up(r.reference_apart_ns, r.fast_apart_ns));
  out << fmt::format("{:<10} {:>16.1f} {:>16.1f} {:>8.2f}x\n", "touching", r.reference_touching_ns, r.fast_touching_ns,
                     speed_up(r.reference_touching_ns, r.fast_touching_ns));
  out << fmt::format("{:<10} {:>16.1f} {:>16.1f} {:>8.2f}x\n", "deep", r.reference_deep_ns, r.fast_deep_ns,
                     speed_up(r.reference_deep_ns, r.fast_deep_ns));
  out << fmt::format("contacts per touching pair: {:.2f}\n", r.contacts_per_touching_pair);
  out << "touching: core distance 0.9-0.999 x (r_A + r_B); deep: 0.3-0.95 x (r_A + r_B)\n";
}

void print_json(const bench::NarrowphaseBenchResult &r, std::ostream &out) {
  JsonWriter w(out);
  w.begin_object();
  w.field("reference_apart_ns", r.reference_apart_ns).field("fast_apart_ns", r.fast_apart_ns);
  w.field("reference_touching_ns", r.reference_touching_ns).field("fast_touching_ns", r.fast_touching_ns);
  w.field("vertices", r.vertices).field("contacts_per_touching_pair", r.contacts_per_touching_pair);
  w.field("reference_deep_ns", r.reference_deep_ns).field("fast_deep_ns", r.fast_deep_ns);
  w.end_object();
  out << '\n';
}

void run_narrowphase(const bench::NarrowphaseBenchOptions &opt, bool json) {
  if (opt.pairs < 1) throw Error(fmt::format("--pairs must be >= 1, got {}", opt.pairs));
  if (opt.revisits < 1) throw Error(fmt::format("--revisits must be >= 1, got {}", opt.revisits));
  const bench::NarrowphaseBenchResult result = bench::run_narrowphase_bench(opt);
  if (json)
    print_json(result, std::cout);
  else
    print_table(result, opt, std::cout);
}

void run_settle(const bench::SettleBenchOptions &opt, bool json) {
  const bench::SettleBenchResult r = bench::run_settle_bench(opt);
  if (json) {
    JsonWriter w(std::cout);
    w.begin_object();
    w.field("particles", r.particles).field("steps", r.steps).field("seconds", r.seconds);
    w.field("particle_steps_per_second", r.particle_steps_per_second);
    w.field("contacts_per_particle", r.contacts_per_particle).field("neighbour_builds", r.neighbour_builds);
    w.key("phase_seconds").begin_object();
    for (size_t p = 0; p < r.phase_seconds.size(); ++p)
      w.field(sim::to_string(static_cast<sim::Phase>(p)), r.phase_seconds[p]);
    w.end_object().end_object();
    std::cout << '\n';
    return;
  }
  std::cout << fmt::format("settling bed: {} Voronoi stones (30 mm), {} timed steps after {} warm-up steps\n",
                           r.particles, r.steps, opt.warmup);
  std::cout << fmt::format("{:.4g} particle-steps/s ({:.3f} s), {:.2f} contacts per particle, {} neighbour builds\n",
                           r.particle_steps_per_second, r.seconds, r.contacts_per_particle, r.neighbour_builds);
  for (size_t p = 0; p < r.phase_seconds.size(); ++p)
    std::cout << fmt::format("  {:<14} {:>8.3f} s {:>6.1f}%  {:>8.1f} ns per particle-step\n",
                             sim::to_string(static_cast<sim::Phase>(p)), r.phase_seconds[p],
                             100 * r.phase_seconds[p] / r.seconds,
                             1e9 * r.phase_seconds[p] / (static_cast<double>(r.particles) * r.steps));
}

/// CLI11 parses "-1" into an unsigned seed by wrapping around; refuse it instead.
std::string reject_negative(const std::string &value) {
  return !value.empty() && value.front() == '-' ? "must be a non-negative integer, got " + value : std::string();
}

} // namespace

void add_bench_command(CLI::App &app) {
  CLI::App *bench_cmd =
      app.add_subcommand("bench", "Micro-benchmarks (timings vary by machine; see docs/performance.md)");
  bench_cmd->require_subcommand(1);
  auto opt = std::make_shared<bench::NarrowphaseBenchOptions>();
  auto json = std::make_shared<bool>(false);
  CLI::App *cmd = bench_cmd->add_subcommand("narrowphase", "ns per pair of the reference and fast narrow phase");
  cmd->add_option("--pairs", opt->pairs, "Distinct pairs per category (>= 1)")->capture_default_str();
  cmd->add_option("--revisits", opt->revisits, "Visits per pair, each after a small random motion (>= 1)")
      ->capture_default_str();
  cmd->add_option("--seed", opt->seed, "Random seed")->check(reject_negative)->capture_default_str();
  cmd->add_flag("--json", *json, "Print one JSON object instead of the table");
  cmd->callback([opt, json] { run_narrowphase(*opt, *json); });

  auto settle = std::make_shared<bench::SettleBenchOptions>();
  CLI::App *bed = bench_cmd->add_subcommand("settle", "particle-steps/s of a settling bed of Voronoi stones");
  bed->add_option("--particles", settle->particles, "Stones (>= 1)")->capture_default_str();
  bed->add_option("--warmup", settle->warmup, "Untimed steps first (>= 0)")->capture_default_str();
  bed->add_option("--steps", settle->steps, "Timed steps (>= 1)")->capture_default_str();
  bed->add_option("--seed", settle->seed, "Random seed")->check(reject_negative)->capture_default_str();
  bed->add_flag("--json", *json, "Print one JSON object instead of the table");
  bed->callback([settle, json] { run_settle(*settle, *json); });
}

} // namespace polydem::app
