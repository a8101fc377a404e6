#pragma once
// Random pose pairs for the detector property test: generic near-touching poses (the dilated
// surfaces within a fraction of r_A + r_B of touching, found by bisection on the core distance),
// face-parallel poses (a face of B antiparallel to a face of A), edge-parallel poses, poses a hair
// from touching, and pairs whose bounding spheres overlap but whose cores are apart.

#include <vector>

#include "contact_test_util.hpp"
#include "random_pose.hpp"

namespace polydem::test {

enum class PoseKind { Generic, FaceParallel, EdgeParallel, Hairline, Apart };
const char *to_string(PoseKind kind);

struct PosePair {
  int body_a = 0, body_b = 0;
  contact::Pose pa, pb;
  PoseKind kind = PoseKind::Generic;
};

/// The bodies: Voronoi shapes, a box, a tetrahedron, a sphere, a capsule, a plate.
std::vector<Body> property_bodies();

PosePair random_pose_pair(const std::vector<Body> &bodies, Rng &rng);

} // namespace polydem::test
