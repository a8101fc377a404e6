#include "polydem/geometry/convex_core.hpp"

namespace polydem::geometry {

const char *to_string(CoreKind kind) {
  switch (kind) {
  case CoreKind::Point:
    return "point";
  case CoreKind::Segment:
    return "segment";
  case CoreKind::Polygon:
    return "polygon";
  case CoreKind::Polyhedron:
    return "polyhedron";
  }
  return "unknown";
}

} // namespace polydem::geometry
