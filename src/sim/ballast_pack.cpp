// Packing a ballast bed (docs/ballast.md §4): graded stones placed without overlap in a column
// over the box, deposited under gravity with softened contacts and a viscous drag until
// quasi-static, trimmed to the target thickness (stones whose centre lies above it are removed),
// settled again, relaxed at the deck's stiffness (with the same drag) and measured.

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "ballast_bed.hpp"
#include "ballast_internal.hpp"
#include "polydem/core/keyed_random.hpp"
#include "polydem/core/timer.hpp"
#include "polydem/geometry/voronoi.hpp"
#include "polydem/scenario/ballast_stones.hpp"
#include "polydem/scenario/column.hpp"
#include "run_report.hpp"

namespace polydem::sim::detail {

namespace {

struct Calm {
  Real max_speed = 0, ke = 0; ///< m/s, J per stone
  std::int64_t above = 0;     ///< stones at or above the speed threshold
  Gid fastest = -1;           ///< the fastest stone (the lowest gid among equals) and where it is
  Vec3 at{0, 0, 0};
};

/// (collective)
Calm calm_of(const World &w, Real speed_threshold) {
  struct Fastest {
    Real speed;
    Gid gid;
    Vec3 x;
  };
  Calm c;
  const particles::ParticleStore &s = w.store();
  std::int64_t n = 0;
  Fastest mine{-1, -1, {0, 0, 0}};
  for (int i = 0; i < s.n_owned(); ++i) {
    if (integration::motion_of(s.flags[i]) != integration::Motion::Free) continue;
    const Real v = norm(s.v[i]);
    if (v > mine.speed || (v == mine.speed && s.gid[i] < mine.gid)) mine = {v, s.gid[i], s.x[i]};
    c.above += v >= speed_threshold;
    ++n;
  }
  const std::vector<Fastest> all = w.comm().allgather<Fastest>(std::span<const Fastest>(&mine, 1));
  const Fastest best = *std::min_element(all.begin(), all.end(), [](const Fastest &a, const Fastest &b) {
    return a.speed != b.speed ? a.speed > b.speed : a.gid < b.gid;
  });
  c.max_speed = std::max(best.speed, Real(0));
  c.fastest = best.gid;
  c.at = best.x;
  c.above = w.comm().sum(c.above);
  n = w.comm().sum(n);
  c.ke = (w.kinetic_translational() + w.kinetic_rotational()) / static_cast<Real>(std::max<std::int64_t>(n, 1));
  return c;
}

/// Runs until quasi-static (after min_time); throws naming the thresholds past max_time (the deck
/// key `limit`).
Calm deposit(World &w, const io::RunConfig &cfg, Real min_time, Real max_time, const char *limit, RunLog &log,
             const char *stage) {
  const io::PackingSpec &p = *cfg.packing;
  const std::int64_t check = std::max<std::int64_t>(1, std::llround(0.005 / w.options().dt));
  Stopwatch wall;
  double next_line = 0;
  const Real t_start = w.time();
  const std::int64_t first_step = w.steps();
  for (;;) {
    for (std::int64_t k = 0; k < check; ++k) w.step();
    const Calm c = calm_of(w, p.max_speed);
    const Real t = w.time() - t_start;
    if (w.comm().any(w.comm().root() && wall.elapsed() >= next_line)) { // rank 0's clock decides
      log.line(fmt::format("pack {:8s} t = {:7.4f} s  max speed {:9.3e} m/s  KE/stone {:9.3e} J  contacts {:6d}  "
                           "{:8.0f} steps/s",
                           stage, t, c.max_speed, c.ke, w.contacts(), w.steps() / std::max(wall.elapsed(), 1e-9)));
      next_line = wall.elapsed() + cfg.output.thermo_seconds;
    }
    if (t >= min_time && c.max_speed < p.max_speed && c.ke < p.max_ke) {
      log.line(fmt::format("pack {:8s} quasi-static at t = {:.4f} s: max speed {:.3e} < {:g} m/s, KE/stone {:.3e} < "
                           "{:g} J",
                           stage, t, c.max_speed, p.max_speed, c.ke, p.max_ke));
      print_phase_table(log, w, first_step, 0, wall.elapsed()); // where the stage's time went (collective)
      return c;
    }
    POLYDEM_VERIFY(t < max_time,
                   fmt::format("{}: the {} stage did not become quasi-static within packing.{} = {:g} s (max "
                               "speed {:.3e} m/s, threshold max_speed = {:g}; KE/stone {:.3e} J, threshold max_ke = "
                               "{:g}; {} stone(s) at or above max_speed, the fastest gid {} at ({:.4f}, {:.4f}, "
                               "{:.4f}) m): raise {} or the thresholds",
                               p.where, stage, limit, max_time, c.max_speed, p.max_speed, c.ke, p.max_ke, c.above,
                               c.fastest, c.at.x, c.at.y, c.at.z, limit));
  }
}

} // namespace

std::vector<Real> stiffening_factors(Real soft) {
  // Equal steps in log G from `soft` to 1, none above √10: soft^(1 - k/m), k = 1 … m - 1.
  const int m = static_cast<int>(std::ceil(2 * std::log10(1 / soft) - 1e-9));
  std::vector<Real> f;
  for (int k = 1; k < m; ++k) f.push_back(std::pow(soft, 1 - Real(k) / m));
  return f;
}

namespace {

/// Every stone, sorted by gid (collective).
std::vector<io::PackedStone> stones_of(const std::vector<particles::Particle> &all) {
  std::vector<io::PackedStone> out;
  for (const particles::Particle &p : all) out.push_back({p.gid, p.shape, p.scale, p.x, p.q});
  return out;
}

} // namespace

Real floor_height(const io::RunConfig &cfg) {
  for (const io::WallSpec &wall : cfg.walls)
    if (wall.normal.z > 1 - 1e-12) return wall.point.z;
  throw Error(
      fmt::format("{}: a ballast deck needs a floor: a [walls.<name>] with normal = [0, 0, 1]", cfg.ballast->where));
}

PackPlan plan_packing(const io::RunConfig &cfg, const parallel::Comm &comm) {
  const io::BallastSpec &b = *cfg.ballast;
  const io::PackingSpec &p = *cfg.packing;
  PackPlan plan;
  plan.gradation = gradation_of(b);
  plan.set = scenario::make_stones({plan.gradation, b.count, b.shapes, b.seed, b.radius_fraction, b.radius, b.stretch});
  const scenario::StoneSet &set = plan.set;
  plan.floor = floor_height(cfg);
  std::vector<Real> bound;
  for (int i = 0; i < b.count; ++i) bound.push_back(set.scale[i] * set.templates[set.shape[i]].bounding_radius);
  const std::vector<Vec3> at = scenario::column_positions(bound, cfg.domain.lo, cfg.domain.hi, plan.floor, b.seed);
  plan.column_top = plan.floor;
  for (int i = 0; i < b.count; ++i) plan.column_top = std::max(plan.column_top, at[i].z + bound[i]);
  POLYDEM_VERIFY(plan.column_top < cfg.domain.hi.z,
                 fmt::format("{}: the {} stones stand in a column up to z = {:.3f} m, above the domain's top "
                             "domain.hi[2] = {:g} m; raise it to at least {:.2f} m",
                             b.where, b.count, plan.column_top, cfg.domain.hi.z, plan.column_top + 0.01));
  for (int i = 0; i < b.count; ++i)
    plan.stones.push_back(
        {i, set.shape[i], set.scale[i], at[i], random_rotation(keyed_uniforms(b.seed, i, Purpose::Orientation))});
  const BedPhysics soft{p.stiffness_factor, p.friction, p.drag, p.dt_fraction};
  plan.world = bed_world(cfg, set.templates, plan.stones, soft);
  plan.time_step = finish_bed(*plan.world, cfg, soft, comm);
  return plan;
}

io::Packing pack_ballast(const io::RunConfig &cfg, PackPlan plan, RunLog &log) {
  const io::BallastSpec &b = *cfg.ballast;
  const io::PackingSpec &p = *cfg.packing;
  const scenario::Gradation &g = plan.gradation;
  const scenario::StoneSet &set = plan.set;
  const Real floor = plan.floor, column_top = plan.column_top;
  const BedPhysics soft{p.stiffness_factor, p.friction, p.drag, p.dt_fraction};
  std::unique_ptr<World> w = std::move(plan.world);
  log.line(fmt::format("pack: {} stones ({} templates), column up to z = {:.3f} m over the floor at z = {:g} m",
                       b.count, set.templates.size(), column_top, floor));
  std::vector<geometry::ShapeStats> stats;
  for (const geometry::ShapeTemplate &t : set.templates) stats.push_back(geometry::shape_stats(t));
  Real elongation = 0, flatness = 0;
  for (const int k : set.shape) elongation += stats[k].elongation, flatness += stats[k].flatness;
  log.line(fmt::format("pack: stone shapes: mean elongation I/L {:.3f}, flatness S/I {:.3f} (Zingg; ballast.stretch "
                       "[{:g}, {:g}, {:g}])",
                       elongation / b.count, flatness / b.count, b.stretch.x, b.stretch.y, b.stretch.z));
  log.line(fmt::format("pack: deposition with G x {:g}, drag {:g} 1/s, dt = {:.4g} s ({:g} x critical)",
                       p.stiffness_factor, p.drag, plan.time_step.dt, p.dt_fraction));
  const Real gz = std::max(norm(cfg.gravity), Real(1e-12)), h = column_top - floor;
  deposit(*w, cfg, std::sqrt(2 * h / gz) + h * p.drag / gz, p.max_time, "max_time", log, "deposit");
  Real time = w->time();
  const parallel::Comm comm = w->comm();

  // Trim: keep the stones whose centre lies at or below the target thickness; renumber them.
  std::vector<particles::Particle> all = w->gather();
  std::vector<Vec3> tops;
  for (const particles::Particle &s : all) tops.push_back({s.x.x, s.x.y, top_of(*w, s)});
  std::vector<Real> by_size = set.size;
  std::sort(by_size.begin(), by_size.end());
  const Real d50 = by_size[by_size.size() / 2];
  const Real deposited = scenario::mean_surface_height(tops, cfg.domain.lo, cfg.domain.hi, d50) - floor;
  POLYDEM_VERIFY(deposited > p.thickness,
                 fmt::format("{}: the deposited bed is {:.3f} m thick (mean top surface), below packing.thickness = "
                             "{:g} m: raise ballast.count (about {:.0f} stones would do)",
                             p.where, deposited, p.thickness, 1.1 * b.count * p.thickness / deposited));
  std::vector<io::PackedStone> kept;
  std::vector<Real> sizes;
  for (const io::PackedStone &s : stones_of(all)) {
    if (s.x.z - floor > p.thickness) continue;
    kept.push_back(s);
    kept.back().gid = static_cast<Gid>(kept.size()) - 1;
    sizes.push_back(set.size[s.gid]);
  }
  log.line(
      fmt::format("pack: trimmed to {} stones (centres at most {:g} m above the floor)", kept.size(), p.thickness));
  w = bed_world(cfg, set.templates, kept, soft);
  finish_bed(*w, cfg, soft, comm);
  deposit(*w, cfg, 0.02, p.max_time, "max_time", log, "settle");
  time += w->time();
  // Stiffen to the deck's G in steps of at most √10: at rest under a load the overlaps scale as
  // G^(-2/3), so a jump G1 -> G2 multiplies the elastic energy the bed holds by G2/G1. One jump
  // from G x 0.01 (100x) threw the bed off its contacts (KE ~2e-3 J per stone, 59 of ~2000 contacts
  // left, stones tossed onto the top); steps of √10 release ~2x the energy of their stage.
  const std::vector<Real> factors = stiffening_factors(p.stiffness_factor);
  for (const Real f : factors) {
    const BedPhysics mid{f, p.friction, p.drag, p.dt_fraction};
    w = bed_world(cfg, set.templates, stones_of(w->gather()), mid);
    const TimeStepReport ts = finish_bed(*w, cfg, mid, comm);
    log.line(fmt::format("pack: stiffening to G x {:.4g}, dt = {:.4g} s", f, ts.dt));
    deposit(*w, cfg, 0.01, p.max_relax_time, "max_relax_time", log, "stiffen");
    time += w->time();
  }
  // Relax at the deck's stiffness (the loading run's), still with the drag.
  const BedPhysics stiff{1, p.friction, p.drag, 0};
  w = bed_world(cfg, set.templates, stones_of(w->gather()), stiff);
  const TimeStepReport ts_stiff = finish_bed(*w, cfg, stiff, comm);
  log.line(fmt::format("pack: relaxing at the deck's stiffness, drag {:g} 1/s, dt = {:.4g} s", p.drag, ts_stiff.dt));
  const Calm calm = deposit(*w, cfg, 0.01, p.max_relax_time, "max_relax_time", log, "relax");
  time += w->time();

  io::Packing out;
  out.templates = packed_templates(set.templates);
  all = w->gather();
  out.stones = stones_of(all);
  out.material = b.material;
  out.box = w->options().box;
  out.deck = cfg.resolved;
  io::PackingReport &r = out.report;
  tops.clear();
  std::vector<Real> masses;
  Real solid = 0;
  for (const particles::Particle &s : all) { // in gid order: the same sums on any ranks
    tops.push_back({s.x.x, s.x.y, top_of(*w, s)});
    masses.push_back(s.mass);
    r.mass += s.mass;
    solid += s.mass / w->material(s.material).density;
  }
  const Vec3 lo = cfg.domain.lo, hi = cfg.domain.hi;
  r.count = static_cast<int>(all.size());
  r.target_thickness = p.thickness;
  r.thickness = scenario::mean_surface_height(tops, lo, hi, d50) - floor;
  r.porosity = 1 - solid / ((hi.x - lo.x) * (hi.y - lo.y) * r.thickness);
  r.max_speed = calm.max_speed;
  r.ke_per_particle = calm.ke;
  r.speed_threshold = p.max_speed;
  r.ke_threshold = p.max_ke;
  r.time = time;
  r.sieve = g.sieve;
  r.target_passing = g.passing;
  r.achieved_passing = scenario::achieved_passing(g, sizes, masses);
  return out;
}

void print_packing_report(RunLog &log, const io::PackingReport &r) {
  log.line(fmt::format("packing: {} stones, {:.2f} kg, thickness {:.4f} m (target {:g} m), porosity {:.3f}", r.count,
                       r.mass, r.thickness, r.target_thickness, r.porosity));
  log.line(
      fmt::format("packing: quasi-static after {:.3f} s: max speed {:.3e} m/s (< {:g}), KE/stone {:.3e} J (< {:g})",
                  r.time, r.max_speed, r.speed_threshold, r.ke_per_particle, r.ke_threshold));
  log.line("packing: gradation   sieve (mm)   target passing (%)   achieved (%)");
  for (size_t k = 0; k < r.sieve.size(); ++k)
    log.line(fmt::format("packing:             {:10.1f}   {:18.1f}   {:12.1f}", 1e3 * r.sieve[k],
                         100 * r.target_passing[k], 100 * r.achieved_passing[k]));
}

} // namespace polydem::sim::detail
