#include "polydem/sim/run.hpp"

#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "agreed.hpp"
#include "drivers.hpp"
#include "polydem/io/series_writer.hpp"
#include "polydem/sim/ballast.hpp"
#include "polydem/sim/setup.hpp"
#include "run_log.hpp"
#include "run_parts.hpp"
#include "run_report.hpp"

namespace polydem::sim {

int run_deck(const RunOptions &opt, std::ostream &console) {
  // Everything that can be wrong with the input is found before anything is written.
  const io::RunConfig cfg = collectively([&] { return io::read_run_config(opt.deck, opt.overrides); });
  if (cfg.ballast) return run_ballast(opt, cfg, console);
  if (!opt.packing.empty())
    throw CollectiveError(
        fmt::format("--packing {}: {} is not a ballast deck (it has no [ballast] table)", opt.packing, opt.deck));
  return detail::run_plain(opt, cfg, nullptr, console);
}

namespace detail {

int run_plain(const RunOptions &opt, const io::RunConfig &cfg, const Resume *resume, std::ostream &console) {
  Setup setup = collectively([&] { return build_setup(cfg, opt.comm, resume ? &resume->state : nullptr); });
  World &w = *setup.world;
  if (resume) check_resumed(w, resume->checkpoint);
  const std::int64_t end = end_step(opt, resume, setup.time_step.dt, setup.steps);
  const std::filesystem::path dir = resume ? resume->out : make_output_dir(opt);

  RunLog log(console, (dir / "log.txt").string(), opt.comm.root(), resume != nullptr);
  print_banner(log, opt, cfg, setup, dir.string());
  if (resume) {
    log_resume(log, *resume, end);
    agreed(opt.comm, [&] { restore_outputs(*resume); });
  }
  const io::Checkpoint *from = resume ? &resume->checkpoint : nullptr;
  std::optional<io::SeriesWriter> series = open_series(w, cfg, dir, std::nullopt, from);
  Checkpointer checkpoints(cfg, opt, dir, "run", "", resume != nullptr);
  const StepLoop loop{cfg,
                      log,
                      series ? &*series : nullptr,
                      [&] { return record_of(w, cfg.output.probes); },
                      {},
                      false,
                      fmt::format("the series written so far is kept in {}", (dir / "series.h5").string()),
                      fmt::format("results in {}/ (series.h5, final.h5, log.txt)", dir.string()),
                      checkpoints,
                      {},
                      from};
  return run_steps(w, end, dir, loop);
}

} // namespace detail

} // namespace polydem::sim
