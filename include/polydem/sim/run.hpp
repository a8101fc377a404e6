#pragma once
// `polydem run DECK [--set key=value]... [-o DIR]`: reads and checks the deck and builds the
// World before anything is written, then runs it, printing (and logging to DIR/log.txt) a
// banner, thermo lines and an end-of-run table of phase times, and writing DIR/series.h5 (at the
// deck's cadence, flushed each time) and DIR/final.h5 (docs/output.md).

#include <iosfwd>
#include <string>
#include <vector>

#include "polydem/parallel/comm.hpp"

namespace polydem::sim {

struct RunOptions {
  std::string deck;
  std::vector<std::string> overrides;
  std::string out_dir; ///< empty: out/<deck name without extension>
  std::string version; ///< "polydem X.Y.Z (git hash)" for the banner
  std::string packing; ///< a ballast deck's packing.h5 (empty: pack first)
  parallel::Comm comm; ///< the ranks the run is shared among (serial by default); rank 0 writes the files
  /// > 0: checkpoint and stop (exit code 3) this many seconds after the start, less a margin.
  double walltime = 0;
  // `polydem restart` (deck, overrides and packing then come from the checkpoint):
  std::string restart;    ///< a run's output directory (its newest valid checkpoint) or a checkpoint file
  double until = 0;       ///< > 0: run to this simulated time instead of the deck's end (s)
  bool ranks_any = false; ///< allow another number of ranks than the checkpoint was written on
};

/// Exit codes of run_deck and restart_run.
enum ExitCode { Completed = 0, BecameUnstable = 2, StoppedWithCheckpoint = 3 };

/// 0 when the run completed; 2 when it became unstable (the diagnostic is printed and logged,
/// the series written so far is kept, no final.h5); 3 when it stopped early on SIGTERM, SIGUSR1
/// or --walltime after writing a checkpoint. Bad input throws polydem::Error, writing nothing.
int run_deck(const RunOptions &opt, std::ostream &console);

/// `polydem restart DIR|CKPT [--until T] [--ranks-any] [--walltime HH:MM:SS]`: continues the
/// run from opt.restart's newest valid checkpoint (naming each unusable newer one), appending to
/// its log, series.h5 and cycles.csv; bitwise the run that was not interrupted, on any number of
/// ranks. Exit codes as run_deck.
int restart_run(const RunOptions &opt, std::ostream &console);

} // namespace polydem::sim
