#pragma once
// A shape template with its narrow-phase view (private to the World's sources).

#include "polydem/sim/world.hpp"

namespace polydem::sim {

struct World::Shape {
  explicit Shape(geometry::ShapeTemplate t) : tmpl(std::move(t)), packed(tmpl.core, tmpl.radius), view(packed.view()) {}
  geometry::ShapeTemplate tmpl;
  contact::PackedCore packed;
  contact::CoreView view;
};

} // namespace polydem::sim
