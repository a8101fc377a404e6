// The ballast-box tables of a run deck: [ballast], [packing], [sleeper], [load] (docs/ballast.md).

#include <algorithm>
#include <climits>
#include <cmath>

#include <fmt/format.h>

#include "polydem/core/error.hpp"
#include "run_config_parts.hpp"

namespace polydem::io::detail {

namespace {

BallastSpec read_ballast(DeckTable t, const NameList &materials) {
  BallastSpec b;
  b.where = t.here();
  b.material = reference(t, "material", materials);
  const bool named = t.has("gradation"), table = t.has("sieve") || t.has("passing");
  POLYDEM_VERIFY(named != table, fmt::format("{}: give exactly one of gradation (a shipped table's name) and the "
                                             "table sieve (m) + passing (mass fractions)",
                                             t.where(named ? "sieve" : "gradation")));
  if (named) {
    b.gradation = t.string("gradation");
    b.band = t.string_or("band", b.band, {"mid", "coarse", "fine"});
  } else {
    POLYDEM_VERIFY(!t.has("band"), fmt::format("{}: band picks a curve of a shipped gradation's band; with your "
                                               "own sieve/passing table leave it out",
                                               t.where("band")));
    POLYDEM_VERIFY(t.has("sieve") && t.has("passing"),
                   fmt::format("{}: a gradation table needs both sieve and passing", t.where("passing")));
    b.sieve = t.real_array("sieve", 2);
    b.passing = t.reals("passing", b.sieve.size());
  }
  b.count = static_cast<int>(t.integer("count", 1, 10000000));
  b.shapes = static_cast<int>(t.integer_or("shapes", b.shapes, 1, 100000));
  b.seed = static_cast<std::uint64_t>(t.integer_or("seed", 1, 0, INT64_MAX));
  POLYDEM_VERIFY(!(t.has("radius") && t.has("radius_fraction")),
                 fmt::format("{}: give at most one of radius (absolute, m) and radius_fraction (of the equivalent "
                             "diameter)",
                             t.where("radius_fraction")));
  b.radius = t.real_or("radius", 0, positive("m"));
  b.radius_fraction = t.real_or("radius_fraction", b.radius_fraction, Range{0, 0.25, true, true, ""});
  b.stretch = t.vec3_or("stretch", b.stretch);
  const Vec3 &s = b.stretch;
  const Real lo = std::min({s.x, s.y, s.z}), hi = std::max({s.x, s.y, s.z});
  constexpr Real max_ratio = 4; // geometry::kMaxStretchRatio (io does not depend on geometry)
  POLYDEM_VERIFY(std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.z) && lo > 0 && hi <= max_ratio * lo,
                 fmt::format("{}: expected three factors > 0, the largest at most {:g} times the smallest, got [{:g}, "
                             "{:g}, {:g}]",
                             t.where("stretch"), max_ratio, s.x, s.y, s.z));
  t.finish();
  return b;
}

PackingSpec read_packing(DeckTable t) {
  PackingSpec p;
  p.where = t.here();
  p.thickness = t.real("thickness", positive("m"));
  p.friction = t.real_or("friction", -1, non_negative());
  p.stiffness_factor = t.real_or("stiffness_factor", p.stiffness_factor, Range{0, 1, true, false, ""});
  p.drag = t.real_or("drag", p.drag, non_negative("1/s"));
  p.dt_fraction = t.real_or("dt_fraction", p.dt_fraction, Range{0, 1, true, false, "of the critical step"});
  p.max_speed = t.real_or("max_speed", p.max_speed, positive("m/s"));
  p.max_ke = t.real_or("max_ke", p.max_ke, positive("J"));
  p.max_time = t.real_or("max_time", p.max_time, positive("s"));
  p.max_relax_time = t.real_or("max_relax_time", p.max_relax_time, positive("s"));
  t.finish();
  return p;
}

SleeperSpec read_sleeper(DeckTable t, const NameList &materials) {
  SleeperSpec s;
  s.where = t.here();
  s.size = t.vec3("size");
  POLYDEM_VERIFY(s.size.x > 0 && s.size.y > 0 && s.size.z > 0,
                 fmt::format("{}: expected three lengths > 0 (m), got [{:g}, {:g}, {:g}]", t.where("size"), s.size.x,
                             s.size.y, s.size.z));
  s.mass = t.real("mass", positive("kg"));
  s.material = reference(t, "material", materials);
  s.radius = t.real_or("radius", s.radius, positive("m"));
  s.gap = t.real_or("gap", s.gap, non_negative("m"));
  t.finish();
  return s;
}

LoadSpec read_load(DeckTable t) {
  LoadSpec l;
  l.where = t.here();
  l.min = t.real("min", non_negative("N"));
  l.max = t.real("max", positive("N"));
  POLYDEM_VERIFY(l.max > l.min,
                 fmt::format("{}: expected max > min, got min = {:g} N, max = {:g} N", t.where("max"), l.min, l.max));
  l.frequency = t.real("frequency", positive("Hz"));
  l.ramp = t.real_or("ramp", l.ramp, positive("s"));
  l.settle = t.real_or("settle", l.settle, non_negative("s"));
  POLYDEM_VERIFY(t.has("cycles") != t.has("duration"),
                 fmt::format("{}: give exactly one of cycles (an integer >= 1) and duration (s)",
                             t.where(t.has("cycles") ? "duration" : "cycles")));
  l.cycles = t.integer_or("cycles", 0, 1, INT64_MAX);
  l.duration = t.real_or("duration", 0, positive("s"));
  t.finish();
  return l;
}

} // namespace

void read_ballast_tables(DeckTable &root, const NameList &materials, RunConfig &c) {
  if (root.has("ballast")) c.ballast = read_ballast(root.table("ballast"), materials);
  if (root.has("packing")) c.packing = read_packing(root.table("packing"));
  if (root.has("sleeper")) c.sleeper = read_sleeper(root.table("sleeper"), materials);
  if (root.has("load")) c.load = read_load(root.table("load"));
  const std::string where_ballast = root.where("ballast");
  POLYDEM_VERIFY(c.ballast || (!c.packing && !c.sleeper && !c.load),
                 fmt::format("{}: [packing], [sleeper] and [load] need a [ballast] table", where_ballast));
  POLYDEM_VERIFY(!c.ballast || c.packing,
                 fmt::format("{}: a [ballast] deck needs a [packing] table (thickness)", root.where("packing")));
  POLYDEM_VERIFY(c.sleeper.has_value() == c.load.has_value(),
                 fmt::format("{}: [sleeper] and [load] come together", root.where(c.sleeper ? "load" : "sleeper")));
  POLYDEM_VERIFY(!c.ballast || (c.particles.empty() && c.generate.empty()),
                 fmt::format("{}: a [ballast] deck's stones come from [ballast]; remove [[particles]] and "
                             "[[generate]]",
                             root.where(c.particles.empty() ? "generate" : "particles")));
}

} // namespace polydem::io::detail
