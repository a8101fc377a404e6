#pragma once
// Pose pairs at a prescribed core distance, for benchmarks and property tests: B is moved along a
// direction until the distance between the cores equals the target (bisection on GJK's distance,
// which grows monotonically along the ray once the cores separate: it is convex in the shift).

#include "polydem/bench/random.hpp"
#include "polydem/contact/core_view.hpp"

namespace polydem::bench {

/// Core distance of two posed cores (0 when they intersect).
Real core_distance(const contact::CoreView &a, const contact::Pose &pa, const contact::CoreView &b,
                   const contact::Pose &pb);

/// pb with its position set to pa.x + base + t·u, t ≥ 0 chosen so the core distance is `target`
/// (to ~1e-14 of the bodies' size). `extent` bounds the shift: the sum of the bounding radii.
contact::Pose place_at_distance(const contact::CoreView &a, const contact::Pose &pa, const contact::CoreView &b,
                                contact::Pose pb, const Vec3 &base, const Vec3 &u, Real target, Real extent);

/// A small random rigid motion: translation up to `step`·size, rotation up to `step` rad.
contact::Pose nudge(const contact::Pose &p, Real size, Real step, Rng &rng);

} // namespace polydem::bench
