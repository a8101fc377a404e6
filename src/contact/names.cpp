#include "polydem/contact/feature_contact.hpp"

namespace polydem::contact {

const char *to_string(ContactType type) {
  switch (type) {
  case ContactType::VertexVertex: return "vertex-vertex";
  case ContactType::VertexEdge: return "vertex-edge";
  case ContactType::EdgeEdge: return "edge-edge";
  case ContactType::VertexFace: return "vertex-face";
  }
  return "unknown";
}

const char *to_string(DetectStatus status) {
  switch (status) {
  case DetectStatus::Ok: return "ok";
  case DetectStatus::CoresIntersect: return "cores intersect";
  case DetectStatus::Overflow: return "contact buffer overflow";
  }
  return "unknown";
}

} // namespace polydem::contact
