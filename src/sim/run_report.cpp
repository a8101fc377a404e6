#include "run_report.hpp"

#include <algorithm>
#include <sstream>

#include <fmt/format.h>

namespace polydem::sim {

namespace {

std::string axes(const std::array<bool, 3> &p) {
  std::string s;
  for (int a = 0; a < 3; ++a)
    if (p[a]) s += "xyz"[a];
  return s.empty() ? "none" : s;
}

std::int64_t free_bodies(const World &w) {
  std::int64_t n = 0;
  for (int i = 0; i < w.store().n_owned(); ++i)
    n += integration::motion_of(w.store().flags[i]) == integration::Motion::Free;
  return w.comm().sum(n);
}

} // namespace

void print_banner(RunLog &log, const RunOptions &opt, const io::RunConfig &cfg, const Setup &setup,
                  const std::string &dir) {
  const World &w = *setup.world;
  const TimeStepReport &ts = setup.time_step;
  log.line(fmt::format("{} — run {}", opt.version, cfg.file));
  log.line(fmt::format("particles  {} ({} free), {} shape templates, {} materials, {} walls", w.bodies(),
                       free_bodies(w), w.num_shapes(), setup.material_names.size(), w.walls().size()));
  if (!w.comm().serial())
    log.line(fmt::format("ranks      {} ({} partition of {} cells, max/mean cost {:.3f})", w.comm().size(),
                         domain::to_string(w.options().domain.partitioner), w.cells(), w.imbalance()));
  const Box &b = w.options().box;
  log.line(fmt::format("domain     [{:g}, {:g}] x [{:g}, {:g}] x [{:g}, {:g}] m, periodic: {}", b.lo.x, b.hi.x, b.lo.y,
                       b.hi.y, b.lo.z, b.hi.z, axes(b.periodic)));
  log.line(fmt::format("time step  dt = {:.4g} s = {:.3g} x critical {:.4g} s (Rayleigh {:.4g} s, Hertz {:.4g} s)",
                       ts.dt, ts.dt / ts.critical, ts.critical, ts.rayleigh, ts.hertz));
  if (ts.above_critical)
    log.line(fmt::format("WARNING: the explicit time step {:.4g} s exceeds the critical step {:.4g} s; the run may "
                         "go unstable",
                         ts.dt, ts.critical));
  log.line(fmt::format("run        {} steps to t = {:.6g} s; Verlet skin {:.4g} m; detector {}", setup.steps,
                       setup.steps * ts.dt, w.options().skin, w.options().reference_detector ? "reference" : "fast"));
  log.line(fmt::format("output     {}/ (series every {}, {} probes)", dir,
                       cfg.output.every_steps > 0 ? fmt::format("{} steps", cfg.output.every_steps)
                                                  : fmt::format("{:g} s", cfg.output.every_time),
                       cfg.output.probes.size()));
  log.line("---- resolved deck ----");
  std::istringstream deck(cfg.resolved);
  for (std::string l; std::getline(deck, l);) log.line(l);
  log.line("-----------------------");
}

void print_thermo_header(RunLog &log) {
  log.line(fmt::format("{:>10} {:>12} {:>6} {:>9} {:>9} {:>8} {:>11} {:>11} {:>8}", "step", "t (s)", "done", "steps/s",
                       "ETA", "contacts", "KE_t (J)", "KE_r (J)", "max d/r"));
}

void print_thermo(RunLog &log, const World &w, std::int64_t first_step, std::int64_t total_steps, double wall_seconds) {
  const double rate = wall_seconds > 0 ? static_cast<double>(w.steps() - first_step) / wall_seconds : 0;
  const double eta = rate > 0 ? static_cast<double>(total_steps - w.steps()) / rate : 0;
  log.line(fmt::format("{:>10} {:>12.6g} {:>5.1f}% {:>9.0f} {:>9} {:>8} {:>11.4e} {:>11.4e} {:>8.3f}", w.steps(),
                       w.time(), total_steps > 0 ? 100.0 * static_cast<double>(w.steps()) / total_steps : 100.0, rate,
                       clock_time(eta), w.contacts(), w.kinetic_translational(), w.kinetic_rotational(),
                       w.max_overlap_ratio()));
}

void print_phase_table(RunLog &log, const World &w, std::int64_t first_step, double output_seconds,
                       double wall_seconds) {
  const parallel::Comm &c = w.comm();
  const int ranks = c.size();
  log.line(ranks == 1 ? "phase times (1 rank: min = avg = max)"
                      : fmt::format("phase times over {} ranks (s: min / avg / max; % and us/step of the max)", ranks));
  log.line(fmt::format("  {:<14} {:>10} {:>7} {:>12}", "phase", "s", "%", "us/step"));
  // The times are this process's: per step of the steps it ran (a restart's, not the whole run's).
  const double steps = std::max<double>(1, static_cast<double>(w.steps() - first_step));
  const auto row = [&](const std::string &name, double mine) {
    const std::vector<double> all = c.allgather<double>(std::span<const double>(&mine, 1));
    const double lo = *std::min_element(all.begin(), all.end()), hi = *std::max_element(all.begin(), all.end());
    double sum = 0;
    for (const double x : all) sum += x;
    const std::string s =
        ranks == 1 ? fmt::format("{:>10.3f}", hi) : fmt::format("{:.3f} / {:.3f} / {:.3f}", lo, sum / ranks, hi);
    log.line(fmt::format("  {:<14} {:>10} {:>6.1f}% {:>12.2f}", name, s, wall_seconds > 0 ? 100 * hi / wall_seconds : 0,
                         1e6 * hi / steps));
  };
  double accounted = output_seconds;
  for (int p = 0; p < static_cast<int>(Phase::Count); ++p) {
    row(to_string(static_cast<Phase>(p)), w.times()[p]);
    accounted += w.times()[p];
  }
  row("output", output_seconds);
  row("other", std::max(0.0, wall_seconds - accounted));
  row("total", wall_seconds);
  const double particle_steps = steps * static_cast<double>(w.bodies());
  log.line(fmt::format("  {:.4g} particle-steps/s, {} neighbour-list builds",
                       wall_seconds > 0 ? particle_steps / wall_seconds : 0, w.neighbour_builds()));
  const World::HaloStats h = w.halo_stats(); // collective
  if (ranks > 1)
    log.line(fmt::format("  domain: {} partitions made, max/mean cost {:.3f}; per step {} ghosts from other ranks, "
                         "{} messages, {:.1f} kB",
                         w.partitions(), w.imbalance(), h.ghosts, h.messages, h.bytes / 1e3));
}

} // namespace polydem::sim
