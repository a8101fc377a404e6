#pragma once
// Shared pieces of the pair-force tests: reference detection of two test bodies, a granite pair law,
// a PairSetup and one World-like step of pair_forces.

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "polydem/contact/detector.hpp"
#include "polydem/geometry/voronoi.hpp"
#include "polydem/interactions/pair_forces.hpp"
#include "test_body.hpp"

namespace polydem::test {

using contact::FeatureContact;
using interactions::ContactHistory;
using interactions::PairResult;
using interactions::PairSetup;

inline std::vector<FeatureContact> detect(const Body &a, const contact::Pose &pa, const Body &b,
                                          const contact::Pose &pb) {
  std::vector<FeatureContact> buf(contact::kMaxPairContacts);
  contact::ContactBuffer out{buf.data(), contact::kMaxPairContacts, 0, contact::DetectStatus::Ok};
  contact::detect_reference(a.view(), pa, b.view(), pb, contact::DetectorOptions(), out);
  EXPECT_EQ(out.status, contact::DetectStatus::Ok);
  buf.resize(out.count);
  return buf;
}

inline laws::PairLaw granite_law(Real friction = 0.5, Real restitution = 0.5) {
  const laws::Material m{"granite", 2600, 2e10, 0.25, friction, restitution};
  return laws::mix(m, m);
}

inline PairSetup make_setup(const laws::PairLaw &law, Real rho_a, Real rho_b, Real dt = 1e-6) {
  PairSetup s;
  s.law = &law;
  s.m_eff = 0.01;
  s.rho_a = rho_a;
  s.rho_b = rho_b;
  s.dt = dt;
  s.gid_a = 3;
  s.gid_b = 8;
  s.overlap_scale = std::min(rho_a, rho_b);
  return s;
}

/// Voronoi stone k of `count` cells drawn with `seed`, scaled to `diameter` (m).
inline geometry::ShapeTemplate voronoi_stone(std::uint64_t seed, int count, int k, Real diameter) {
  geometry::VoronoiOptions opt;
  opt.seed = seed;
  opt.count = count;
  const geometry::ShapeTemplate unit = geometry::voronoi_shapes(opt)[k];
  geometry::ConvexCore core = unit.core;
  for (Vec3 &v : core.vertices) v = diameter * v;
  return geometry::make_template("stone", core, diameter * unit.radius);
}

/// One step of a pair's forces as the World does it.
inline PairResult evaluate(const std::vector<FeatureContact> &c, const PairSetup &s, ContactHistory &h) {
  PairResult r;
  h.begin_step();
  interactions::pair_forces(c, s, h, r);
  h.end_step();
  return r;
}

} // namespace polydem::test
