#pragma once
// A test body for the narrow phase: a shape template with its packed core.

#include "polydem/contact/packed_core.hpp"
#include "polydem/geometry/shape_template.hpp"

namespace polydem::test {

struct Body {
  geometry::ShapeTemplate shape;
  contact::PackedCore packed;
  Body(geometry::ConvexCore core, Real radius)
      : shape(geometry::make_template("test", std::move(core), radius)), packed(shape.core, radius) {}
  explicit Body(geometry::ShapeTemplate t) : shape(std::move(t)), packed(shape.core, shape.radius) {}
  contact::CoreView view() const { return packed.view(); }
};

} // namespace polydem::test
