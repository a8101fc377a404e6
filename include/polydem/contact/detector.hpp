#pragma once
// The narrow phase: all feature contacts between two posed sphero-polyhedra, each geometric
// contact counted once (docs/theory.md, "Feature classification"). A feature pair (f_A, f_B)
// with core distance d < r_A + r_B is a contact when
//   vertex of A:  the vertex lies in the Voronoi region of f_B (exact), and the direction to f_B
//                 is within α of the vertex's normal cone in A (tolerant);
//   vertex of B:  the same with the roles swapped, against the edges and faces of A (the
//                 vertex–vertex pairs come from the first rule only);
//   edge–edge:    closest points strictly inside both non-parallel edges, the direction within α
//                 of both edges' normal cones.
// Contacts are sorted canonically (type, then feature ids), so the output does not depend on the
// order features are visited. Both detectors are pure (no allocation, no exceptions) and return
// identical contact sets; the fast one prunes exactly and is warm-started from a per-pair cache.

#include "polydem/contact/feature_contact.hpp"
#include "polydem/contact/gjk.hpp"
#include "polydem/contact/pair_frame.hpp"

namespace polydem::contact {

/// Brute force over every feature pair; core intersection by brute force (vertex inside,
/// edge through face). The reference every fast path is tested against.
void detect_reference(const CoreView &a, const Pose &pa, const CoreView &b, const Pose &pb,
                      const DetectorOptions &opt, ContactBuffer &out);

/// Same output as detect_reference: exits early when GJK (warm-started from `cache`) proves the
/// cores farther apart than r_A + r_B, else tests only the features inside the separating slab.
void detect_fast(const CoreView &a, const Pose &pa, const CoreView &b, const Pose &pb, const DetectorOptions &opt,
                 GjkCache &cache, ContactBuffer &out);

/// The brute-force core intersection test used by detect_reference (cores given in a pair frame).
bool cores_intersect_reference(const CoreView &a, const CoreView &b, const PairFrame &frame);

} // namespace polydem::contact
