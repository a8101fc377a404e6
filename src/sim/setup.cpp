#include "polydem/sim/setup.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "polydem/laws/normal.hpp"
#include "polydem/laws/time_step.hpp"
#include "setup_internal.hpp"

namespace polydem::sim {

TimeStepReport critical_time_step(const World &w) {
  TimeStepReport r;
  r.rayleigh = r.hertz = std::numeric_limits<Real>::infinity();
  const particles::ParticleStore &s = w.store();
  for (int i = 0; i < s.n_owned(); ++i) {
    const integration::Motion m = integration::motion_of(s.flags[i]);
    if (m != integration::Motion::Free && m != integration::Motion::Axis) continue;
    const laws::Material &mat = w.material(s.material[i]);
    const geometry::ShapeTemplate &t = w.shape(s.shape[i]);
    const Real scale = s.scale[i], rho = scale * t.radius;
    const Real r_eq = scale * std::cbrt(3 * t.mass.volume / (4 * std::numbers::pi_v<Real>));
    r.rayleigh = std::min(r.rayleigh, laws::rayleigh_time_step(r_eq, mat.density, mat.shear_modulus, mat.poisson));
    const Real k_h = laws::hertz_modulus(mat.shear_modulus, mat.poisson), r_c = std::max(2 * rho, r_eq);
    r.hertz =
        std::min(r.hertz, laws::hertz_oscillation_period(s.mass[i] / 2, k_h, r_c, rho) / std::numbers::pi_v<Real>);
  }
  r.critical = std::min(r.rayleigh, r.hertz);
  return r;
}

namespace detail {

Real skin_of(const io::ContactSpec &c, const World &w, Real dt, const std::string &file) {
  if (c.skin > 0) return c.skin;
  if (c.skin_steps > 0) {
    Real v_max = 0;
    for (int i = 0; i < w.store().n_owned(); ++i) v_max = std::max(v_max, norm(w.store().v[i]));
    POLYDEM_VERIFY(v_max > 0, fmt::format("{}: contact.skin_steps chooses the skin from the fastest initial speed, "
                                          "but every particle starts at rest; give contact.skin or skin_fraction",
                                          file));
    return neighbor::skin_from_velocity(c.skin_safety, v_max, dt, static_cast<int>(c.skin_steps));
  }
  Real r_min = std::numeric_limits<Real>::infinity();
  for (int i = 0; i < w.store().n_owned(); ++i)
    r_min = std::min(r_min, w.store().scale[i] * w.shape(w.store().shape[i]).bounding_radius);
  return c.skin_fraction * r_min;
}

int material_index(const io::RunConfig &cfg, const std::string &name) {
  for (size_t k = 0; k < cfg.materials.size(); ++k)
    if (cfg.materials[k].name == name) return static_cast<int>(k);
  throw Error(fmt::format("no material '{}'", name));
}

} // namespace detail

DomainOptions domain_options(const io::ParallelSpec &p) {
  return {domain::partitioner_from_string(p.partitioner), p.rebalance_threshold, p.rebalance_every};
}

Setup build_setup(const io::RunConfig &cfg, const parallel::Comm &comm, const DynamicState *resume) {
  Setup out;
  out.world = std::make_unique<World>();
  World &w = *out.world;
  for (const laws::Material &m : cfg.materials) {
    w.add_material(m);
    out.material_names.push_back(m.name);
  }
  for (const io::PairOverride &p : cfg.pairs)
    w.set_pair_law(detail::material_index(cfg, p.a), detail::material_index(cfg, p.b), p.friction, p.restitution);
  const detail::ShapeTable shapes = detail::add_shapes(w, cfg.shapes, out.shape_names);
  const std::vector<std::string> where = detail::add_bodies(w, cfg, shapes);
  for (const io::WallSpec &s : cfg.walls)
    w.add_wall({s.name, {s.point, s.normal, 0}, s.velocity, detail::material_index(cfg, s.material)});

  out.time_step = critical_time_step(w);
  TimeStepReport &ts = out.time_step;
  POLYDEM_VERIFY(std::isfinite(ts.critical), fmt::format("{}: no free particle: nothing to integrate", cfg.file));
  ts.dt = cfg.time.dt > 0 ? cfg.time.dt : cfg.time.dt_fraction * ts.critical;
  ts.above_critical = cfg.time.dt > ts.critical;
  out.steps =
      cfg.time.steps > 0 ? cfg.time.steps : static_cast<std::int64_t>(std::ceil(cfg.time.end_time / ts.dt - 1e-9));

  Options o;
  o.dt = ts.dt;
  o.gravity = cfg.gravity;
  o.box = {cfg.domain.lo, cfg.domain.hi, cfg.domain.periodic};
  o.skin = detail::skin_of(cfg.contact, w, ts.dt, cfg.file);
  o.parallel_tol = cfg.contact.parallel_tol;
  o.reference_detector = cfg.contact.reference_detector;
  o.comm = comm;
  o.domain = domain_options(cfg.parallel);
  w.set_options(o);
  detail::check_placement(w, where, o.box);
  if (resume)
    w.restart(*resume);
  else
    w.start();
  return out;
}

} // namespace polydem::sim
