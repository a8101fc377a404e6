#include "ballast_bed.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "polydem/core/mat3.hpp"
#include "polydem/geometry/hull.hpp"
#include "polydem/scenario/gradation_tables.hpp"
#include "setup_internal.hpp"

namespace polydem::sim::detail {

scenario::Gradation gradation_of(const io::BallastSpec &b) {
  try {
    if (!b.gradation.empty())
      return scenario::band_curve(scenario::standard_gradation(b.gradation), scenario::band_from_string(b.band));
    scenario::Gradation g{b.sieve, b.passing};
    scenario::validate(g);
    return g;
  } catch (const Error &e) {
    throw Error(fmt::format("{}.{}: {}", b.where, b.gradation.empty() ? "sieve/passing" : "gradation", e.what()));
  }
}

std::unique_ptr<World> bed_world(const io::RunConfig &cfg, const std::vector<geometry::ShapeTemplate> &templates,
                                 const std::vector<io::PackedStone> &stones, const BedPhysics &physics) {
  auto w = std::make_unique<World>();
  for (laws::Material m : cfg.materials) {
    m.shear_modulus *= physics.stiffness_factor;
    if (physics.friction >= 0 && m.name == cfg.ballast->material) m.friction = physics.friction;
    w->add_material(m);
  }
  for (const io::PairOverride &p : cfg.pairs)
    w->set_pair_law(material_index(cfg, p.a), material_index(cfg, p.b), p.friction, p.restitution);
  for (const geometry::ShapeTemplate &t : templates) w->add_shape(t);
  const int ballast = material_index(cfg, cfg.ballast->material);
  for (const io::PackedStone &s : stones) {
    BodyInit b;
    b.shape = s.shape;
    b.material = ballast;
    b.scale = s.scale;
    b.x = s.x;
    b.q = s.q;
    b.gid = s.gid;
    w->add_body(b);
  }
  for (const io::WallSpec &s : cfg.walls)
    w->add_wall({s.name, {s.point, s.normal, 0}, s.velocity, material_index(cfg, s.material)});
  return w;
}

TimeStepReport finish_bed(World &w, const io::RunConfig &cfg, const BedPhysics &physics, const parallel::Comm &comm,
                          const DynamicState *resume) {
  TimeStepReport ts = critical_time_step(w);
  const Real fraction = physics.dt_fraction > 0 ? physics.dt_fraction : cfg.time.dt_fraction;
  ts.dt = physics.dt_fraction > 0 || cfg.time.dt <= 0 ? fraction * ts.critical : cfg.time.dt;
  ts.above_critical = ts.dt > ts.critical;
  Options o;
  o.dt = ts.dt;
  o.gravity = cfg.gravity;
  o.box = {cfg.domain.lo, cfg.domain.hi, cfg.domain.periodic};
  o.skin = skin_of(cfg.contact, w, ts.dt, cfg.file);
  o.parallel_tol = cfg.contact.parallel_tol;
  o.reference_detector = cfg.contact.reference_detector;
  o.drag = physics.drag;
  o.comm = comm;
  o.domain = domain_options(cfg.parallel);
  w.set_options(o);
  if (resume)
    w.restart(*resume);
  else
    w.start();
  return ts;
}

Real top_of(const World &w, const particles::Particle &p) {
  const geometry::ShapeTemplate &t = w.shape(p.shape);
  Real top = -1e300;
  for (const Vec3 &v : t.core.vertices) top = std::max(top, rotate(p.q, v).z);
  return p.x.z + p.scale * (top + t.radius);
}

std::vector<io::PackedTemplate> packed_templates(const std::vector<geometry::ShapeTemplate> &t) {
  std::vector<io::PackedTemplate> out;
  for (const geometry::ShapeTemplate &x : t) out.push_back({x.name, x.radius, x.core.vertices});
  return out;
}

std::vector<geometry::ShapeTemplate> unpack_templates(io::Packing &p) {
  std::vector<geometry::ShapeTemplate> out;
  std::vector<Quat> turn; // rebuilt principal frame -> written body frame
  std::vector<Vec3> shift;
  for (const io::PackedTemplate &t : p.templates) {
    out.push_back(geometry::make_template(t.name, geometry::convex_hull(t.vertices), t.radius));
    turn.push_back(quat_from_rotation(out.back().to_input.rotation));
    shift.push_back(out.back().to_input.translation);
  }
  for (io::PackedStone &s : p.stones) {
    // x_world = x + R_q (to_input(y)) for y in the rebuilt frame.
    s.x = s.x + rotate(s.q, s.scale * shift[s.shape]);
    s.q = normalized(s.q * turn[s.shape]);
  }
  return out;
}

} // namespace polydem::sim::detail
