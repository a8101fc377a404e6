#include "run_parts.hpp"

#include <fmt/format.h>

#include "polydem/core/timer.hpp"
#include "polydem/io/final_writer.hpp"
#include "run_report.hpp"

namespace polydem::sim::detail {

std::filesystem::path make_output_dir(const RunOptions &opt) {
  const std::filesystem::path dir = !opt.out_dir.empty()
                                        ? std::filesystem::path(opt.out_dir)
                                        : std::filesystem::path("out") / std::filesystem::path(opt.deck).stem();
  if (!opt.comm.root()) return dir; // rank 0 writes every file
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  POLYDEM_VERIFY(!ec, fmt::format("cannot create the output directory {}: {}", dir.string(), ec.message()));
  return dir;
}

io::SeriesRecord record_of(const World &w, const std::vector<Gid> &probes) {
  io::SeriesRecord r;
  r.step = w.steps();
  r.time = w.time();
  r.n_contacts = w.contacts();
  r.ke_trans = w.kinetic_translational();
  r.ke_rot = w.kinetic_rotational();
  r.max_overlap = w.max_overlap();
  const ContactCensus c = w.census();
  r.census = {c.vertex_edge, c.edge_edge, c.vertex_face, c.face_face, c.coordination};
  for (const Gid g : probes) {
    const particles::Particle p = w.body(g).body;
    r.probes.push_back({g, p.x, p.q, p.v, p.omega, p.force, p.torque});
  }
  return r;
}

bool Cadence::due(const World &w) {
  if (every_steps_ > 0) return w.steps() % every_steps_ == 0;
  if (!(every_time_ > 0)) return false;
  if (w.time() + 1e-9 * w.options().dt < next_) return false;
  while (next_ <= w.time() + 1e-9 * w.options().dt) next_ += every_time_;
  return true;
}

int run_steps(World &w, std::int64_t steps, const std::filesystem::path &dir, const StepLoop &loop) {
  const io::RunConfig &cfg = loop.cfg;
  RunLog &log = loop.log;
  Cadence cadence(cfg.output);
  Stopwatch wall;
  double output_seconds = 0, next_thermo = cfg.output.thermo_seconds;
  const auto write_series = [&] {
    Stopwatch t;
    const io::SeriesRecord row = loop.series_row(); // collective
    if (loop.series) loop.series->append(row);
    output_seconds += t.lap();
  };
  // Whether a thermo line is due: rank 0's clock decides, every 64 steps (a collective).
  const auto thermo_due = [&](std::int64_t s) {
    return s % 64 == 0 && w.comm().any(w.comm().root() && wall.elapsed() >= next_thermo);
  };
  if (cadence.due(w) || loop.first_row_always) write_series();
  print_thermo_header(log);
  print_thermo(log, w, steps, wall.elapsed());
  for (std::int64_t s = 0; s < steps; ++s) {
    try {
      w.step();
    } catch (const Unstable &e) {
      log.line(fmt::format("polydem: error: {}", e.what()));
      log.line(fmt::format("{}; no final.h5 was written", loop.kept));
      print_phase_table(log, w, output_seconds, wall.elapsed());
      return 2;
    }
    if (loop.after_step) loop.after_step();
    if (cadence.due(w) || s + 1 == steps) write_series();
    if (thermo_due(s)) {
      print_thermo(log, w, steps, wall.elapsed());
      next_thermo = wall.elapsed() + cfg.output.thermo_seconds;
    }
  }
  print_thermo(log, w, steps, wall.elapsed());
  if (loop.series) loop.series->close();
  {
    Stopwatch t;
    io::write_final(w.comm(), (dir / "final.h5").string(), w.store(), w.time(), w.steps(), cfg.resolved);
    output_seconds += t.lap();
  }
  print_phase_table(log, w, output_seconds, wall.elapsed());
  log.line(loop.results);
  return 0;
}

} // namespace polydem::sim::detail
