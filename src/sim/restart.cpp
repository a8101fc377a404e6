// `polydem restart`: the newest valid checkpoint, its deck, and the driver of its kind continued
// from it (drivers.hpp, checkpointing.hpp).

#include <cmath>

#include <fmt/format.h>

#include "drivers.hpp"
#include "polydem/sim/run.hpp"

namespace polydem::sim {

namespace detail {

std::int64_t end_step(const RunOptions &opt, const Resume *resume, Real dt, std::int64_t deck_end) {
  if (!(opt.until > 0)) return deck_end;
  const auto end = static_cast<std::int64_t>(std::ceil(opt.until / dt - 1e-9));
  if (resume && end <= resume->checkpoint.step)
    throw CollectiveError(fmt::format("--until {:g}: the checkpoint {} is already at t = {:.6g} s (step {})", opt.until,
                                      resume->path, resume->checkpoint.time, resume->checkpoint.step));
  return end;
}

void log_resume(RunLog &log, const Resume &r, std::int64_t end) {
  const io::Checkpoint &c = r.checkpoint;
  log.line(fmt::format("restart    from {} (step {}, t = {:.6g} s, written on {} rank{}), to step {}", r.path, c.step,
                       c.time, c.ranks, c.ranks == 1 ? "" : "s", end));
}

} // namespace detail

int restart_run(const RunOptions &opt, std::ostream &console) {
  std::vector<std::string> rejected;
  detail::Resume resume = detail::find_resume(opt, rejected);
  const io::Checkpoint &c = resume.checkpoint;
  if (!opt.ranks_any && c.ranks != opt.comm.size())
    throw CollectiveError(fmt::format("restart: {} was written on {} rank{}, this restart runs on {}: add --ranks-any "
                                      "to continue on another number of ranks (the trajectory is the same bit for "
                                      "bit)",
                                      resume.path, c.ranks, c.ranks == 1 ? "" : "s", opt.comm.size()));
  if (opt.comm.root())
    for (const std::string &m : rejected) console << "polydem: warning: skipping an unusable checkpoint: " << m << '\n';
  const io::RunConfig cfg = collectively([&] { return io::read_run_config_text(resume.path + " (deck)", c.deck); });
  if (cfg.resolved != c.deck)
    throw CollectiveError(fmt::format("restart: the deck stored in {} does not read back to the same text (was it "
                                      "written by another polydem version?)",
                                      resume.path));
  RunOptions o = opt;
  o.deck = cfg.file;
  if (c.kind == "ballast") {
    if (!cfg.ballast)
      throw CollectiveError(fmt::format("restart: {} is a ballast checkpoint without a [ballast] deck", resume.path));
    return detail::run_ballast_bed(o, cfg, &resume, console);
  }
  if (c.kind != "run") throw CollectiveError(fmt::format("restart: {} has an unknown kind '{}'", resume.path, c.kind));
  return detail::run_plain(o, cfg, &resume, console);
}

} // namespace polydem::sim
