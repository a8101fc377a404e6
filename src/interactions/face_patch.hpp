#pragma once
// The overlap polygon of a face–face contact from its corner contacts (pair_forces.hpp): corners
// ordered by angle about their centroid in the plane ⊥ the mean normal, the polygon's area and
// each corner's area share w_k (half the two fan triangles at the corner, so Σ w_k = 1; equal
// shares when the corners are collinear).

#include <span>

#include "polydem/contact/feature_contact.hpp"

namespace polydem::interactions {

struct FacePatch {
  int n = 0;
  int index[contact::kMaxPairContacts]; ///< corners (indices into the pair's contacts), in polygon order
  Real weight[contact::kMaxPairContacts];
  Real area = 0;
  Vec3 normal{0, 0, 0}; ///< mean of the corners' normals, unit, from A to B
};

void make_face_patch(std::span<const contact::FeatureContact> contacts, FacePatch &patch);

} // namespace polydem::interactions
