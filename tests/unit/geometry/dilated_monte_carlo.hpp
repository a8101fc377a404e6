#pragma once
// Independent Monte Carlo integration over a dilated core (core ⊕ B(r)) for the mass-property
// tests. Membership is decided by a brute-force point-to-core distance over the faces and edges;
// nothing is shared with the decomposition in src/geometry/mass_properties.cpp.

#include <array>
#include <cstdint>

#include "polydem/geometry/convex_core.hpp"

namespace polydem::test {

/// Distance from p to the core (0 inside a polyhedron core).
Real distance_to_core(const geometry::ConvexCore &core, const Vec3 &p);

/// Whether p lies in core ⊕ B(radius).
bool inside_dilated(const geometry::ConvexCore &core, const Vec3 &p, Real radius);

/// Estimates and standard errors (from the sample variance) of, with y = x − about:
/// [0] ∫dV, [1..3] ∫y dV, [4..9] the inertia ∫(|y|² δ_ij − y_i y_j) dV as xx, yy, zz, xy, xz, yz.
struct MonteCarloMoments {
  std::array<Real, 10> value{}, sigma{};
};

/// Uniform samples in the bounding box of the body, std::mt19937_64 seeded with `seed`.
MonteCarloMoments monte_carlo_moments(const geometry::ConvexCore &core, Real radius, const Vec3 &about, int samples,
                                      std::uint64_t seed);

} // namespace polydem::test
