// The ballast box's loading run (docs/ballast.md §5–6): the bed from a packing, the sleeper on top
// (a big body moving along z, spanning the periodic width as an endless prism), the load ramp,
// settling and harmonic load, online per-cycle analysis to series.h5 and cycles.csv.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "agreed.hpp"
#include "ballast_bed.hpp"
#include "ballast_internal.hpp"
#include "drivers.hpp"
#include "polydem/analysis/cycle_analysis.hpp"
#include "polydem/core/mat3.hpp"
#include "polydem/geometry/factories.hpp"
#include "polydem/io/cycles_csv.hpp"
#include "polydem/sim/ballast.hpp"
#include "run_parts.hpp"
#include "run_report.hpp"
#include "setup_internal.hpp"

namespace polydem::sim {

namespace {

/// The prescribed load magnitude (N, downward) at time t.
Real load_at(const io::LoadSpec &l, Real t) {
  if (t < l.ramp) return l.min * t / l.ramp;
  const Real t0 = l.ramp + l.settle;
  if (t < t0) return l.min;
  return l.min + (l.max - l.min) * (1 - std::cos(2 * std::numbers::pi * l.frequency * (t - t0))) / 2;
}

void check_packing(const io::RunConfig &cfg, const io::Packing &p, const std::string &path) {
  POLYDEM_VERIFY(p.material == cfg.ballast->material,
                 fmt::format("--packing {}: its stones are of material \"{}\", the deck's ballast.material is \"{}\"",
                             path, p.material, cfg.ballast->material));
  for (int a = 0; a < 2; ++a)
    POLYDEM_VERIFY(std::abs(p.box.lo[a] - cfg.domain.lo[a]) < 1e-9 && std::abs(p.box.hi[a] - cfg.domain.hi[a]) < 1e-9 &&
                       p.box.periodic[a] == cfg.domain.periodic[a],
                   fmt::format("--packing {}: packed in a box [{:g}, {:g}] along {} (periodic: {}), but the deck's "
                               "domain is [{:g}, {:g}] (periodic: {})",
                               path, p.box.lo[a], p.box.hi[a], "xy"[a], p.box.periodic[a], cfg.domain.lo[a],
                               cfg.domain.hi[a], cfg.domain.periodic[a]));
}

/// Adds the sleeper on top of the bed; returns its gid.
Gid add_sleeper(World &w, const io::RunConfig &cfg, const io::LoadSpec &load) {
  const io::SleeperSpec &sp = *cfg.sleeper;
  const particles::ParticleStore &s = w.store();
  Real r_max = 0;
  Gid last = -1;
  for (int i = 0; i < s.n_owned(); ++i) {
    r_max = std::max(r_max, s.scale[i] * w.shape(s.shape[i]).bounding_radius);
    last = std::max(last, s.gid[i]);
  }
  const Box box{cfg.domain.lo, cfg.domain.hi, cfg.domain.periodic};
  const Vec3 len = box.length();
  // Along a periodic axis the sleeper spans, its core runs past the period by 2(2R + skin) on
  // each side: an endless prism (World's big-body rule); elsewhere the dilated box has `size`.
  const Real skin = detail::skin_of(cfg.contact, w, 1, cfg.file);
  Real core[3];
  bool spans[3];
  for (int a = 0; a < 3; ++a) {
    spans[a] = a < 2 && box.periodic[a] && sp.size[a] >= len[a] - 1e-12;
    core[a] = spans[a] ? len[a] + 4 * (2 * r_max + skin) : sp.size[a] - 2 * sp.radius;
    POLYDEM_VERIFY(core[a] > 0, fmt::format("{}.size: {:g} m along {} leaves no core inside the radius {:g} m",
                                            sp.where, sp.size[a], "xyz"[a], sp.radius));
  }
  const int shape =
      w.add_shape(geometry::make_template("sleeper", geometry::box_core(core[0], core[1], core[2]), sp.radius));
  const geometry::ShapeTemplate &t = w.shape(shape);
  laws::Material m;
  for (const laws::Material &x : cfg.materials)
    if (x.name == sp.material) m = x;
  m.name = "sleeper (" + sp.material + ")";
  m.density = sp.mass / t.mass.volume; // the deck gives the mass
  const int material = w.add_material(m);

  const Vec3 centre = Real(0.5) * (box.lo + box.hi);
  Real top = detail::floor_height(cfg);
  for (int i = 0; i < s.n_owned(); ++i) {
    const Real reach = s.scale[i] * w.shape(s.shape[i]).bounding_radius;
    bool under = true;
    for (int a = 0; a < 2; ++a) {
      if (spans[a]) continue;
      Real d = s.x[i][a] - centre[a];
      if (box.periodic[a]) d -= len[a] * std::round(d / len[a]);
      under = under && std::abs(d) < sp.size[a] / 2 + reach;
    }
    if (under) top = std::max(top, detail::top_of(w, s.get(i)));
  }
  BodyInit b;
  b.shape = shape;
  b.material = material;
  b.x = {centre.x, centre.y, top + sp.gap + sp.size.z / 2};
  b.q = quat_from_rotation(t.to_input.rotation);
  b.motion = integration::Motion::Axis;
  b.axis = {0, 0, 1};
  b.big = true;
  b.gid = last + 1;
  POLYDEM_VERIFY(b.x.z + sp.size.z / 2 < box.hi.z,
                 fmt::format("{}: the sleeper's top at z = {:.3f} m is above the domain's top domain.hi[2] = {:g} m",
                             sp.where, b.x.z + sp.size.z / 2, box.hi.z));
  const Gid g = w.add_body(b);
  w.set_load(g, [load](Real time) { return Vec3{0, 0, -load_at(load, time)}; });
  return g;
}

/// pack_ballast, or nothing when it went unstable (logged); its checks' errors are collective
/// (every rank computes the same values).
std::optional<io::Packing> pack_logged(const io::RunConfig &cfg, detail::PackPlan plan, RunLog &log) {
  try {
    return detail::pack_ballast(cfg, std::move(plan), log);
  } catch (const Unstable &e) {
    log.line(fmt::format("polydem: error: {}", e.what()));
    return std::nullopt;
  } catch (const CollectiveError &) {
    throw;
  } catch (const Error &e) {
    throw CollectiveError(e.what());
  }
}

} // namespace

int run_ballast(const RunOptions &opt, const io::RunConfig &cfg, std::ostream &console) {
  return detail::run_ballast_bed(opt, cfg, nullptr, console);
}

int detail::run_ballast_bed(const RunOptions &opt, const io::RunConfig &cfg, const Resume *resume,
                            std::ostream &console) {
  if (!(cfg.sleeper && cfg.load))
    throw CollectiveError(fmt::format("{}: `polydem run` loads a bed: it needs [sleeper] and [load] (`polydem pack` "
                                      "packs a deck without them)",
                                      cfg.ballast->where));
  const io::LoadSpec &load = *cfg.load;
  // Every input is checked before anything is written: the packing to read, or the plan of one.
  io::Packing packing;
  std::optional<detail::PackPlan> plan;
  std::string packing_path = resume ? (detail::checkpoint_dir(resume->out) / "packing.h5").string() : opt.packing;
  if (!packing_path.empty()) {
    collectively([&] {
      packing = io::read_packing(packing_path);
      check_packing(cfg, packing, packing_path);
    });
  } else {
    plan = collectively([&] { return detail::plan_packing(cfg, opt.comm); });
  }
  // The bed and the sleeper, started on every rank (collective); from a given packing this comes
  // before anything is written, so a bad set-up (too many ranks, say) leaves no files.
  Setup setup;
  std::vector<geometry::ShapeTemplate> templates;
  Gid sleeper = -1;
  const auto start_bed = [&] {
    templates = detail::unpack_templates(packing);
    setup.world = detail::bed_world(cfg, templates, packing.stones, {});
    World &bed = *setup.world;
    sleeper = collectively([&] { return add_sleeper(bed, cfg, load); });
    for (const Gid g : cfg.output.probes)
      if (bed.store().index_of(g) < 0) // every rank holds every body until start()
        throw CollectiveError(fmt::format("{}: output.probes: gid {} is not in the bed: the packing {} holds {} "
                                          "stones (gids 0 to {}) and the sleeper is gid {}",
                                          cfg.file, g, packing_path, packing.stones.size(), sleeper - 1, sleeper));
    setup.time_step =
        collectively([&] { return detail::finish_bed(bed, cfg, {}, opt.comm, resume ? &resume->state : nullptr); });
    if (resume) detail::check_resumed(bed, resume->checkpoint);
  };
  if (!plan) start_bed();
  const std::filesystem::path dir = resume ? resume->out : detail::make_output_dir(opt);
  RunLog log(console, (dir / "log.txt").string(), opt.comm.root(), resume != nullptr);
  if (plan) {
    log.line(fmt::format("{} — no --packing given: packing {} first", opt.version, cfg.file));
    std::optional<io::Packing> maybe = pack_logged(cfg, std::move(*plan), log);
    if (!maybe) return 2;
    io::Packing &packed = *maybe;
    detail::print_packing_report(log, packed.report);
    packing_path = (dir / "packing.h5").string();
    { // each rank writes its own slice of the gathered bed (rows [r N / P, (r + 1) N / P) by gid)
      const std::size_t n_all = packed.stones.size(), n_ranks = opt.comm.size(), rank = opt.comm.rank();
      const std::span<const io::PackedStone> mine(packed.stones.data() + rank * n_all / n_ranks,
                                                  packed.stones.data() + (rank + 1) * n_all / n_ranks);
      collectively([&] { io::write_packing(opt.comm, packing_path, packed, mine); });
    }
    opt.comm.barrier();
    packing = io::read_packing(packing_path); // the loading run always starts from the file's bits
    start_bed();
  }
  World &w = *setup.world;
  const Real t0 = load.ramp + load.settle;
  const Real end = t0 + (load.cycles > 0 ? Real(load.cycles) / load.frequency : load.duration);
  setup.steps = detail::end_step(opt, resume, setup.time_step.dt,
                                 static_cast<std::int64_t>(std::ceil(end / setup.time_step.dt - 1e-9)));
  for (const geometry::ShapeTemplate &t : templates) setup.shape_names.push_back(t.name);
  setup.shape_names.push_back("sleeper");
  for (const laws::Material &m : cfg.materials) setup.material_names.push_back(m.name);
  print_banner(log, opt, cfg, setup, dir.string());
  log.line(fmt::format("bed        {} stones from {} (thickness {:.4f} m, porosity {:.3f}, {:.2f} kg)",
                       packing.stones.size(), packing_path, packing.report.thickness, packing.report.porosity,
                       packing.report.mass));
  log.line(fmt::format("load       ramp 0 -> {:g} kN in {:g} s, settle {:g} s, then {:g}-{:g} kN at {:g} Hz until "
                       "t = {:g} s",
                       load.min / 1e3, load.ramp, load.settle, load.min / 1e3, load.max / 1e3, load.frequency, end));
  if (resume) {
    detail::log_resume(log, *resume, setup.steps);
    detail::agreed(opt.comm, [&] { detail::restore_outputs(*resume); });
  }
  const io::Checkpoint *from = resume ? &resume->checkpoint : nullptr;

  const Real mass = w.body(sleeper).body.mass;
  // Rank 0 writes the files; every rank runs the analysis (its inputs are the same everywhere).
  std::optional<io::SeriesWriter> series =
      detail::open_series(w, cfg, dir, io::SleeperInfo{load.frequency, load.min, load.max, t0, mass}, from);
  std::optional<io::CyclesCsv> csv;
  if (opt.comm.root())
    csv.emplace((dir / "cycles.csv").string(),
                from ? std::optional<std::int64_t>(from->scalar("series.cycles")) : std::nullopt);
  analysis::CycleAnalyzer cycles(t0, load.frequency, load.min, load.max);
  bool have_ref = false;
  Real z_ref = 0;
  if (from) {
    have_ref = from->scalar("analysis.have_ref") != 0;
    z_ref = from->scalar("analysis.z_ref");
    std::vector<Real> st;
    for (std::size_t k = 0; k < cycles.state().size(); ++k) st.push_back(from->scalar(fmt::format("analysis.{}", k)));
    cycles.restore(st);
  }
  const auto driver_state = [&] {
    detail::Scalars s{{"analysis.have_ref", have_ref ? 1 : 0}, {"analysis.z_ref", z_ref}};
    const std::vector<Real> st = cycles.state();
    for (std::size_t k = 0; k < st.size(); ++k) s.emplace_back(fmt::format("analysis.{}", k), st[k]);
    return s;
  };
  detail::Checkpointer checkpoints(cfg, opt, dir, "ballast", packing_path, resume != nullptr);
  const auto row = [&] {
    io::SeriesRecord r = detail::record_of(w, cfg.output.probes);
    const World::BodyState s = w.body(sleeper);
    const Real applied = -s.load.z;
    const Real bed = s.body.force.z - mass * cfg.gravity.z + applied;
    const Real settlement = have_ref ? 1e3 * (z_ref - s.body.x.z) : std::numeric_limits<Real>::quiet_NaN();
    r.sleeper = io::SleeperState{applied, s.body.x.z, s.body.v.z, bed, settlement};
    return r;
  };
  const auto analyse = [&] {
    const Real t = w.time();
    if (t < t0) return;
    const World::BodyState s = w.body(sleeper); // collective, every step of the loading
    const Real z = s.body.x.z;
    if (!have_ref) have_ref = true, z_ref = z;
    if (const auto c = cycles.add(t, -s.load.z, z_ref - z)) {
      const io::CycleRow r{c->cycle + 1,       c->t_start,    c->t_end,       c->stiffness / 1e6,
                           1e3 * c->permanent, 1e3 * c->peak, 1e3 * c->trough};
      if (series) series->append_cycle(r);
      if (csv) csv->append(r);
      log.line(fmt::format("cycle {:4d}  M_e = {:8.3f} kN/mm  u = {:8.4f} mm  (peak {:.4f}, trough {:.4f} mm)", r.cycle,
                           r.stiffness, r.permanent, r.peak, r.trough));
    }
  };
  const detail::StepLoop loop{cfg,
                              log,
                              series ? &*series : nullptr,
                              row,
                              analyse,
                              true,
                              fmt::format("the series and cycles.csv written so far are kept in {}", dir.string()),
                              fmt::format("results in {}/ (series.h5, cycles.csv, final.h5, log.txt)", dir.string()),
                              checkpoints,
                              driver_state,
                              from};
  return detail::run_steps(w, setup.steps, dir, loop);
}

int pack_deck(const RunOptions &opt, std::ostream &console) {
  const io::RunConfig cfg = collectively([&] { return io::read_run_config(opt.deck, opt.overrides); });
  if (!cfg.ballast)
    throw CollectiveError(fmt::format("{}: `polydem pack` needs a [ballast] deck (docs/ballast.md)", opt.deck));
  // Every input checked before anything is written.
  detail::PackPlan plan = collectively([&] { return detail::plan_packing(cfg, opt.comm); });
  const std::filesystem::path dir = detail::make_output_dir(opt);
  RunLog log(console, (dir / "log.txt").string(), opt.comm.root());
  log.line(fmt::format("{} — pack {}", opt.version, cfg.file));
  std::optional<io::Packing> maybe = pack_logged(cfg, std::move(plan), log);
  if (!maybe) return 2;
  const io::Packing &p = *maybe;
  detail::print_packing_report(log, p.report);
  { // each rank writes its own slice of the gathered bed (rows [r N / P, (r + 1) N / P) by gid)
    const std::size_t n_all = p.stones.size(), n_ranks = opt.comm.size(), rank = opt.comm.rank();
    const std::span<const io::PackedStone> mine(p.stones.data() + rank * n_all / n_ranks,
                                                p.stones.data() + (rank + 1) * n_all / n_ranks);
    collectively([&] { io::write_packing(opt.comm, (dir / "packing.h5").string(), p, mine); });
  }
  log.line(fmt::format("packing in {}/packing.h5", dir.string()));
  return 0;
}

} // namespace polydem::sim
