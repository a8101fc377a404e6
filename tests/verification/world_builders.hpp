#pragma once
// Small worlds for the verification tests: a material, sphere / box / Voronoi shapes, and a
// World with given options. SI units throughout.

#include "polydem/geometry/factories.hpp"
#include "polydem/geometry/shape_template.hpp"
#include "polydem/geometry/voronoi.hpp"
#include "polydem/sim/world.hpp"

namespace polydem::verification {

inline laws::Material granite(Real friction = 0, Real restitution = 1) {
  return {"granite", 2600, 2e10, 0.25, friction, restitution};
}

inline geometry::ShapeTemplate sphere(Real radius) {
  return geometry::make_template("sphere", geometry::point_core(), radius);
}

/// A cube of core edge `edge` dilated by `radius`.
inline geometry::ShapeTemplate cube(Real edge, Real radius) {
  return geometry::make_template("cube", geometry::box_core(edge, edge, edge), radius);
}

/// Voronoi stone k of a seeded set, scaled to equivalent diameter `diameter`.
inline geometry::ShapeTemplate stone(int k, Real diameter, std::uint64_t seed = 3) {
  geometry::VoronoiOptions opt;
  opt.seed = seed;
  opt.count = k + 1;
  const geometry::ShapeTemplate unit = geometry::voronoi_shapes(opt)[k];
  geometry::ConvexCore core = unit.core;
  for (Vec3 &v : core.vertices) v = diameter * v;
  return geometry::make_template("stone", core, diameter * unit.radius);
}

inline sim::Options options(Real dt, Real skin, Vec3 gravity = {0, 0, 0}, Box box = {{-1, -1, -1}, {1, 1, 1}, {}}) {
  sim::Options o;
  o.dt = dt;
  o.skin = skin;
  o.gravity = gravity;
  o.box = box;
  return o;
}

} // namespace polydem::verification
