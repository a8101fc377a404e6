#pragma once
// Checkpoints of a run (private to sim; docs/output.md "Checkpoints"): when they are due, how they
// are written, and how a restart finds the newest valid one and turns it back into a World state.
//
// DIR/checkpoints/ holds ckpt_<step>.h5 (io/checkpoint_file.hpp) and, beside each, the run's
// series and cycles files as they were at that step (series_<step>.h5, cycles_<step>.csv:
// copied before the checkpoint is published, so a valid checkpoint always has them), plus, for a
// ballast run, packing.h5 (the bed the run started from, copied once). A restart continues
// DIR/series.h5 and DIR/cycles.csv from those copies, so rows written after the checkpoint by
// the killed run (or a half-written row) never survive.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "polydem/io/checkpoint_file.hpp"
#include "polydem/io/run_config.hpp"
#include "polydem/sim/run.hpp"
#include "polydem/sim/world.hpp"
#include "run_log.hpp"

namespace polydem::sim::detail {

using Scalars = std::vector<std::pair<std::string, double>>;

std::filesystem::path checkpoint_dir(const std::filesystem::path &out);

/// What the run loop asks after a step.
enum class Due { No, Checkpoint, Stop };

class Checkpointer {
public:
  /// `kind` "run" or "ballast"; `packing` the bed's packing.h5 (ballast) to keep beside the
  /// checkpoints. Creates DIR/checkpoints (rank 0); a new run (not `resumed`) first removes the
  /// checkpoints an earlier run left there, which would otherwise outrank its own.
  Checkpointer(const io::RunConfig &cfg, const RunOptions &opt, std::filesystem::path out, std::string kind,
               std::string packing, bool resumed);
  /// Collective, after every step: a checkpoint is due by simulated time, or (every 16 steps,
  /// rank 0's clock deciding) by the wall clock, or a stop was asked for (SIGTERM / SIGUSR1 on
  /// any rank, or --walltime about to run out): Stop means checkpoint, then stop.
  Due due(const World &w);
  /// Writes the checkpoint of this step (collective), then keeps the newest `keep`.
  void write(const World &w, const Scalars &driver, RunLog &log);
  /// The simulated time of the next checkpoint by time (a driver scalar, restored on restart).
  Real next_time() const { return next_time_; }
  void set_next_time(Real t) { next_time_ = t; }
  double seconds() const { return seconds_; } ///< spent writing checkpoints so far
  std::string stop_reason() const;

private:
  void prune() const;
  const io::RunConfig &cfg_;
  const RunOptions &opt_;
  std::filesystem::path out_, dir_;
  std::string kind_, packing_;
  Real next_time_ = 0;
  double next_clock_ = 0, seconds_ = 0, longest_ = 0;
  int signal_ = 0;
  bool walltime_hit_ = false;
};

/// A checkpoint chosen for a restart and its World state.
struct Resume {
  io::Checkpoint checkpoint;
  std::string path;          ///< the checkpoint file
  std::filesystem::path out; ///< the run's output directory
  DynamicState state;
  std::int64_t end_step = -1; ///< with --until: the step to stop at; −1: the deck's end
};

/// The newest valid checkpoint of opt.restart (a run's output directory, or one checkpoint file),
/// read on every rank. Each unusable newer one is named in `rejected`; none valid is a
/// CollectiveError naming every file tried.
Resume find_resume(const RunOptions &opt, std::vector<std::string> &rejected);

/// After World::restart: the rebuilt set-up has the checkpoint's bodies (shape, scale, mass) and
/// templates, bit for bit; throws CollectiveError naming the first difference (collective).
void check_resumed(const World &w, const io::Checkpoint &c);

/// Puts DIR/series.h5 and DIR/cycles.csv (when the checkpoint has one) back as they were at the
/// checkpoint (rank 0).
void restore_outputs(const Resume &r);

} // namespace polydem::sim::detail
