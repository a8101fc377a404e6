// Periodic boundaries (polydem/boundaries/periodic_images.hpp): wrap_owned and the box check.
// Periodic images themselves are ghosts made by the domain halo (tests/unit/domain/test_halo.cpp,
// against brute force) and met by the World (tests/unit/sim, tests/mpi).

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include "polydem/boundaries/periodic_images.hpp"
#include "polydem/core/error.hpp"
#include "random_pose.hpp"

using namespace polydem;
using polydem::particles::Image;
using polydem::particles::Particle;
using polydem::particles::ParticleStore;

namespace {

bool same_bits(Real a, Real b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
// ---------------------------------------------------------------------------------------------------
// wrap_owned

TEST(WrapOwned, EverythingEndsInTheHalfOpenBox) {
  test::Rng rng(11);
  const Box box{{-0.3, 0.1, 5}, {0.7, 0.4, 5.3}, {true, true, false}};
  const Vec3 l = box.length();
  ParticleStore s;
  std::vector<Vec3> before;
  const auto add = [&](Vec3 x) {
    Particle p;
    p.gid = s.n_owned();
    p.x = x;
    s.add_owned(p);
    before.push_back(x);
  };
  // Exactly at hi, exactly at lo, one ulp either side of both, far outside, and exact multiples
  // of L away (± an ulp: where (x − lo)/L rounds to an integer).
  add({box.hi.x, box.hi.y, 5.1});
  add({box.lo.x, box.lo.y, 5.1});
  add({std::nextafter(box.lo.x, -1.0), std::nextafter(box.lo.y, -1.0), 5.1});
  add({std::nextafter(box.hi.x, 2.0), std::nextafter(box.hi.y, 2.0), 5.1});
  add({std::nextafter(box.hi.x, -1.0), std::nextafter(box.hi.y, -1.0), 5.1});
  add({box.lo.x - 1e9 * l.x, box.hi.y + 12345.678 * l.y, 5.2});
  for (int m = -40; m <= 40; ++m)
    for (const Real d : {-1.0, 0.0, 1.0}) {
      const Real cx = box.lo.x + m * l.x, cy = box.lo.y + m * l.y;
      add({d == 0 ? cx : std::nextafter(cx, d * 1e300), d == 0 ? cy : std::nextafter(cy, d * 1e300), 5.0});
    }
  for (int k = 0; k < 2000; ++k)
    add({test::uniform(rng, -50, 50), test::uniform(rng, -50, 50), test::uniform(rng, 5.0, 5.3)});
  // Non-periodic axis outside the box: left alone.
  add({0.2, 0.2, 9.0});
  boundaries::wrap_owned(s, box);
  for (int i = 0; i < s.n_owned(); ++i) {
    const Vec3 x = s.x[i], x0 = before[i];
    for (int a = 0; a < 2; ++a) {
      EXPECT_GE(x[a], box.lo[a]) << "particle " << i << " axis " << a << " from " << x0[a];
      EXPECT_LT(x[a], box.hi[a]) << "particle " << i << " axis " << a << " from " << x0[a];
      // Moved by a whole number of periods (up to the round-off of the shift).
      const Real periods = (x0[a] - x[a]) / l[a];
      EXPECT_NEAR(periods, std::round(periods), 1e-9 * std::max(1.0, std::abs(periods)));
      if (x0[a] >= box.lo[a] && x0[a] < box.hi[a]) {
        EXPECT_TRUE(same_bits(x[a], x0[a])) << "a particle inside the box was moved";
      }
    }
    EXPECT_TRUE(same_bits(x.z, x0.z)) << "non-periodic axis changed";
  }
  EXPECT_TRUE(same_bits(s.x[0].x, box.lo.x)); // exactly at hi: to lo
  EXPECT_TRUE(same_bits(s.x[0].y, box.lo.y));
}

// ---------------------------------------------------------------------------------------------------
// check_periodic_box

TEST(CheckPeriodicBox, ErrorNamesTheShortAxis) {
  const Real halo = 0.1;
  for (int a = 0; a < 3; ++a) {
    Box box{{0, 0, 0}, {1, 1, 1}, {true, true, true}};
    Real hi[3] = {1, 1, 1};
    hi[a] = 0.19; // shorter than 2·halo
    box.hi = {hi[0], hi[1], hi[2]};
    try {
      boundaries::check_periodic_box(box, halo);
      ADD_FAILURE() << "no error for axis " << a;
    } catch (const Error &e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(std::string("periodic axis ") + "xyz"[a]), std::string::npos) << msg;
      EXPECT_NE(msg.find("0.19"), std::string::npos) << msg;
    }
    box.periodic[a] = false; // a short open axis is fine
    EXPECT_NO_THROW(boundaries::check_periodic_box(box, halo));
  }
  const Box exact{{0, 0, 0}, {0.2, 0.2, 0.2}, {true, true, true}}; // exactly 2·halo: allowed
  EXPECT_NO_THROW(boundaries::check_periodic_box(exact, halo));
}

} // namespace
