#pragma once
// ConvexCore: the convex core of a sphero-polyhedron (vertices, unique edges, convex polygon
// faces with outward normals, adjacency). Degenerate cores are first-class:
//   Point    1 vertex, no edge, no face          (the particle is a sphere)
//   Segment  2 vertices, 1 edge, no face         (capsule)
//   Polygon  n vertices, n edges, 2 faces        (rounded plate: the front face, normal +n,
//                                                 and the back face, normal -n, same polygon reversed)
//   Polyhedron                                   (V - E + F = 2)
// Faces are CSR (face_offsets, face_vertices), vertices counter-clockwise seen from outside.
// Half-edge k of face f runs from face_vertices[k] to the next vertex of f; face_edges[k] is its
// edge id. Each edge lists its two faces (-1 for a segment's): edge_faces[e][0] traverses the
// edge from first to second, edge_faces[e][1] from second to first. Each vertex lists its
// incident edges in ascending id. Edges are sorted by (first, second).

#include <array>
#include <string>
#include <vector>

#include "polydem/core/vec3.hpp"
#include "polydem/geometry/transform.hpp"

namespace polydem::geometry {

enum class CoreKind { Point, Segment, Polygon, Polyhedron };

const char *to_string(CoreKind kind);

struct ConvexCore {
  CoreKind kind = CoreKind::Point;
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 2>> edges;      ///< vertex ids, first < second
  std::vector<std::array<int, 2>> edge_faces; ///< the faces on either side; -1 where none
  std::vector<int> face_offsets{0};           ///< CSR: face f has vertices [offsets[f], offsets[f+1])
  std::vector<int> face_vertices;             ///< counter-clockwise seen from outside
  std::vector<int> face_edges;                ///< edge id of each half-edge, parallel to face_vertices
  std::vector<Vec3> face_normals;             ///< outward unit normals
  std::vector<int> vertex_edge_offsets{0};    ///< CSR: edges incident on each vertex
  std::vector<int> vertex_edges;

  int num_vertices() const { return static_cast<int>(vertices.size()); }
  int num_edges() const { return static_cast<int>(edges.size()); }
  int num_faces() const { return static_cast<int>(face_normals.size()); }
  int face_size(int f) const { return face_offsets[f + 1] - face_offsets[f]; }
};

/// Fills edges, edge_faces, face_edges and the vertex-edge adjacency from vertices and faces
/// (face_offsets, face_vertices, face_normals); for a Segment, the single edge.
void build_adjacency(ConvexCore &core);

/// Tolerances of check_core, relative to the core's diameter.
struct CoreTolerance {
  Real planarity = 1e-9; ///< max distance of a face vertex from the face plane / diameter
  Real convexity = 1e-9; ///< max height of any vertex above any face plane / diameter
};

/// Checks the invariants: Euler characteristic, unit outward normals, planar and convex faces,
/// each edge shared by exactly two faces (one for none), consistent orientation. Returns an empty
/// string when all hold, else a description of the first violation.
std::string check_core(const ConvexCore &core, CoreTolerance tol = {});

/// Largest distance between two vertices.
Real diameter(const ConvexCore &core);

/// Applies x -> R x + t to every vertex and R to every normal (R a rotation).
void transform_core(ConvexCore &core, const RigidTransform &xf);

} // namespace polydem::geometry
