#pragma once
// Pieces shared by `polydem run`'s drivers (run.cpp, ballast_run.cpp; private to sim): the output
// directory, the series cadence, a series row of the World's state and the step loop.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "checkpointing.hpp"
#include "polydem/io/run_config.hpp"
#include "polydem/io/series_writer.hpp"
#include "polydem/sim/run.hpp"
#include "polydem/sim/world.hpp"
#include "run_log.hpp"

namespace polydem::sim::detail {

/// opt.out_dir, or out/<deck name without extension>; created (throws naming it if it cannot be).
std::filesystem::path make_output_dir(const RunOptions &opt);

/// One series row: step, time, contacts and their census, energies, max overlap, the probes
/// (collective: every rank calls it and gets the row).
io::SeriesRecord record_of(const World &w, const std::vector<Gid> &probes);

/// Decides when the series is written: every n steps, or each time t passes a multiple of T.
class Cadence {
public:
  explicit Cadence(const io::OutputSpec &o) : every_steps_(o.every_steps), every_time_(o.every_time) {}
  bool due(const World &w);
  Real next() const { return next_; } ///< the next time due (every_time), a checkpoint's state
  void set_next(Real t) { next_ = t; }

private:
  std::int64_t every_steps_;
  Real every_time_, next_ = 0;
};

/// The step loop both drivers share. It writes the first series row (always, or at the cadence;
/// not when resumed: the checkpoint's step has its row), then steps to `end_step`, calling
/// after_step() after each step, writing the series row (series_row() at the cadence and after
/// the last step), the snapshots, the checkpoints and the thermo lines. On Unstable it logs the
/// diagnostic and `kept` (what the run leaves behind), prints the phase table and returns 2. On a
/// stop (SIGTERM, SIGUSR1, --walltime) it writes a checkpoint and returns 3. Otherwise it writes a
/// last checkpoint, closes the series, writes DIR/final.h5, prints the phase table and `results`,
/// and returns 0. Every rank runs it; `series` is null on all but rank 0 (series_row,
/// after_step and driver_state are called on every rank: they may be collective).
struct StepLoop {
  const io::RunConfig &cfg;
  RunLog &log;
  io::SeriesWriter *series;
  std::function<io::SeriesRecord()> series_row;
  std::function<void()> after_step;
  bool first_row_always = false;
  std::string kept, results;
  Checkpointer &checkpoints;
  std::function<Scalars()> driver_state;   ///< the driver's own numbers for a checkpoint (may be empty)
  const io::Checkpoint *resumed = nullptr; ///< the checkpoint the run continues from
};
int run_steps(World &w, std::int64_t end_step, const std::filesystem::path &dir, const StepLoop &loop);

/// The series writer of a run: a new DIR/series.h5, or when resumed the one restore_outputs() put
/// back, continued at the checkpoint's rows (rank 0 only; empty elsewhere).
std::optional<io::SeriesWriter> open_series(const World &w, const io::RunConfig &cfg, const std::filesystem::path &dir,
                                            std::optional<io::SleeperInfo> sleeper, const io::Checkpoint *resumed);

} // namespace polydem::sim::detail
