// ConvexCore adjacency, diameter and rigid transforms. The checker lives in core_check.cpp.

#include "polydem/geometry/convex_core.hpp"

#include <algorithm>

namespace polydem::geometry {

namespace {

using EdgeKey = std::array<int, 2>;

EdgeKey edge_key(int a, int b) { return a < b ? EdgeKey{a, b} : EdgeKey{b, a}; }

int find_edge(const std::vector<EdgeKey> &edges, const EdgeKey &key) {
  const auto it = std::lower_bound(edges.begin(), edges.end(), key);
  return (it != edges.end() && *it == key) ? static_cast<int>(it - edges.begin()) : -1;
}

// Unique edges of all faces, sorted by (first, second).
std::vector<EdgeKey> collect_face_edges(const ConvexCore &core) {
  std::vector<EdgeKey> edges;
  edges.reserve(core.face_vertices.size());
  for (int f = 0; f < core.num_faces(); ++f) {
    const int begin = core.face_offsets[f], n = core.face_size(f);
    for (int k = 0; k < n; ++k) {
      const int a = core.face_vertices[begin + k], b = core.face_vertices[begin + (k + 1) % n];
      edges.push_back(edge_key(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

// Half-edges and edge_faces: slot 0 holds the face traversing first->second, slot 1 the face
// traversing second->first. A slot already taken (a corrupt input) keeps its first face.
void fill_face_edges(ConvexCore &core) {
  core.face_edges.assign(core.face_vertices.size(), -1);
  core.edge_faces.assign(core.edges.size(), {-1, -1});
  for (int f = 0; f < core.num_faces(); ++f) {
    const int begin = core.face_offsets[f], n = core.face_size(f);
    for (int k = 0; k < n; ++k) {
      const int a = core.face_vertices[begin + k], b = core.face_vertices[begin + (k + 1) % n];
      const int e = find_edge(core.edges, edge_key(a, b));
      core.face_edges[begin + k] = e;
      int &slot = core.edge_faces[e][a < b ? 0 : 1];
      if (slot < 0) slot = f;
    }
  }
}

void fill_vertex_edges(ConvexCore &core) {
  const int nv = core.num_vertices();
  core.vertex_edge_offsets.assign(nv + 1, 0);
  for (const auto &e : core.edges) {
    ++core.vertex_edge_offsets[e[0] + 1];
    ++core.vertex_edge_offsets[e[1] + 1];
  }
  for (int v = 0; v < nv; ++v) core.vertex_edge_offsets[v + 1] += core.vertex_edge_offsets[v];
  core.vertex_edges.assign(core.vertex_edge_offsets[nv], -1);
  std::vector<int> fill(core.vertex_edge_offsets.begin(), core.vertex_edge_offsets.end() - 1);
  for (int e = 0; e < core.num_edges(); ++e) {
    core.vertex_edges[fill[core.edges[e][0]]++] = e;
    core.vertex_edges[fill[core.edges[e][1]]++] = e;
  }
}

} // namespace

void build_adjacency(ConvexCore &core) {
  core.edges.clear();
  core.edge_faces.clear();
  core.face_edges.clear();
  if (core.kind == CoreKind::Segment) {
    core.edges = {{0, 1}};
    core.edge_faces = {{-1, -1}};
  } else if (core.kind != CoreKind::Point) {
    core.edges = collect_face_edges(core);
    fill_face_edges(core);
  }
  fill_vertex_edges(core);
}

Real diameter(const ConvexCore &core) {
  Real d2 = 0;
  const auto &v = core.vertices;
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = i + 1; j < v.size(); ++j) d2 = std::max(d2, norm2(v[i] - v[j]));
  return std::sqrt(d2);
}

void transform_core(ConvexCore &core, const RigidTransform &xf) {
  for (auto &v : core.vertices) v = xf.apply(v);
  for (auto &n : core.face_normals) n = xf.apply_direction(n);
}

} // namespace polydem::geometry
