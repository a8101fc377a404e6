#include "polydem/sim/run.hpp"

#include <filesystem>
#include <optional>

#include <fmt/format.h>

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
  Setup setup = collectively([&] { return build_setup(cfg, opt.comm); });
  World &w = *setup.world;
  const std::filesystem::path dir = detail::make_output_dir(opt);

  RunLog log(console, (dir / "log.txt").string(), opt.comm.root());
  print_banner(log, opt, cfg, setup, dir.string());
  std::optional<io::SeriesWriter> series;
  if (opt.comm.root()) series.emplace((dir / "series.h5").string(), cfg.output.probes, cfg.resolved);
  const detail::StepLoop loop{cfg,
                              log,
                              series ? &*series : nullptr,
                              [&] { return detail::record_of(w, cfg.output.probes); },
                              {},
                              false,
                              fmt::format("the series written so far is kept in {}", (dir / "series.h5").string()),
                              fmt::format("results in {}/ (series.h5, final.h5, log.txt)", dir.string())};
  return detail::run_steps(w, setup.steps, dir, loop);
}

} // namespace polydem::sim
