#include "polydem/sim/run.hpp"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "polydem/core/timer.hpp"
#include "polydem/io/final_writer.hpp"
#include "polydem/io/series_writer.hpp"
#include "polydem/sim/setup.hpp"
#include "run_log.hpp"
#include "run_report.hpp"

namespace polydem::sim {

namespace {

io::SeriesRecord record_of(const World &w, const std::vector<Gid> &probes) {
  io::SeriesRecord r;
  r.step = w.steps();
  r.time = w.time();
  r.n_contacts = w.contacts();
  r.ke_trans = w.kinetic_translational();
  r.ke_rot = w.kinetic_rotational();
  r.max_overlap = w.max_overlap();
  const particles::ParticleStore &s = w.store();
  for (const Gid g : probes) {
    const int i = s.index_of(g);
    r.probes.push_back({g, s.x[i], s.q[i], s.v[i], s.omega[i], s.force[i], s.torque[i]});
  }
  return r;
}

/// Decides when the series is written: every n steps, or each time t passes a multiple of T.
class Cadence {
public:
  explicit Cadence(const io::OutputSpec &o) : every_steps_(o.every_steps), every_time_(o.every_time) {}
  bool due(const World &w) {
    if (every_steps_ > 0) return w.steps() % every_steps_ == 0;
    if (!(every_time_ > 0)) return false;
    if (w.time() + 1e-9 * w.options().dt < next_) return false;
    while (next_ <= w.time() + 1e-9 * w.options().dt) next_ += every_time_;
    return true;
  }

private:
  std::int64_t every_steps_;
  Real every_time_, next_ = 0;
};

std::string output_dir(const RunOptions &opt) {
  if (!opt.out_dir.empty()) return opt.out_dir;
  return (std::filesystem::path("out") / std::filesystem::path(opt.deck).stem()).string();
}

} // namespace

int run_deck(const RunOptions &opt, std::ostream &console) {
  // Everything that can be wrong with the input is found before anything is written.
  const io::RunConfig cfg = io::read_run_config(opt.deck, opt.overrides);
  Setup setup = build_setup(cfg);
  World &w = *setup.world;
  const std::filesystem::path dir = output_dir(opt);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  POLYDEM_VERIFY(!ec, fmt::format("cannot create the output directory {}: {}", dir.string(), ec.message()));

  RunLog log(console, (dir / "log.txt").string());
  print_banner(log, opt, cfg, setup, dir.string());
  io::SeriesWriter series((dir / "series.h5").string(), cfg.output.probes, cfg.resolved);
  Cadence cadence(cfg.output);
  Stopwatch wall;
  double output_seconds = 0, next_thermo = cfg.output.thermo_seconds;
  const auto write_series = [&] {
    Stopwatch t;
    series.append(record_of(w, cfg.output.probes));
    output_seconds += t.lap();
  };
  if (cadence.due(w)) write_series();
  print_thermo_header(log);
  print_thermo(log, w, setup.steps, wall.elapsed());
  for (std::int64_t s = 0; s < setup.steps; ++s) {
    try {
      w.step();
    } catch (const Unstable &e) {
      log.line(fmt::format("polydem: error: {}", e.what()));
      log.line(fmt::format("the series ({} records) is kept in {}; no final.h5 was written", series.size(),
                           (dir / "series.h5").string()));
      print_phase_table(log, w, output_seconds, wall.elapsed());
      return 2;
    }
    if (cadence.due(w) || s + 1 == setup.steps) write_series();
    if (wall.elapsed() >= next_thermo) {
      print_thermo(log, w, setup.steps, wall.elapsed());
      next_thermo = wall.elapsed() + cfg.output.thermo_seconds;
    }
  }
  print_thermo(log, w, setup.steps, wall.elapsed());
  series.close();
  {
    Stopwatch t;
    io::write_final((dir / "final.h5").string(), w.store(), w.time(), w.steps(), cfg.resolved);
    output_seconds += t.lap();
  }
  print_phase_table(log, w, output_seconds, wall.elapsed());
  log.line(fmt::format("results in {}/ (series.h5, final.h5, log.txt)", dir.string()));
  return 0;
}

} // namespace polydem::sim
