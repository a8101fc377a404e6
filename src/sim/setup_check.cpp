// Placement checks before a run: inside the domain, no overlaps (periodic images included), no
// wall contact. Set-up only: the pair search is all-pairs on bounding spheres, O(N²) but cheap
// next to a run (10⁴ particles: 5·10⁷ distance tests).

#include <cmath>

#include <fmt/format.h>

#include "polydem/contact/detector.hpp"
#include "polydem/contact/wall_detector.hpp"
#include "setup_internal.hpp"

namespace polydem::sim::detail {

namespace {

/// x_j − x_i with the nearest periodic image.
Vec3 nearest_image(const Box &box, const Vec3 &d) {
  const Vec3 l = box.length();
  Real c[3] = {d.x, d.y, d.z};
  for (int a = 0; a < 3; ++a)
    if (box.periodic[a]) c[a] -= l[a] * std::round(c[a] / l[a]);
  return {c[0], c[1], c[2]};
}

bool touching(const contact::ContactBuffer &buf) {
  return buf.status == contact::DetectStatus::CoresIntersect || buf.count > 0;
}

} // namespace

void check_placement(const World &w, const std::vector<std::string> &where, const Box &box) {
  const particles::ParticleStore &s = w.store();
  const int n = s.n_owned();
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a)
      POLYDEM_VERIFY(s.x[i][a] >= box.lo[a] && s.x[i][a] < box.hi[a],
                     fmt::format("{}: the particle at ({}, {}, {}) lies outside the domain [{}, {}) on {}", where[i],
                                 s.x[i].x, s.x[i].y, s.x[i].z, box.lo[a], box.hi[a], "xyz"[a]));
  const contact::DetectorOptions opt(w.options().parallel_tol);
  contact::FeatureContact scratch[contact::kMaxPairContacts];
  contact::ContactBuffer buf{scratch, contact::kMaxPairContacts, 0, contact::DetectStatus::Ok};
  const auto bound = [&](int i) { return s.scale[i] * w.shape(s.shape[i]).bounding_radius; };
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const Vec3 d = nearest_image(box, s.x[j] - s.x[i]);
      const Real reach = bound(i) + bound(j);
      if (norm2(d) >= reach * reach) continue;
      contact::detect_reference(w.core_view(s.shape[i]), {{0, 0, 0}, s.q[i], s.scale[i]}, w.core_view(s.shape[j]),
                                {d, s.q[j], s.scale[j]}, opt, buf);
      POLYDEM_VERIFY(!touching(buf),
                     fmt::format("{} and {}: the two particles overlap at the start", where[i], where[j]));
    }
  for (int i = 0; i < n; ++i)
    for (const WallInit &wall : w.walls()) {
      contact::detect_wall(w.core_view(s.shape[i]), {s.x[i], s.q[i], s.scale[i]}, wall.plane, opt, buf);
      const bool behind = dot(wall.plane.normal, s.x[i] - wall.plane.point) < 0;
      POLYDEM_VERIFY(
          !behind && !touching(buf),
          fmt::format("{}: the particle touches or lies behind wall '{}' at the start", where[i], wall.name));
    }
}

} // namespace polydem::sim::detail
