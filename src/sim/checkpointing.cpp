#include "checkpointing.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <csignal>

#include <fmt/format.h>

#include "agreed.hpp"
#include "polydem/core/timer.hpp"
#include "stop_signals.hpp"

namespace polydem::sim::detail {

namespace fs = std::filesystem;

namespace {

std::string step_tag(std::int64_t step) { return fmt::format("{:012d}", step); }

fs::path series_copy(const fs::path &dir, std::int64_t step) { return dir / ("series_" + step_tag(step) + ".h5"); }
fs::path cycles_copy(const fs::path &dir, std::int64_t step) { return dir / ("cycles_" + step_tag(step) + ".csv"); }

/// The checkpoints in `dir`, oldest first (their names sort by step).
std::vector<fs::path> checkpoints_in(const fs::path &dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const fs::directory_entry &e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.starts_with("ckpt_") && name.ends_with(".h5")) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// Seconds since the process started (the clock --walltime counts on).
double process_seconds() {
  static const Stopwatch since_start;
  return since_start.elapsed();
}
[[maybe_unused]] const double started = process_seconds(); // starts the clock at load time

std::vector<io::PackedTemplate> templates_of(const World &w) {
  std::vector<io::PackedTemplate> out;
  for (int t = 0; t < w.num_shapes(); ++t) {
    const geometry::ShapeTemplate &s = w.shape(t);
    out.push_back({s.name, s.radius, s.core.vertices});
  }
  return out;
}

bool same_bits(Real a, Real b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

} // namespace

fs::path checkpoint_dir(const fs::path &out) { return out / "checkpoints"; }

Checkpointer::Checkpointer(const io::RunConfig &cfg, const RunOptions &opt, fs::path out, std::string kind,
                           std::string packing, bool resumed)
    : cfg_(cfg), opt_(opt), out_(std::move(out)), dir_(checkpoint_dir(out_)), kind_(std::move(kind)),
      packing_(std::move(packing)) {
  next_time_ = cfg.checkpoint.every_time;
  next_clock_ = process_seconds() + 60 * cfg.checkpoint.every_minutes;
  install_stop_signals();
  agreed(opt.comm, [&] {
    std::error_code ec;
    if (!resumed && fs::exists(dir_, ec)) {
      fs::remove_all(dir_, ec);
      POLYDEM_VERIFY(!ec,
                     fmt::format("cannot remove the earlier run's checkpoints in {}: {}", dir_.string(), ec.message()));
    }
    fs::create_directories(dir_, ec);
    POLYDEM_VERIFY(!ec, fmt::format("cannot create the checkpoint directory {}: {}", dir_.string(), ec.message()));
  });
}

Due Checkpointer::due(const World &w) {
  Due d = Due::No;
  const Real every = cfg_.checkpoint.every_time, eps = 1e-9 * w.options().dt;
  if (every > 0 && w.time() + eps >= next_time_) {
    while (next_time_ <= w.time() + eps) next_time_ += every;
    d = Due::Checkpoint;
  }
  if (w.steps() % 16 != 0) return d;
  const parallel::Comm &c = opt_.comm;
  std::int64_t code = stop_signal() ? 2 : 0;
  if (c.root()) {
    const double now = process_seconds();
    if (cfg_.checkpoint.every_minutes > 0 && now >= next_clock_) {
      code = std::max<std::int64_t>(code, 1);
      next_clock_ = now + 60 * cfg_.checkpoint.every_minutes;
    }
    // Stop early enough to write the checkpoint and exit: 2 % of the limit plus three times the
    // longest checkpoint so far (at least 1 s).
    const double margin = 0.02 * opt_.walltime + 3 * std::max(longest_, 1.0);
    if (opt_.walltime > 0 && now >= opt_.walltime - margin) code = 3;
  }
  code = c.max(code);
  if (code >= 2) {
    signal_ = static_cast<int>(c.max(std::int64_t{stop_signal()}));
    walltime_hit_ = code == 3;
    return Due::Stop;
  }
  return code == 1 ? Due::Checkpoint : d;
}

std::string Checkpointer::stop_reason() const {
  if (walltime_hit_) return fmt::format("the --walltime limit ({}) is near", clock_time(opt_.walltime));
  return signal_ == SIGTERM ? "SIGTERM received" : signal_ == SIGUSR1 ? "SIGUSR1 received" : "stop requested";
}

void Checkpointer::write(const World &w, const Scalars &driver, RunLog &log) {
  Stopwatch clock;
  const parallel::Comm &c = opt_.comm;
  const std::int64_t step = w.steps();
  // The outputs as they are now, before the checkpoint that refers to them is published.
  agreed(c, [&] {
    const fs::path series = out_ / "series.h5", cycles = out_ / "cycles.csv", packing = dir_ / "packing.h5";
    io::copy_published(series.string(), series_copy(dir_, step).string());
    if (fs::exists(cycles)) io::copy_published(cycles.string(), cycles_copy(dir_, step).string());
    if (!packing_.empty() && !fs::exists(packing)) io::copy_published(packing_, packing.string());
  });
  io::Checkpoint k;
  k.version = opt_.version;
  k.deck = cfg_.resolved;
  k.kind = kind_;
  k.time = w.time();
  k.step = step;
  const DynamicState s = w.local_state();
  const particles::ParticleStore &st = w.store();
  for (const DynamicState::Body &b : s.bodies) {
    const int i = st.index_of(b.gid);
    k.bodies.push_back(
        {b.gid, st.shape[i], st.scale[i], st.mass[i], b.x, b.q, b.v, b.omega, b.force, b.torque, b.x_at_build});
  }
  k.contacts = s.contacts;
  k.wall_points = s.wall_points;
  k.wall_points_at_build = s.wall_points_at_build;
  k.templates = templates_of(w);
  k.scalars = driver;
  k.scalars.emplace_back("checkpoint.next_time", next_time_);
  const fs::path path = dir_ / ("ckpt_" + step_tag(step) + ".h5");
  try {
    io::write_checkpoint(c, path.string(), k);
  } catch (const Error &e) {
    throw CollectiveError(e.what()); // the same message on every rank
  }
  agreed(c, [&] { prune(); });
  const double t = clock.elapsed();
  seconds_ += t;
  longest_ = std::max(longest_, t);
  log.line(fmt::format("checkpoint {} (step {}, t = {:.6g} s, {:.2f} s)", path.string(), step, w.time(), t));
}

void Checkpointer::prune() const {
  const std::vector<fs::path> all = checkpoints_in(dir_);
  std::error_code ec;
  for (const fs::directory_entry &e : fs::directory_iterator(dir_, ec))
    if (e.path().extension() == ".tmp") fs::remove(e.path(), ec); // left by a killed write
  const std::size_t keep = static_cast<std::size_t>(cfg_.checkpoint.keep);
  for (std::size_t i = 0; i + keep < all.size(); ++i) {
    const std::string stem = all[i].stem().string(); // ckpt_<step>
    const std::string tag = stem.substr(5);
    fs::remove(all[i], ec);
    fs::remove(dir_ / ("series_" + tag + ".h5"), ec);
    fs::remove(dir_ / ("cycles_" + tag + ".csv"), ec);
  }
}

Resume find_resume(const RunOptions &opt, std::vector<std::string> &rejected) {
  const fs::path given(opt.restart);
  std::vector<fs::path> candidates;
  Resume r;
  std::error_code ec;
  if (fs::is_directory(given, ec)) {
    r.out = given;
    candidates = checkpoints_in(checkpoint_dir(given));
    std::reverse(candidates.begin(), candidates.end()); // newest first
    if (candidates.empty())
      throw CollectiveError(fmt::format("restart {}: no checkpoint in {} (a run writes them there: see [checkpoint])",
                                        given.string(), checkpoint_dir(given).string()));
  } else if (fs::is_regular_file(given, ec)) {
    r.out = given.parent_path().parent_path(); // DIR/checkpoints/ckpt_<step>.h5
    candidates = {given};
  } else {
    throw CollectiveError(fmt::format("restart {}: no such run directory or checkpoint file", given.string()));
  }
  for (const fs::path &p : candidates) {
    try {
      io::Checkpoint c = io::read_checkpoint(p.string());
      const fs::path dir = p.parent_path();
      std::vector<fs::path> needs{series_copy(dir, c.step)};
      if (c.kind == "ballast") needs.insert(needs.end(), {cycles_copy(dir, c.step), dir / "packing.h5"});
      for (const fs::path &need : needs)
        POLYDEM_VERIFY(fs::exists(need),
                       fmt::format("checkpoint '{}': {} beside it is missing", p.string(), need.string()));
      r.checkpoint = std::move(c);
      r.path = p.string();
      break;
    } catch (const Error &e) {
      const std::string head = fmt::format("checkpoint '{}'", p.string());
      const std::string what = e.what();
      rejected.push_back(what.rfind(head, 0) == 0 ? what : fmt::format("{}: {}", head, what));
    }
  }
  if (r.path.empty()) {
    std::string all;
    for (const std::string &m : rejected) all += "\n  " + m;
    throw CollectiveError(fmt::format("restart {}: no valid checkpoint:{}", given.string(), all));
  }
  const io::Checkpoint &c = r.checkpoint;
  r.state.time = c.time;
  r.state.steps = c.step;
  for (const io::CheckpointBody &b : c.bodies)
    r.state.bodies.push_back({b.gid, b.x, b.q, b.v, b.omega, b.force, b.torque, b.x_at_build});
  r.state.wall_points = c.wall_points;
  r.state.wall_points_at_build = c.wall_points_at_build;
  r.state.contacts = c.contacts;
  return r;
}

void check_resumed(const World &w, const io::Checkpoint &c) {
  agreed(
      w.comm(),
      [&] {
        const std::vector<io::PackedTemplate> t = templates_of(w);
        POLYDEM_VERIFY(t.size() == c.templates.size(),
                       fmt::format("the set-up rebuilt from the checkpoint's deck has {} shape templates, the "
                                   "checkpoint {}",
                                   t.size(), c.templates.size()));
        for (std::size_t i = 0; i < t.size(); ++i) {
          bool same = t[i].name == c.templates[i].name && same_bits(t[i].radius, c.templates[i].radius) &&
                      t[i].vertices.size() == c.templates[i].vertices.size();
          for (std::size_t v = 0; same && v < t[i].vertices.size(); ++v)
            for (int a = 0; a < 3; ++a) same = same && same_bits(t[i].vertices[v][a], c.templates[i].vertices[v][a]);
          POLYDEM_VERIFY(same, fmt::format("shape template {} ('{}') rebuilt from the checkpoint's deck differs from "
                                           "the checkpoint's",
                                           i, t[i].name));
        }
        const particles::ParticleStore &s = w.store();
        for (int i = 0; i < s.n_owned(); ++i) {
          const auto it = std::lower_bound(c.bodies.begin(), c.bodies.end(), s.gid[i],
                                           [](const io::CheckpointBody &b, Gid g) { return b.gid < g; });
          POLYDEM_VERIFY(it != c.bodies.end() && it->gid == s.gid[i] && it->shape == s.shape[i] &&
                             same_bits(it->scale, s.scale[i]) && same_bits(it->mass, s.mass[i]),
                         fmt::format("body gid {} rebuilt from the checkpoint's deck differs from the checkpoint's "
                                     "(shape, scale or mass)",
                                     s.gid[i]));
        }
      },
      true);
}

void restore_outputs(const Resume &r) {
  const fs::path dir = fs::path(r.path).parent_path();
  const std::int64_t step = r.checkpoint.step;
  io::copy_published(series_copy(dir, step).string(), (r.out / "series.h5").string());
  if (fs::exists(cycles_copy(dir, step)))
    io::copy_published(cycles_copy(dir, step).string(), (r.out / "cycles.csv").string());
}

} // namespace polydem::sim::detail
