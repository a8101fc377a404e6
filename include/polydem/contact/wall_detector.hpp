#pragma once
// Contacts of a sphero-polyhedron with an infinite planar wall {x : n·(x − p₀) ≥ 0 is inside},
// the wall's surface dilated by its own radius r_W (0 for a plain plane). The wall is one face
// of infinite extent, so the rule of detector.hpp reduces to: vertex i of the core, at height
// h = n·(x_i − p₀), touches when h < r_A + r_W and −n is within α of i's normal cone (i is an
// extreme point of the core towards the wall). Edges and faces parallel to the wall are covered
// by their vertices (a vertex accepted only through α is kept only in a face–face contact, as for
// particle pairs); the contacts on one face antiparallel to n (within α) form a face–face
// contact. Output as for particle pairs with B = the wall: kind_b = Face, id_b = 0, normal −n
// (from the particle to the wall); lever_b is measured from p₀. A core reaching the wall's plane
// (h ≤ 0) is reported as CoresIntersect.

#include "polydem/contact/feature_contact.hpp"
#include "polydem/contact/pair_frame.hpp"

namespace polydem::contact {

struct Wall {
  Vec3 point{0, 0, 0};  ///< p₀, a point of the plane (m)
  Vec3 normal{0, 0, 1}; ///< unit, pointing into the domain
  Real radius = 0;      ///< dilation of the wall's surface (m)
};

void detect_wall(const CoreView &a, const Pose &pa, const Wall &wall, const DetectorOptions &opt, ContactBuffer &out);

} // namespace polydem::contact
