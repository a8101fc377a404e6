// read_run_config: the deck's tables in order, each closed with finish(); the bodies (shapes,
// particles, generators, walls) are in run_config_bodies.cpp.

#include "polydem/io/run_config.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

#include <fmt/format.h>

#include "polydem/core/error.hpp"
#include "run_config_parts.hpp"

namespace polydem::io {

namespace detail {

void check_name(const std::string &where, const std::string &name, const NameList &list) {
  POLYDEM_VERIFY(
      std::find(list.names.begin(), list.names.end(), name) != list.names.end(),
      fmt::format("{}: no {} \"{}\"; the {}s are: {}", where, list.what, name, list.what, fmt::join(list.names, ", ")));
}

std::string reference(DeckTable &t, std::string_view key, const NameList &list) {
  std::string name = t.string(key);
  check_name(t.where(key), name, list);
  return name;
}

Vec3 unit_vector(DeckTable &t, std::string_view key) {
  const Vec3 v = t.vec3(key);
  POLYDEM_VERIFY(norm(v) > 0,
                 fmt::format("{}: expected a non-zero vector, got [{:g}, {:g}, {:g}]", t.where(key), v.x, v.y, v.z));
  return normalized(v);
}

void read_box(DeckTable &t, Vec3 &lo, Vec3 &hi) {
  lo = t.vec3("lo");
  hi = t.vec3("hi");
  POLYDEM_VERIFY(hi.x > lo.x && hi.y > lo.y && hi.z > lo.z,
                 fmt::format("{}: expected hi > lo on every axis, got lo = [{:g}, {:g}, {:g}], hi = [{:g}, {:g}, {:g}]",
                             t.where("hi"), lo.x, lo.y, lo.z, hi.x, hi.y, hi.z));
}

} // namespace detail

namespace {

using detail::NameList;

const std::vector<std::string> kTopLevel = {"materials", "pairs",   "shapes", "particles", "generate",  "walls",
                                            "domain",    "physics", "time",   "contact",   "output",    "ballast",
                                            "packing",   "sleeper", "load",   "parallel",  "checkpoint"};

laws::Material read_material(DeckTable t, const std::string &name) {
  laws::Material m;
  m.name = name;
  m.density = t.real("density", positive("kg/m^3"));
  m.shear_modulus = t.real("shear_modulus", positive("Pa"));
  m.poisson = t.real("poisson", Range{-1, 0.5, true, true, ""});
  m.friction = t.real("friction", non_negative());
  m.restitution = t.real("restitution", Range{0, 1, true, false, ""});
  t.finish();
  try {
    laws::validate(m);
  } catch (const Error &e) {
    throw Error(fmt::format("{}: {}", t.here(), e.what()));
  }
  return m;
}

std::vector<laws::Material> read_materials(DeckTable &root) {
  DeckTable table = root.table("materials");
  std::vector<laws::Material> materials;
  for (const std::string &name : table.table_keys()) materials.push_back(read_material(table.table(name), name));
  POLYDEM_VERIFY(!materials.empty(),
                 fmt::format("{}: expected at least one material [materials.<name>]", table.here()));
  table.finish();
  return materials;
}

PairOverride read_pair(DeckTable &t, const NameList &materials) {
  PairOverride p;
  p.where = t.here();
  const std::vector<std::string> names = t.strings("materials", 2);
  for (const std::string &n : names) detail::check_name(t.where("materials"), n, materials);
  p.a = names[0];
  p.b = names[1];
  p.friction = t.real_or("friction", -1, non_negative());
  p.restitution = t.real_or("restitution", -1, Range{0, 1, true, false, ""});
  POLYDEM_VERIFY(p.friction >= 0 || p.restitution >= 0,
                 fmt::format("{}: expected at least one of friction and restitution", t.where("friction")));
  t.finish();
  return p;
}

std::vector<PairOverride> read_pairs(DeckTable &root, const NameList &materials) {
  std::vector<PairOverride> pairs;
  for (DeckTable &t : root.table_array("pairs")) {
    PairOverride p = read_pair(t, materials);
    for (const PairOverride &q : pairs)
      POLYDEM_VERIFY(
          !((q.a == p.a && q.b == p.b) || (q.a == p.b && q.b == p.a)),
          fmt::format("{}: the pair (\"{}\", \"{}\") is already given at {}", t.where("materials"), p.a, p.b, q.where));
    pairs.push_back(std::move(p));
  }
  return pairs;
}

DomainSpec read_domain(DeckTable &root) {
  DeckTable t = root.table("domain");
  DomainSpec d;
  detail::read_box(t, d.lo, d.hi);
  d.periodic = t.booleans3_or("periodic", {false, false, false});
  t.finish();
  return d;
}

Vec3 read_gravity(DeckTable &root) {
  if (!root.has("physics")) return {0, 0, 0};
  DeckTable t = root.table("physics");
  const Vec3 g = t.vec3_or("gravity", {0, 0, 0});
  t.finish();
  return g;
}

/// Exactly one of the keys a and b; names the second when both are given, the first when neither.
bool first_of_exactly_one(DeckTable &t, std::string_view a, std::string_view b, std::string_view expected) {
  const bool has_a = t.has(a), has_b = t.has(b);
  POLYDEM_VERIFY(!(has_a && has_b), fmt::format("{}: give exactly one of {} and {}, not both", t.where(b), a, b));
  POLYDEM_VERIFY(has_a || has_b, fmt::format("{}: missing key, expected exactly one of {}", t.where(a), expected));
  return has_a;
}

TimeSpec read_time(DeckTable &root, bool ballast) {
  DeckTable t = root.table("time");
  TimeSpec s;
  if (first_of_exactly_one(t, "dt", "dt_fraction", "dt (s, > 0) and dt_fraction (of the critical step, in (0, 1])"))
    s.dt = t.real("dt", positive("s"));
  else
    s.dt_fraction = t.real("dt_fraction", Range{0, 1, true, false, "of the critical step"});
  if (ballast) {
    POLYDEM_VERIFY(!t.has("end") && !t.has("steps"),
                   fmt::format("{}: a [ballast] deck's run lasts load.cycles or load.duration; remove time.end and "
                               "time.steps",
                               t.where(t.has("end") ? "end" : "steps")));
  } else if (first_of_exactly_one(t, "end", "steps", "end (s, > 0) and steps (an integer >= 1)"))
    s.end_time = t.real("end", positive("s"));
  else
    s.steps = t.integer("steps", 1, INT64_MAX);
  t.finish();
  return s;
}

ContactSpec read_contact(DeckTable &root) {
  ContactSpec c;
  if (!root.has("contact")) return c;
  DeckTable t = root.table("contact");
  const int ways = t.has("skin") + t.has("skin_fraction") + t.has("skin_steps");
  POLYDEM_VERIFY(ways <= 1, fmt::format("{}: give at most one of skin, skin_fraction and skin_steps",
                                        t.where(t.has("skin_steps") ? "skin_steps" : "skin_fraction")));
  c.skin = t.real_or("skin", 0, positive("m"));
  c.skin_fraction = t.real_or("skin_fraction", c.skin_fraction, positive("of the smallest bounding radius"));
  c.skin_steps = t.integer_or("skin_steps", 0, 1, 1000000);
  c.skin_safety = t.real_or("skin_safety", c.skin_safety, Range{1, 100, false, false, "safety factor"});
  c.parallel_tol = t.real_or("parallel_tol", c.parallel_tol, Range{0, 0.785, false, false, "rad"});
  c.reference_detector = t.string_or("detector", "fast", {"fast", "reference"}) == "reference";
  t.finish();
  return c;
}

ParallelSpec read_parallel(DeckTable &root) {
  ParallelSpec p;
  if (!root.has("parallel")) return p;
  DeckTable t = root.table("parallel");
  p.partitioner = t.string_or("partitioner", p.partitioner, {"metis", "bisection"});
  p.rebalance_threshold =
      t.real_or("rebalance_threshold", p.rebalance_threshold, Range{1, 1e9, false, false, "max/mean cost ratio"});
  p.rebalance_every = t.integer_or("rebalance_every", p.rebalance_every, 1, INT64_MAX);
  t.finish();
  return p;
}

std::vector<Gid> read_probes(DeckTable &t, std::int64_t total) {
  const std::vector<std::int64_t> gids = t.integers_or_empty("probes", 0, INT64_MAX);
  std::vector<Gid> probes;
  for (std::size_t i = 0; i < gids.size(); ++i) {
    POLYDEM_VERIFY(gids[i] < total, fmt::format("{}: entry {}: gid {} is out of range, expected an integer in [0, {}] "
                                                "(the deck has {} particles)",
                                                t.where("probes"), i, gids[i], total - 1, total));
    POLYDEM_VERIFY(std::find(probes.begin(), probes.end(), gids[i]) == probes.end(),
                   fmt::format("{}: entry {}: gid {} is listed twice", t.where("probes"), i, gids[i]));
    probes.push_back(gids[i]);
  }
  return probes;
}

OutputSpec read_output(DeckTable &root, std::int64_t total) {
  OutputSpec o;
  o.every_steps = 100;
  if (!root.has("output")) return o;
  DeckTable t = root.table("output");
  POLYDEM_VERIFY(!(t.has("every_steps") && t.has("every_time")),
                 fmt::format("{}: give at most one of every_steps and every_time", t.where("every_time")));
  if (t.has("every_time")) {
    o.every_steps = 0;
    o.every_time = t.real("every_time", positive("s"));
  } else {
    o.every_steps = t.integer_or("every_steps", 100, 1, INT64_MAX);
  }
  o.probes = read_probes(t, total);
  o.thermo_seconds = t.real_or("thermo_seconds", o.thermo_seconds, positive("s"));
  o.snapshot_every = t.real_or("snapshot_every", o.snapshot_every, non_negative("s"));
  t.finish();
  return o;
}

CheckpointSpec read_checkpoint_spec(DeckTable &root) {
  CheckpointSpec c;
  if (!root.has("checkpoint")) return c;
  DeckTable t = root.table("checkpoint");
  c.every_time = t.real_or("every_time", c.every_time, non_negative("s"));
  c.every_minutes = t.real_or("every_minutes", c.every_minutes, non_negative("min"));
  c.keep = static_cast<int>(t.integer_or("keep", c.keep, 1, 1000));
  t.finish();
  return c;
}

NameList names_of(std::string_view what, const auto &items) {
  NameList list{what, {}};
  for (const auto &item : items) list.names.push_back(item.name);
  return list;
}

std::int64_t particle_count(DeckTable &root, const RunConfig &c) {
  std::int64_t total = static_cast<std::int64_t>(c.particles.size());
  for (const GenerateSpec &g : c.generate) total += g.count;
  if (c.ballast) total += c.ballast->count + (c.sleeper ? 1 : 0); // probes are checked against the generated count
  POLYDEM_VERIFY(total > 0, fmt::format("{}: expected at least one particle: [[particles]] or [[generate]]",
                                        root.where("particles")));
  return total;
}

} // namespace

namespace {

RunConfig read_deck(Deck &deck, const std::string &file) {
  DeckTable root = deck.root();
  root.allow_only(kTopLevel);
  RunConfig c;
  c.file = file;
  c.resolved = deck.resolved();
  c.materials = read_materials(root);
  const NameList materials = names_of("material", c.materials);
  c.pairs = read_pairs(root, materials);
  c.shapes = detail::read_shapes(root, root.has("ballast"));
  const NameList shapes = names_of("shape", c.shapes);
  c.particles = detail::read_particles(root, shapes, materials);
  c.generate = detail::read_generate(root, shapes, materials);
  detail::read_ballast_tables(root, materials, c);
  const std::int64_t total = particle_count(root, c);
  c.walls = detail::read_walls(root, materials);
  c.domain = read_domain(root);
  c.gravity = read_gravity(root);
  c.time = read_time(root, c.ballast.has_value());
  c.contact = read_contact(root);
  c.parallel = read_parallel(root);
  c.output = read_output(root, total);
  c.checkpoint = read_checkpoint_spec(root);
  root.finish();
  return c;
}

} // namespace

RunConfig read_run_config(const std::string &file, const std::vector<std::string> &overrides) {
  Deck deck(file, overrides);
  return read_deck(deck, file);
}

RunConfig read_run_config_text(const std::string &name, const std::string &text) {
  Deck deck(DeckText{name, text});
  return read_deck(deck, name);
}

} // namespace polydem::io
