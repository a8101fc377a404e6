#include "polydem/contact/feature_contact.hpp"

#include <cmath>

#include "polydem/core/error.hpp"

namespace polydem::contact {

const char *to_string(ContactType type) {
  switch (type) {
  case ContactType::VertexVertex:
    return "vertex-vertex";
  case ContactType::VertexEdge:
    return "vertex-edge";
  case ContactType::EdgeEdge:
    return "edge-edge";
  case ContactType::VertexFace:
    return "vertex-face";
  }
  return "unknown";
}

const char *to_string(DetectStatus status) {
  switch (status) {
  case DetectStatus::Ok:
    return "ok";
  case DetectStatus::CoresIntersect:
    return "cores intersect";
  case DetectStatus::Overflow:
    return "contact buffer overflow";
  }
  return "unknown";
}

DetectorOptions::DetectorOptions(Real parallel_tol, Real candidate_skin)
    : parallel_tol_(parallel_tol), candidate_skin_(candidate_skin), sin_tol_(std::sin(parallel_tol)),
      cos_tol_(std::cos(parallel_tol)), sin_half_tol_(std::sin(parallel_tol / 2)) {
  POLYDEM_VERIFY(parallel_tol >= 0 && parallel_tol <= 0.7853981633974483,
                 "detector: parallel_tol must be an angle in [0, pi/4] rad");
  POLYDEM_VERIFY(candidate_skin >= 0 && std::isfinite(candidate_skin), "detector: candidate_skin must be >= 0");
}

} // namespace polydem::contact
