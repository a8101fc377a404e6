#pragma once
// Distance between two posed convex cores (GJK), warm-startable, and support mapping.
// Pure functions on POD inputs: no allocation, no exceptions (host/device-ready).

#include "polydem/contact/core_view.hpp"

namespace polydem::contact {

/// Index of the core vertex maximising dot(v, dir_body) (dir in the body frame). `hint` (a vertex
/// id, or -1) starts a hill climb over the vertex-edge adjacency; exact for convex cores.
POLYDEM_HD int support_vertex(const CoreView &c, const Vec3 &dir_body, int hint);

struct GjkCache {
  Vec3 axis{0, 0, 0}; ///< last axis, unit, world frame, from A towards B (0: none yet)
  int support_a = -1, support_b = -1;
};

struct GjkResult {
  bool intersect = false; ///< cores overlap (distance 0)
  /// Core distance (upper bound, converged to rel. tolerance); after an early exit
  /// (gap >= stop_gap) it is set to gap, a lower bound, since the pair is known to be apart.
  Real distance = 0;
  /// Lower bound on the core distance from the separating plane of `axis`:
  /// min_B dot(axis, x) - max_A dot(axis, x). Exact in the sense that dist >= gap always.
  Real gap = 0;
  Vec3 axis{0, 0, 0}; ///< unit, world frame, from A towards B
  int iterations = 0; ///< support-pair evaluations (1: early exit on the cached axis)
};

/// GJK on the scaled cores (radii ignored). Stops early, with `gap` >= stop_gap, as soon as a
/// separating axis proves the cores are at least `stop_gap` apart (pass +inf to converge fully).
/// Updates `cache` with the final axis and support vertices.
POLYDEM_HD GjkResult gjk_distance(const CoreView &a, const Pose &pa, const CoreView &b, const Pose &pb, Real stop_gap,
                                  GjkCache &cache);

} // namespace polydem::contact
