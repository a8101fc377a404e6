// Material mixing: like materials reproduce the like-material laws; unlike ones the Hertz–Mindlin
// effective moduli; bad values are named.

#include <gtest/gtest.h>

#include "polydem/core/error.hpp"
#include "polydem/laws/damping.hpp"
#include "polydem/laws/material.hpp"
#include "polydem/laws/normal.hpp"
#include "polydem/laws/tangential.hpp"

using namespace polydem;
using namespace polydem::laws;

namespace {

const Material kRock{"ballast", 2600, 20e9, 0.3, 0.5, 0.6};
const Material kSteel{"sleeper", 7850, 80e9, 0.28, 0.4, 0.9};

TEST(Material, LikeMaterialsReproduceTheLikeMaterialLaws) {
  const PairLaw p = mix(kRock, kRock);
  EXPECT_NEAR(p.k_hertz, hertz_modulus(kRock.shear_modulus, kRock.poisson), 1e-6 * p.k_hertz);
  const Real fn = 1234, rc = 0.02;
  EXPECT_NEAR(mindlin_stiffness_effective(p.g_star, p.e_star, fn, rc),
              mindlin_stiffness(kRock.shear_modulus, kRock.poisson, fn, rc), 1e-9 * p.g_star);
  EXPECT_EQ(p.friction, 0.5);
  EXPECT_NEAR(p.restitution, 0.6, 1e-15);
  EXPECT_NEAR(impact_restitution(p.beta), 0.6, 1e-8);
}

TEST(Material, UnlikeMaterialsMixSymmetricallyAsHertzMindlin) {
  const PairLaw ab = mix(kRock, kSteel), ba = mix(kSteel, kRock);
  EXPECT_EQ(ab.e_star, ba.e_star);
  EXPECT_EQ(ab.g_star, ba.g_star);
  const Real e_rock = 2 * 20e9 * 1.3, e_steel = 2 * 80e9 * 1.28;
  EXPECT_NEAR(ab.e_star, 1 / ((1 - 0.09) / e_rock + (1 - 0.0784) / e_steel), 1e-6 * ab.e_star);
  EXPECT_EQ(ab.friction, 0.4);
  EXPECT_NEAR(ab.restitution, std::sqrt(0.54), 1e-15);
  // The stiffer steel makes the pair stiffer than rock on rock, softer than steel on steel.
  EXPECT_GT(ab.k_hertz, mix(kRock, kRock).k_hertz);
  EXPECT_LT(ab.k_hertz, mix(kSteel, kSteel).k_hertz);
}

TEST(Material, InvalidValuesAreNamed) {
  Material bad = kRock;
  bad.poisson = 0.5;
  try {
    validate(bad);
    FAIL() << "expected an error";
  } catch (const Error &e) {
    EXPECT_NE(std::string(e.what()).find("material 'ballast': nu = 0.5"), std::string::npos) << e.what();
  }
  bad = kRock;
  bad.restitution = 0;
  EXPECT_THROW(mix(bad, kRock), Error);
  bad = kRock;
  bad.density = -1;
  EXPECT_THROW(validate(bad), Error);
}

} // namespace
