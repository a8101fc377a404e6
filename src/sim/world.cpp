#include "polydem/sim/world.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "polydem/core/timer.hpp"
#include "polydem/laws/damping.hpp"
#include "world_shape.hpp"

namespace polydem::sim {

const char *to_string(Phase p) {
  switch (p) {
  case Phase::Integrate:
    return "integrate";
  case Phase::Neighbour:
    return "neighbour";
  case Phase::NarrowPhase:
    return "narrow phase";
  case Phase::Laws:
    return "contact laws";
  case Phase::Assembly:
    return "assembly";
  case Phase::Count:
    break;
  }
  return "?";
}

World::World() = default;
World::~World() = default;

int World::add_material(const laws::Material &m) {
  POLYDEM_VERIFY(!started_, "World::add_material after start()");
  laws::validate(m);
  materials_.push_back(m);
  return static_cast<int>(materials_.size()) - 1;
}

void World::set_pair_law(int a, int b, Real friction, Real restitution) {
  const int n = static_cast<int>(materials_.size());
  POLYDEM_VERIFY(a >= 0 && a < n && b >= 0 && b < n, "World::set_pair_law: no such material");
  pair_overrides_.resize(static_cast<size_t>(n) * n, {-1, -1});
  pair_overrides_[a * n + b] = pair_overrides_[b * n + a] = {friction, restitution};
}

int World::add_shape(geometry::ShapeTemplate t) {
  POLYDEM_VERIFY(t.radius > 0,
                 fmt::format("shape '{}': the dilation radius must be > 0 for dynamics, got {}", t.name, t.radius));
  shapes_.push_back(std::make_unique<Shape>(std::move(t)));
  return static_cast<int>(shapes_.size()) - 1;
}

const geometry::ShapeTemplate &World::shape(int id) const { return shapes_[id]->tmpl; }

const contact::CoreView &World::core_view(int id) const { return shapes_[id]->view; }

Gid World::add_body(const BodyInit &b) {
  POLYDEM_VERIFY(!started_, "World::add_body after start()");
  POLYDEM_VERIFY(b.shape >= 0 && b.shape < static_cast<int>(shapes_.size()),
                 fmt::format("add_body: no shape {}", b.shape));
  POLYDEM_VERIFY(b.material >= 0 && b.material < static_cast<int>(materials_.size()),
                 fmt::format("add_body: no material {}", b.material));
  POLYDEM_VERIFY(b.scale > 0, fmt::format("add_body: scale must be > 0, got {}", b.scale));
  const geometry::ShapeTemplate &t = shapes_[b.shape]->tmpl;
  const Real rho = materials_[b.material].density, s = b.scale;
  particles::Particle p;
  p.gid = b.gid >= 0 ? b.gid : store_.n_owned(); // add_owned rejects a duplicate
  p.shape = b.shape;
  p.material = b.material;
  p.scale = s;
  p.mass = rho * t.mass.volume * s * s * s;
  p.inertia = (rho * s * s * s * s * s) * t.principal_moments;
  p.x = b.x;
  p.q = normalized(b.q);
  p.v = b.v;
  p.omega = b.omega;
  p.flags = integration::with_motion(0, b.motion);
  const Vec3 axis = normalized(b.axis);
  if (b.motion == integration::Motion::Axis) {
    POLYDEM_VERIFY(norm(b.axis) > 0, "add_body: motion along an axis needs a non-zero axis");
    p.v = dot(p.v, axis) * axis;
    p.omega = {0, 0, 0};
  }
  if (b.motion == integration::Motion::Fixed) p.v = p.omega = {0, 0, 0};
  store_.add_owned(p);
  axes_.push_back(axis);
  big_.push_back(b.big ? 1 : 0);
  return p.gid;
}

void World::set_load(Gid gid, std::function<Vec3(Real)> load) {
  POLYDEM_VERIFY(!started_, "World::set_load after start()");
  const int i = store_.index_of(gid);
  POLYDEM_VERIFY(i >= 0 && i < store_.n_owned(), fmt::format("set_load: no body with gid {}", gid));
  POLYDEM_VERIFY(static_cast<bool>(load), fmt::format("set_load: empty load for body gid {}", gid));
  loads_.push_back({gid, i, std::move(load)});
}

Vec3 World::load_on(int i) const {
  Vec3 f{0, 0, 0};
  for (const Load &l : loads_)
    if (l.particle == i) f += l.last;
  return f;
}

void World::add_wall(const WallInit &w) {
  POLYDEM_VERIFY(!started_, "World::add_wall after start()");
  WallInit c = w;
  c.plane.normal = normalized(w.plane.normal);
  POLYDEM_VERIFY(norm(w.plane.normal) > 0, fmt::format("wall '{}': the normal must be non-zero", w.name));
  walls_.push_back(c);
}

void World::set_options(const Options &o) {
  POLYDEM_VERIFY(!started_, "World::set_options after start()");
  POLYDEM_VERIFY(o.dt > 0 && std::isfinite(o.dt), fmt::format("time step must be > 0, got {}", o.dt));
  POLYDEM_VERIFY(o.skin > 0 && std::isfinite(o.skin), fmt::format("Verlet skin must be > 0, got {}", o.skin));
  opt_ = o;
  detector_ = contact::DetectorOptions(o.parallel_tol);
}

const laws::PairLaw &World::pair_law(int a, int b) const {
  return pair_laws_[a * static_cast<int>(materials_.size()) + b];
}

void World::mix_pair_laws() {
  const int n = static_cast<int>(materials_.size());
  pair_overrides_.resize(static_cast<size_t>(n) * n, {-1, -1});
  pair_laws_.resize(static_cast<size_t>(n) * n);
  for (int a = 0; a < n; ++a)
    for (int b = a; b < n; ++b) {
      laws::PairLaw law = laws::mix(materials_[a], materials_[b]);
      const auto [mu, e] = pair_overrides_[a * n + b];
      if (mu >= 0) law.friction = mu;
      if (e >= 0) {
        law.restitution = e;
        law.beta = laws::restitution_damping(e);
      }
      pair_laws_[a * n + b] = pair_laws_[b * n + a] = law;
    }
}

void World::start() {
  POLYDEM_VERIFY(!started_, "World::start called twice");
  POLYDEM_VERIFY(opt_.dt > 0, "World::start: set_options() first");
  mix_pair_laws();
  started_ = true;
  check_big_bodies();
  keep_my_share();
  rebuild();
  compute_forces();
  check_state_everywhere();
}

void World::step() {
  POLYDEM_VERIFY(started_, "World::step before start()");
  Stopwatch clock;
  integrate_first_half();
  for (WallInit &w : walls_) w.plane.point += opt_.dt * w.velocity;
  time_ += opt_.dt;
  ++steps_;
  times_[static_cast<int>(Phase::Integrate)] += clock.lap();
  if (opt_.comm.any(needs_rebuild()))
    rebuild();
  else
    update_ghosts();
  times_[static_cast<int>(Phase::Neighbour)] += clock.lap();
  compute_forces();
  clock.lap();
  integrate_second_half();
  check_state_everywhere();
  times_[static_cast<int>(Phase::Integrate)] += clock.lap();
}

void World::check_state_everywhere() {
  std::exception_ptr failed;
  try {
    check_state();
  } catch (...) {
    failed = std::current_exception();
  }
  agree(failed);
}

void World::compute_forces() {
  Stopwatch clock;
  std::exception_ptr failed;
  try {
    narrow_phase();
  } catch (...) {
    failed = std::current_exception();
  }
  times_[static_cast<int>(Phase::NarrowPhase)] += clock.lap();
  if (!failed) try {
      contact_laws();
    } catch (...) {
      failed = std::current_exception();
    }
  agree(failed);
  exchange_returns();
  times_[static_cast<int>(Phase::Laws)] += clock.lap();
  assemble();
  times_[static_cast<int>(Phase::Assembly)] += clock.lap();
}

namespace {

/// Σ values in gid order over every rank's (gid, value) entries: the same bits on any ranks.
Real sum_by_gid(const parallel::Comm &c, const std::vector<std::pair<Gid, Real>> &mine) {
  struct Item {
    Gid gid;
    Real value;
  };
  std::vector<Item> items;
  items.reserve(mine.size());
  for (const auto &[g, v] : mine) items.push_back({g, v});
  std::vector<Item> all = c.allgather<Item>(items);
  std::sort(all.begin(), all.end(), [](const Item &x, const Item &y) { return x.gid < y.gid; });
  Real e = 0;
  for (const Item &x : all) e += x.value;
  return e;
}

} // namespace

Real World::kinetic_translational() const {
  std::vector<std::pair<Gid, Real>> e;
  for (int i = 0; i < store_.n_owned(); ++i)
    if (integration::motion_of(store_.flags[i]) != integration::Motion::Fixed)
      e.emplace_back(store_.gid[i], Real(0.5) * store_.mass[i] * norm2(store_.v[i]));
  return sum_by_gid(opt_.comm, e);
}

Real World::kinetic_rotational() const {
  std::vector<std::pair<Gid, Real>> e;
  for (int i = 0; i < store_.n_owned(); ++i) {
    const Vec3 w = rotate_inv(store_.q[i], store_.omega[i]), in = store_.inertia[i];
    e.emplace_back(store_.gid[i], Real(0.5) * (in.x * w.x * w.x + in.y * w.y * w.y + in.z * w.z * w.z));
  }
  return sum_by_gid(opt_.comm, e);
}

int World::contacts() const { return static_cast<int>(opt_.comm.sum(std::int64_t{contacts_})); }
Real World::max_overlap_ratio() const { return opt_.comm.max(max_ratio_); }
Real World::max_overlap() const { return opt_.comm.max(max_overlap_); }

void World::check_state() const {
  for (int i = 0; i < store_.n_owned(); ++i) {
    const Vec3 x = store_.x[i], v = store_.v[i], w = store_.omega[i];
    const bool finite = std::isfinite(x.x + x.y + x.z + v.x + v.y + v.z + w.x + w.y + w.z);
    if (!finite)
      throw Unstable(fmt::format("unstable at step {} (t = {:.6g} s): particle gid {} has x = ({}, {}, {}), "
                                 "v = ({}, {}, {}), omega = ({}, {}, {}); reduce the time step",
                                 steps_, time_, store_.gid[i], x.x, x.y, x.z, v.x, v.y, v.z, w.x, w.y, w.z));
    for (int a = 0; a < 3; ++a)
      if (!opt_.box.periodic[a] && (x[a] < opt_.box.lo[a] || x[a] >= opt_.box.hi[a]))
        throw Unstable(fmt::format("particle gid {} left the domain at step {} (t = {:.6g} s): {} = {} outside "
                                   "[{}, {}) on a non-periodic axis; add a wall or enlarge the domain",
                                   store_.gid[i], steps_, time_, "xyz"[a], x[a], opt_.box.lo[a], opt_.box.hi[a]));
  }
}

} // namespace polydem::sim
