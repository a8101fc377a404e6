// Periodic images (polydem/boundaries/periodic_images.hpp) against brute force: on random particles
// in boxes periodic along 1, 2 and 3 axes, the (owned, image) pairs closer than the halo are exactly
// the pairs that a search over all 26 image shifts of every particle finds; wrap_owned, the box
// check and the halo update.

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

/// (gid of the owned particle, gid of the imaged particle, image offset k).
using ImagePair = std::tuple<Gid, Gid, int, int, int>;

bool same_bits(Real a, Real b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool same_bits(const Vec3 &a, const Vec3 &b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}
bool same_bits(const Quat &a, const Quat &b) {
  return same_bits(a.w, b.w) && same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

/// n particles with gids in a shuffled order: a third uniform in the box, the rest within `near`
/// of a face, an edge or a corner (where the images are made).
ParticleStore random_store(const Box &box, int n, Real near, test::Rng &rng) {
  ParticleStore s;
  for (int k = 0; k < n; ++k) {
    Particle p;
    p.gid = 1000 + ((k * 37) % n); // gids differ from the indices
    Real c[3];
    for (int a = 0; a < 3; ++a) {
      c[a] = test::uniform(rng, box.lo[a], box.hi[a]);
      if (k % 3 != 0 && test::uniform(rng, 0, 1) < 0.6) // near the low or the high face of axis a
        c[a] = test::uniform(rng, 0, 1) < 0.5 ? box.lo[a] + test::uniform(rng, 0, near)
                                              : box.hi[a] - test::uniform(rng, 0, near) * (1 - 1e-15);
      c[a] = std::min(std::max(c[a], box.lo[a]), std::nextafter(box.hi[a], box.lo[a]));
    }
    p.x = {c[0], c[1], c[2]};
    p.q = test::random_rotation(rng);
    p.v = test::random_in_ball(rng, 1);
    p.omega = test::random_in_ball(rng, 1);
    s.add_owned(p);
  }
  return s;
}

/// Brute force: every owned i and every particle j (i itself included) under each of the 26
/// non-zero shifts k ∈ {−1, 0, 1}³ along the periodic axes, |x_j + k·L − x_i| < halo.
std::vector<ImagePair> brute_force_pairs(const ParticleStore &s, const Box &box, Real halo) {
  std::vector<ImagePair> out;
  for (int i = 0; i < s.n_owned(); ++i)
    for (int j = 0; j < s.n_owned(); ++j)
      for (int kx = -1; kx <= 1; ++kx)
        for (int ky = -1; ky <= 1; ++ky)
          for (int kz = -1; kz <= 1; ++kz) {
            const Image k{static_cast<std::int8_t>(kx), static_cast<std::int8_t>(ky), static_cast<std::int8_t>(kz)};
            bool valid = kx != 0 || ky != 0 || kz != 0;
            for (int a = 0; a < 3; ++a) valid = valid && (box.periodic[a] || k[a] == 0);
            if (!valid) continue;
            if (norm(s.x[j] + box.shift(k) - s.x[i]) < halo) out.emplace_back(s.gid[i], s.gid[j], kx, ky, kz);
          }
  std::sort(out.begin(), out.end());
  return out;
}

/// The pairs the images give: owned i and ghost g (standing at x + k·L) closer than halo.
std::vector<ImagePair> image_pairs(const ParticleStore &s, const Box &box, Real halo) {
  std::vector<ImagePair> out;
  for (int i = 0; i < s.n_owned(); ++i)
    for (int g = s.n_owned(); g < s.size(); ++g)
      if (norm(boundaries::image_position(s, box, g) - s.x[i]) < halo)
        out.emplace_back(s.gid[i], s.gid[g], s.image[g][0], s.image[g][1], s.image[g][2]);
  std::sort(out.begin(), out.end());
  return out;
}

struct BoxCase {
  const char *name;
  std::array<bool, 3> periodic;
};

class PeriodicImagesTest : public ::testing::TestWithParam<BoxCase> {};

TEST_P(PeriodicImagesTest, ImagePairsEqualBruteForceOverAllShifts) {
  const BoxCase &bc = GetParam();
  test::Rng rng(20240611);
  int total_pairs = 0, corner_pairs = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const Box box{{-0.3, 0.25, 2.0}, {0.7 + 0.1 * trial, 1.05, 3.2}, bc.periodic};
    const Real shortest = std::min({box.length().x, box.length().y, box.length().z});
    // The halo from a tenth of the shortest axis up to exactly half of it (the check's limit).
    const Real halo = trial == 5 ? shortest / 2 : shortest * (0.1 + 0.07 * trial);
    boundaries::check_periodic_box(box, halo);
    ParticleStore s = random_store(box, 150, 1.2 * halo, rng);
    const ParticleStore owned = s;
    std::vector<int> owner;
    boundaries::add_periodic_images(s, box, halo, owner);

    ASSERT_EQ(s.n_owned(), owned.n_owned());
    ASSERT_EQ(static_cast<int>(owner.size()), s.n_ghosts());
    for (int g = 0; g < s.n_ghosts(); ++g) {
      const int i = s.n_owned() + g, o = owner[g];
      ASSERT_GE(o, 0);
      ASSERT_LT(o, s.n_owned());
      // A ghost is its owner's unshifted state with a non-zero image offset on periodic axes.
      EXPECT_EQ(s.gid[i], s.gid[o]);
      EXPECT_TRUE(same_bits(s.x[i], s.x[o]));
      EXPECT_TRUE(same_bits(s.q[i], s.q[o]));
      EXPECT_TRUE(same_bits(s.v[i], s.v[o]));
      bool any = false;
      for (int a = 0; a < 3; ++a) {
        EXPECT_TRUE(bc.periodic[a] || s.image[i][a] == 0) << bc.name << " axis " << a;
        EXPECT_LE(std::abs(s.image[i][a]), 1);
        any = any || s.image[i][a] != 0;
      }
      EXPECT_TRUE(any);
    }
    for (int i = 0; i < s.n_owned(); ++i) { // owned particles untouched, offset 0
      EXPECT_EQ(s.gid[i], owned.gid[i]);
      EXPECT_TRUE(same_bits(s.x[i], owned.x[i]));
      EXPECT_EQ(s.image[i], (Image{0, 0, 0}));
    }
    // Each (owner, offset) at most once: no pair is seen twice through two copies of an image.
    std::vector<std::tuple<int, int, int, int>> ghost_ids;
    for (int g = 0; g < s.n_ghosts(); ++g) {
      const Image &k = s.image[s.n_owned() + g];
      ghost_ids.emplace_back(owner[g], k[0], k[1], k[2]);
    }
    std::sort(ghost_ids.begin(), ghost_ids.end());
    EXPECT_EQ(std::adjacent_find(ghost_ids.begin(), ghost_ids.end()), ghost_ids.end()) << "duplicate image";
    // The ownership invariant: particle j has the image k exactly when, on every axis a that k
    // shifts, j lies within the halo of the face it is imaged away from (x < lo + halo for
    // k_a = +1, x ≥ hi − halo for k_a = −1): brute force over the 26 shifts.
    std::vector<std::tuple<int, int, int, int>> needed;
    for (int j = 0; j < owned.n_owned(); ++j)
      for (int kx = -1; kx <= 1; ++kx)
        for (int ky = -1; ky <= 1; ++ky)
          for (int kz = -1; kz <= 1; ++kz) {
            const int k[3] = {kx, ky, kz};
            bool want = kx != 0 || ky != 0 || kz != 0;
            for (int a = 0; a < 3 && want; ++a) {
              const Real c = owned.x[j][a];
              want = k[a] == 0 || (box.periodic[a] && (k[a] > 0 ? c < box.lo[a] + halo : c >= box.hi[a] - halo));
            }
            if (want) needed.emplace_back(j, kx, ky, kz);
          }
    EXPECT_EQ(ghost_ids, needed) << bc.name << " trial " << trial << ": " << ghost_ids.size() << " images, "
                                 << needed.size() << " needed";

    const std::vector<ImagePair> want = brute_force_pairs(owned, box, halo), got = image_pairs(s, box, halo);
    EXPECT_EQ(got, want) << bc.name << " trial " << trial << ": " << got.size() << " image pairs, brute force "
                         << want.size();
    total_pairs += static_cast<int>(want.size());
    for (const auto &p : want)
      corner_pairs += (std::get<2>(p) != 0) + (std::get<3>(p) != 0) + (std::get<4>(p) != 0) >= 2;
  }
  // The test has teeth: there are pairs across faces and, with ≥ 2 periodic axes, across edges.
  const int axes = bc.periodic[0] + bc.periodic[1] + bc.periodic[2];
  EXPECT_GT(total_pairs, 100);
  if (axes >= 2) {
    EXPECT_GT(corner_pairs, 5);
  }
}

INSTANTIATE_TEST_SUITE_P(Boxes, PeriodicImagesTest,
                         ::testing::Values(BoxCase{"x", {true, false, false}}, BoxCase{"z", {false, false, true}},
                                           BoxCase{"xy", {true, true, false}}, BoxCase{"yz", {false, true, true}},
                                           BoxCase{"xyz", {true, true, true}}),
                         [](const ::testing::TestParamInfo<BoxCase> &c) { return std::string(c.param.name); });

TEST(PeriodicImages, NoImagesWithoutPeriodicAxes) {
  test::Rng rng(3);
  const Box box{{0, 0, 0}, {1, 1, 1}, {false, false, false}};
  ParticleStore s = random_store(box, 40, 0.2, rng);
  std::vector<int> owner{7, 8};
  boundaries::add_periodic_images(s, box, 0.3, owner);
  EXPECT_EQ(s.n_ghosts(), 0);
  EXPECT_TRUE(owner.empty());
}

TEST(PeriodicImages, RebuildReplacesTheImages) {
  test::Rng rng(4);
  const Box box{{0, 0, 0}, {1, 1, 1}, {true, true, true}};
  ParticleStore s = random_store(box, 60, 0.3, rng);
  std::vector<int> owner;
  boundaries::add_periodic_images(s, box, 0.25, owner);
  const int first = s.n_ghosts();
  ASSERT_GT(first, 0);
  boundaries::add_periodic_images(s, box, 0.25, owner); // images of the owned particles only
  EXPECT_EQ(s.n_ghosts(), first);
  EXPECT_EQ(static_cast<int>(owner.size()), first);
}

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

// ---------------------------------------------------------------------------------------------------
// refresh_images

TEST(RefreshImages, CopiesTheOwnersState) {
  test::Rng rng(5);
  const Box box{{0, 0, 0}, {1, 2, 1.5}, {true, true, true}};
  ParticleStore s = random_store(box, 80, 0.3, rng);
  std::vector<int> owner;
  boundaries::add_periodic_images(s, box, 0.3, owner);
  ASSERT_GT(s.n_ghosts(), 20);
  std::vector<Image> images(s.image.begin() + s.n_owned(), s.image.end());
  for (int i = 0; i < s.n_owned(); ++i) { // a step later: new state of every owned particle
    s.x[i] += test::random_in_ball(rng, 0.01);
    s.q[i] = test::random_rotation(rng);
    s.v[i] = test::random_in_ball(rng, 2);
    s.omega[i] = test::random_in_ball(rng, 2);
  }
  boundaries::refresh_images(s, owner);
  for (int g = 0; g < s.n_ghosts(); ++g) {
    const int i = s.n_owned() + g, o = owner[g];
    EXPECT_TRUE(same_bits(s.x[i], s.x[o]));
    EXPECT_TRUE(same_bits(s.q[i], s.q[o]));
    EXPECT_TRUE(same_bits(s.v[i], s.v[o]));
    EXPECT_TRUE(same_bits(s.omega[i], s.omega[o]));
    EXPECT_EQ(s.image[i], images[g]) << "the image offset is kept";
    EXPECT_EQ(s.gid[i], s.gid[o]);
  }
}

} // namespace
