#pragma once
// The contact radius R_c of each feature contact type (docs/theory.md §10). The surfaces that
// touch are pieces of the dilated cores: a vertex gives a sphere of radius ρ (the particle's
// scaled dilation radius), an edge a cylinder of radius ρ, a face a plane. Hertz theory gives the
// effective radius R* = √(R′R″) of the two principal relative radii (Johnson, Contact Mechanics
// §4.2, the equivalent-radius form for mildly elliptical contacts), and the law of
// polydem/laws/normal.hpp takes R_c = 2R* (for two equal spheres of radius R, R* = R/2, R_c = R):
//   vertex–vertex   spheres ρ_a, ρ_b:        R* = ρ_a ρ_b / (ρ_a + ρ_b)
//   vertex–edge     sphere ρ_v on cylinder ρ_e: R′ = ρ_v ρ_e/(ρ_v + ρ_e) across, R″ = ρ_v along,
//                                           R* = √(R′R″)
//   edge–edge       crossed cylinders ρ_a, ρ_b: R* = √(ρ_a ρ_b) (the perpendicular crossing;
//                                           parallel edges are vertex contacts by construction)
//   vertex–face     sphere ρ_v on a plane:   R* = ρ_v
// Face–face contacts use the pressure patch of pair_forces.hpp instead (blended with these).

#include <cmath>

#include "polydem/contact/feature_contact.hpp"

namespace polydem::interactions {

/// R_c (m) of a feature contact; ρ_a, ρ_b the dilation radii of A and B (> 0 where a vertex or an
/// edge of that body touches).
POLYDEM_HD inline Real contact_radius(contact::ContactType type, contact::FeatureKind kind_a, Real rho_a, Real rho_b) {
  using contact::ContactType;
  const bool a_is_vertex = kind_a == contact::FeatureKind::Vertex;
  Real r_star = 0;
  switch (type) {
  case ContactType::VertexVertex:
    r_star = rho_a * rho_b / (rho_a + rho_b);
    break;
  case ContactType::VertexEdge: {
    const Real rv = a_is_vertex ? rho_a : rho_b, re = a_is_vertex ? rho_b : rho_a;
    r_star = std::sqrt(rv * re / (rv + re) * rv);
    break;
  }
  case ContactType::EdgeEdge:
    r_star = std::sqrt(rho_a * rho_b);
    break;
  case ContactType::VertexFace:
    r_star = a_is_vertex ? rho_a : rho_b;
    break;
  }
  return 2 * r_star;
}

} // namespace polydem::interactions
