// The cell-grid Verlet list against brute force on random particles, its completeness under any
// motion below ε/2 (a missed contact would show), and the rebuild criterion.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>

#include "polydem/core/error.hpp"
#include "polydem/neighbor/verlet_list.hpp"
#include "random_pose.hpp"

using namespace polydem;
using namespace polydem::neighbor;

namespace {

/// Every pair and every image k ∈ {−1, 0, 1}³ on the periodic axes (none without a box).
std::vector<NeighborPair> brute_force(const std::vector<Vec3> &x, const std::vector<Real> &r, Real skin,
                                      const Box *box = nullptr) {
  std::vector<NeighborPair> p;
  const auto span = [&](int a) { return box && box->periodic[a] ? 1 : 0; };
  for (size_t i = 0; i < x.size(); ++i)
    for (size_t j = i + 1; j < x.size(); ++j)
      for (int kx = -span(0); kx <= span(0); ++kx)
        for (int ky = -span(1); ky <= span(1); ++ky)
          for (int kz = -span(2); kz <= span(2); ++kz) {
            const Vec3 shift =
                box ? Vec3{kx * (box->hi.x - box->lo.x), ky * (box->hi.y - box->lo.y), kz * (box->hi.z - box->lo.z)}
                    : Vec3{0, 0, 0};
            const Real reach = r[i] + r[j] + skin;
            if (norm2(x[j] + shift - x[i]) < reach * reach)
              p.push_back({static_cast<int>(i),
                           static_cast<int>(j),
                           {static_cast<std::int8_t>(kx), static_cast<std::int8_t>(ky), static_cast<std::int8_t>(kz)}});
          }
  std::sort(p.begin(), p.end());
  return p;
}

struct Cloud {
  std::vector<Vec3> x;
  std::vector<Real> r;
};

Cloud random_cloud(test::Rng &rng, int n, Real box) {
  Cloud c;
  for (int i = 0; i < n; ++i) {
    c.x.push_back({test::uniform(rng, 0, box), test::uniform(rng, 0, box), test::uniform(rng, 0, 0.5 * box)});
    c.r.push_back(test::uniform(rng, 0.02, 0.06)); // graded sizes
  }
  return c;
}

TEST(VerletList, EqualsBruteForceOnRandomParticles) {
  test::Rng rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Cloud c = random_cloud(rng, 50 + 40 * trial, 1.0);
    const Real skin = test::uniform(rng, 0, 0.02);
    VerletList list;
    list.build(c.x, c.r, skin);
    EXPECT_EQ(list.pairs(), brute_force(c.x, c.r, skin)) << trial;
  }
}

TEST(VerletList, PeriodicBoxesEqualBruteForceOverImages) {
  test::Rng rng(21);
  const std::array<std::array<bool, 3>, 3> periodicity{{{true, true, false}, {true, false, false}, {true, true, true}}};
  for (const auto &per : periodicity)
    for (int trial = 0; trial < 5; ++trial) {
      const Box box{{0, 0, 0}, {0.7, 0.4, 0.5}, per};
      Cloud c;
      for (int i = 0; i < 150 + 50 * trial; ++i) {
        c.x.push_back({test::uniform(rng, 0, 0.7), test::uniform(rng, 0, 0.4), test::uniform(rng, 0, 0.5)});
        c.r.push_back(test::uniform(rng, 0.01, 0.03));
      }
      VerletList list;
      list.build(c.x, c.r, 0.01, box);
      const auto want = brute_force(c.x, c.r, 0.01, &box);
      EXPECT_EQ(list.pairs(), want);
      int wrapped = 0;
      for (const auto &p : want) wrapped += p.image != std::array<std::int8_t, 3>{0, 0, 0};
      EXPECT_GT(wrapped, 0); // the test really exercises images
    }
}

TEST(VerletList, PeriodicBoxErrorsNameTheProblem) {
  const std::vector<Vec3> x{{0.1, 0.1, 0.1}, {0.9, 0.1, 0.1}};
  const std::vector<Real> r{0.1, 0.1};
  VerletList list;
  EXPECT_THROW(list.build(x, r, 0.01, Box{{0, 0, 0}, {0.5, 1, 1}, {true, false, false}}), Error); // too short
  EXPECT_THROW(list.build(x, r, 0.01, Box{{0, 0, 0}, {0.8, 1, 1}, {true, false, false}}), Error); // outside
  list.build(x, r, 0.01, Box{{0, 0, 0}, {1, 1, 1}, {true, false, false}});
  ASSERT_EQ(list.pairs().size(), 1u); // across the periodic boundary: j at x_j − L
  EXPECT_EQ(list.pairs()[0].image[0], -1);
}

TEST(VerletList, StaysCompleteWhileEveryParticleMovesLessThanHalfTheSkin) {
  test::Rng rng(9);
  Cloud c = random_cloud(rng, 800, 1.0);
  const Real skin = 0.01;
  VerletList list;
  list.build(c.x, c.r, skin);
  for (int step = 0; step < 40; ++step) {
    for (Vec3 &p : c.x) p += test::random_in_ball(rng, 0.49 * skin / 40);
    ASSERT_FALSE(list.needs_rebuild(c.x));
    // Every pair whose bounding spheres now overlap must be listed.
    for (const auto &pr : brute_force(c.x, c.r, 0))
      ASSERT_TRUE(std::binary_search(list.pairs().begin(), list.pairs().end(), pr)) << pr.i << "," << pr.j;
  }
}

TEST(VerletList, RebuildsWhenOneParticleMovesMoreThanHalfTheSkin) {
  test::Rng rng(4);
  Cloud c = random_cloud(rng, 100, 1.0);
  VerletList list;
  EXPECT_TRUE(list.needs_rebuild(c.x));
  list.build(c.x, c.r, 0.01);
  EXPECT_FALSE(list.needs_rebuild(c.x));
  c.x[17].x += 0.0051;
  EXPECT_TRUE(list.needs_rebuild(c.x));
  // A skin of zero misses nothing when rebuilt every step (the trigger fires on any motion).
  VerletList tight;
  tight.build(c.x, c.r, 0);
  c.x[3].y += 1e-9;
  EXPECT_TRUE(tight.needs_rebuild(c.x));
}

TEST(VerletList, VelocitySkinIsOnlyAChoiceOfEpsilon) {
  EXPECT_DOUBLE_EQ(skin_from_velocity(2, 0.5, 1e-5, 20), 2e-4);
  EXPECT_THROW(skin_from_velocity(0.5, 1, 1e-5, 1), Error);
  VerletList list;
  const std::vector<Vec3> none;
  const std::vector<Real> no_r;
  list.build(none, no_r, 0.1);
  EXPECT_TRUE(list.pairs().empty());
  EXPECT_THROW(list.build(none, std::vector<Real>{1.0}, 0.1), Error);
}

} // namespace
