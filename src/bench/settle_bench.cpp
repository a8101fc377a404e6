#include "polydem/bench/settle_bench.hpp"

#include <cmath>

#include <fmt/format.h>

#include "polydem/bench/random.hpp"
#include "polydem/core/timer.hpp"
#include "polydem/geometry/voronoi.hpp"
#include "polydem/sim/setup.hpp"

namespace polydem::bench {

namespace {

constexpr Real kDiameter = 0.03;
constexpr int kStones = 20;

void add_stones(sim::World &w, std::uint64_t seed) {
  geometry::VoronoiOptions opt;
  opt.seed = seed;
  opt.count = kStones;
  for (const geometry::ShapeTemplate &unit : geometry::voronoi_shapes(opt)) {
    geometry::ConvexCore core = unit.core;
    for (Vec3 &v : core.vertices) v = kDiameter * v;
    w.add_shape(geometry::make_template(unit.name, core, kDiameter * unit.radius));
  }
}

} // namespace

SettleBenchResult run_settle_bench(const SettleBenchOptions &opt) {
  POLYDEM_VERIFY(opt.particles >= 1 && opt.steps >= 1 && opt.warmup >= 0,
                 fmt::format("bench settle: expected particles >= 1, steps >= 1, warmup >= 0; got {}, {}, {}",
                             opt.particles, opt.steps, opt.warmup));
  sim::World w;
  w.add_material({"granite", 2600, 2e10, 0.25, 0.6, 0.5});
  add_stones(w, opt.seed);
  // A lattice of the stones' boxes (in their principal frames, unrotated), 1 % apart.
  Vec3 extent{0, 0, 0};
  Real r_max = 0;
  for (int k = 0; k < w.num_shapes(); ++k) {
    const geometry::ShapeTemplate &t = w.shape(k);
    r_max = std::max(r_max, t.bounding_radius);
    for (const Vec3 &v : t.core.vertices)
      extent = {std::max(extent.x, std::abs(v.x) + t.radius), std::max(extent.y, std::abs(v.y) + t.radius),
                std::max(extent.z, std::abs(v.z) + t.radius)};
  }
  const Vec3 cell = Real(2.02) * extent;
  const int side = std::max(1, static_cast<int>(std::ceil(std::sqrt(opt.particles / 3.0))));
  const Real lx = std::max<Real>(side * cell.x, 2.2 * (2 * r_max + 0.2 * r_max)),
             ly = std::max<Real>(side * cell.y, 2.2 * (2 * r_max + 0.2 * r_max));
  const int nx = static_cast<int>(lx / cell.x), ny = static_cast<int>(ly / cell.y);
  Rng rng(opt.seed);
  for (int k = 0; k < opt.particles; ++k) {
    sim::BodyInit b;
    b.shape = k % w.num_shapes();
    b.x = {(k % nx + Real(0.5)) * cell.x, ((k / nx) % ny + Real(0.5)) * cell.y, (k / (nx * ny) + Real(0.5)) * cell.z};
    b.v = Vec3{0, 0, -1} + random_in_ball(rng, 0.5);
    w.add_body(b);
  }
  w.add_wall({"floor", {{0, 0, 0}, {0, 0, 1}, 0}, {0, 0, 0}, 0});
  sim::Options o;
  o.dt = 0.2 * sim::critical_time_step(w).critical;
  o.gravity = {0, 0, -9.81};
  const Real height = (opt.particles / (nx * ny) + 2) * cell.z * 4;
  o.box = {{0, 0, 0}, {nx * cell.x, ny * cell.y, height}, {true, true, false}};
  o.skin = 0.2 * r_max;
  w.set_options(o);
  w.start();
  for (int s = 0; s < opt.warmup; ++s) w.step();

  SettleBenchResult r;
  r.particles = opt.particles;
  r.steps = opt.steps;
  const auto times0 = w.times();
  const auto builds0 = w.neighbour_builds();
  Stopwatch clock;
  for (int s = 0; s < opt.steps; ++s) w.step();
  r.seconds = clock.elapsed();
  r.particle_steps_per_second = static_cast<double>(opt.particles) * opt.steps / r.seconds;
  r.contacts_per_particle = static_cast<double>(w.contacts()) / opt.particles;
  r.neighbour_builds = static_cast<double>(w.neighbour_builds() - builds0);
  for (size_t p = 0; p < r.phase_seconds.size(); ++p) r.phase_seconds[p] = w.times()[p] - times0[p];
  return r;
}

} // namespace polydem::bench
