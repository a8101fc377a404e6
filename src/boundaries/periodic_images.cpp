#include "polydem/boundaries/periodic_images.hpp"

#include <cmath>

#include <fmt/format.h>

#include "polydem/core/error.hpp"

namespace polydem::boundaries {

void check_periodic_box(const Box &box, Real halo) {
  const Vec3 l = box.length();
  for (int a = 0; a < 3; ++a)
    POLYDEM_VERIFY(!box.periodic[a] || l[a] >= 2 * halo,
                   fmt::format("periodic axis {} of the domain is {:g} m long; it must be at least twice the "
                               "interaction range 2·R_max + skin = {:g} m, i.e. >= {:g} m",
                               "xyz"[a], l[a], halo, 2 * halo));
}

void wrap_owned(particles::ParticleStore &store, const Box &box) {
  const Vec3 l = box.length();
  for (int i = 0; i < store.n_owned(); ++i) {
    Real c[3] = {store.x[i].x, store.x[i].y, store.x[i].z};
    for (int a = 0; a < 3; ++a) {
      if (!box.periodic[a] || (c[a] >= box.lo[a] && c[a] < box.hi[a])) continue;
      c[a] -= l[a] * std::floor((c[a] - box.lo[a]) / l[a]);
      // The shift's round-off can leave c an ulp outside [lo, hi) (e.g. x = hi gives lo − ulp).
      if (c[a] < box.lo[a]) c[a] += l[a];
      if (c[a] >= box.hi[a] || c[a] < box.lo[a]) c[a] = box.lo[a];
    }
    store.x[i] = {c[0], c[1], c[2]};
  }
}

} // namespace polydem::boundaries
