#pragma once
// The two drivers of `polydem run` with the restart path (private to sim): a plain deck and a
// ballast deck, each either new (resume = null) or continued from a checkpoint.

#include <iosfwd>

#include "checkpointing.hpp"
#include "polydem/io/run_config.hpp"
#include "polydem/sim/run.hpp"

namespace polydem::sim::detail {

int run_plain(const RunOptions &opt, const io::RunConfig &cfg, const Resume *resume, std::ostream &console);
int run_ballast_bed(const RunOptions &opt, const io::RunConfig &cfg, const Resume *resume, std::ostream &console);

/// The step to stop at: with --until T the first step at or past T, else `deck_end`; throws a
/// CollectiveError when a restart is already there.
std::int64_t end_step(const RunOptions &opt, const Resume *resume, Real dt, std::int64_t deck_end);

/// "restart     from CKPT (step N, t = T s, written on P ranks), to step E" (and the rejected
/// newer checkpoints) — the log lines of a restart.
void log_resume(RunLog &log, const Resume &r, std::int64_t end);

} // namespace polydem::sim::detail
