#include "run_parts.hpp"

#include <fmt/format.h>

#include "polydem/core/timer.hpp"
#include "polydem/io/final_writer.hpp"
#include "run_report.hpp"
#include "snapshots.hpp"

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

std::optional<io::SeriesWriter> open_series(const World &w, const io::RunConfig &cfg, const std::filesystem::path &dir,
                                            std::optional<io::SleeperInfo> sleeper, const io::Checkpoint *resumed) {
  std::optional<io::SeriesWriter> s;
  if (!w.comm().root()) return s;
  std::optional<io::SeriesWriter::Continue> from;
  if (resumed)
    from = io::SeriesWriter::Continue{static_cast<std::int64_t>(resumed->scalar("series.rows")),
                                      static_cast<std::int64_t>(resumed->scalar("series.cycles"))};
  s.emplace((dir / "series.h5").string(), cfg.output.probes, cfg.resolved, sleeper, from);
  return s;
}

int run_steps(World &w, std::int64_t end_step, const std::filesystem::path &dir, const StepLoop &loop) {
  const io::RunConfig &cfg = loop.cfg;
  RunLog &log = loop.log;
  Checkpointer &ckpt = loop.checkpoints;
  Cadence cadence(cfg.output);
  Snapshots snapshots(w, cfg.output.snapshot_every, dir, loop.resumed);
  if (loop.resumed) {
    cadence.set_next(loop.resumed->scalar("series.next"));
    ckpt.set_next_time(loop.resumed->scalar("checkpoint.next_time"));
  }
  Stopwatch wall;
  double output_seconds = 0, next_thermo = cfg.output.thermo_seconds;
  const std::int64_t first_step = w.steps();
  const auto write_series = [&] {
    Stopwatch t;
    const io::SeriesRecord row = loop.series_row(); // collective
    if (loop.series) loop.series->append(row);
    output_seconds += t.lap();
  };
  // The run's own numbers and the driver's, for a checkpoint (rank 0's are the ones written).
  const auto state = [&] {
    Scalars s = loop.driver_state ? loop.driver_state() : Scalars{};
    s.emplace_back("series.next", cadence.next());
    s.emplace_back("series.rows", loop.series ? loop.series->size() : 0);
    s.emplace_back("series.cycles", loop.series ? loop.series->cycles() : 0);
    snapshots.save(s);
    return s;
  };
  // Whether a thermo line is due: rank 0's clock decides, every 64 steps (a collective).
  const auto thermo_due = [&](std::int64_t s) {
    return s % 64 == 0 && w.comm().any(w.comm().root() && wall.elapsed() >= next_thermo);
  };
  if (!loop.resumed && (cadence.due(w) || loop.first_row_always)) write_series();
  if (!loop.resumed) snapshots.maybe(w);
  print_thermo_header(log);
  if (!loop.resumed) print_thermo(log, w, first_step, end_step, wall.elapsed()); // (resumed: no forces yet)
  while (w.steps() < end_step) {
    try {
      w.step();
    } catch (const Unstable &e) {
      log.line(fmt::format("polydem: error: {}", e.what()));
      log.line(fmt::format("{}; no final.h5 was written", loop.kept));
      print_phase_table(log, w, first_step, output_seconds + ckpt.seconds(), wall.elapsed());
      return 2;
    }
    if (loop.after_step) loop.after_step();
    if (cadence.due(w) || w.steps() == end_step) write_series();
    {
      Stopwatch t;
      snapshots.maybe(w);
      output_seconds += t.lap();
    }
    const Due due = ckpt.due(w);
    if (due != Due::No && w.steps() < end_step) ckpt.write(w, state(), log);
    if (due == Due::Stop && w.steps() < end_step) {
      print_thermo(log, w, first_step, end_step, wall.elapsed());
      log.line(fmt::format("stopped at step {} (t = {:.6g} s): {}; continue with `polydem restart {}`", w.steps(),
                           w.time(), ckpt.stop_reason(), dir.string()));
      print_phase_table(log, w, first_step, output_seconds + ckpt.seconds(), wall.elapsed());
      return 3;
    }
    if (thermo_due(w.steps())) {
      print_thermo(log, w, first_step, end_step, wall.elapsed());
      next_thermo = wall.elapsed() + cfg.output.thermo_seconds;
    }
  }
  print_thermo(log, w, first_step, end_step, wall.elapsed());
  ckpt.write(w, state(), log); // the last one: a finished run can be extended (restart --until)
  if (loop.series) loop.series->close();
  {
    Stopwatch t;
    io::write_final(w.comm(), (dir / "final.h5").string(), w.store(), w.time(), w.steps(), cfg.resolved);
    output_seconds += t.lap();
  }
  print_phase_table(log, w, first_step, output_seconds + ckpt.seconds(), wall.elapsed());
  log.line(fmt::format("checkpoints: {:.2f} s in all ({:.2f} % of the run)", ckpt.seconds(),
                       100 * ckpt.seconds() / std::max(wall.elapsed(), 1e-9)));
  log.line(loop.results);
  return 0;
}

} // namespace polydem::sim::detail
