// check_core: the invariants of a ConvexCore, checked from scratch (it does not trust edge_faces
// or face_edges; it recomputes what they should be from the faces).

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "polydem/geometry/convex_core.hpp"

namespace polydem::geometry {

namespace {

std::string fmt_vec(const Vec3 &v) { return fmt::format("({:.17g}, {:.17g}, {:.17g})", v.x, v.y, v.z); }

int vertex_of(const ConvexCore &c, int f, int k) {
  const int n = c.face_size(f);
  return c.face_vertices[c.face_offsets[f] + ((k % n) + n) % n];
}

std::string check_structure(const ConvexCore &c) {
  const int nv = c.num_vertices(), nf = c.num_faces();
  if (nv < 1) return "core has no vertices";
  for (int v = 0; v < nv; ++v)
    if (!std::isfinite(c.vertices[v].x) || !std::isfinite(c.vertices[v].y) || !std::isfinite(c.vertices[v].z))
      return fmt::format("vertex {} is not finite", v);
  if (static_cast<int>(c.face_offsets.size()) != nf + 1 || c.face_offsets[0] != 0)
    return fmt::format("face_offsets has {} entries for {} faces", c.face_offsets.size(), nf);
  for (int f = 0; f < nf; ++f)
    if (c.face_size(f) < 3) return fmt::format("face {} has {} vertices (< 3)", f, c.face_size(f));
  if (c.face_offsets[nf] != static_cast<int>(c.face_vertices.size()))
    return "face_offsets does not end at face_vertices.size()";
  if (c.face_edges.size() != c.face_vertices.size()) return "face_edges is not parallel to face_vertices";
  for (int id : c.face_vertices)
    if (id < 0 || id >= nv) return fmt::format("face vertex id {} out of range [0, {})", id, nv);
  for (int f = 0; f < nf; ++f) {
    std::vector<int> ids(c.face_vertices.begin() + c.face_offsets[f], c.face_vertices.begin() + c.face_offsets[f + 1]);
    std::sort(ids.begin(), ids.end());
    if (std::adjacent_find(ids.begin(), ids.end()) != ids.end()) return fmt::format("face {} repeats a vertex", f);
  }
  if (c.edge_faces.size() != c.edges.size()) return "edge_faces is not parallel to edges";
  for (int e = 0; e < c.num_edges(); ++e) {
    const auto &ed = c.edges[e];
    if (ed[0] < 0 || ed[1] >= nv || ed[0] >= ed[1])
      return fmt::format("edge {} = ({}, {}) is invalid", e, ed[0], ed[1]);
    if (e > 0 && !(c.edges[e - 1] < ed)) return fmt::format("edges {} and {} are not sorted and unique", e - 1, e);
  }
  return "";
}

std::string check_counts(const ConvexCore &c) {
  const int v = c.num_vertices(), e = c.num_edges(), f = c.num_faces();
  const std::string counts = fmt::format("{} core has V={}, E={}, F={}", to_string(c.kind), v, e, f);
  switch (c.kind) {
  case CoreKind::Point:
    if (v != 1 || e != 0 || f != 0) return counts + ", expected 1, 0, 0";
    break;
  case CoreKind::Segment:
    if (v != 2 || e != 1 || f != 0) return counts + ", expected 2, 1, 0";
    if (c.edge_faces[0] != std::array<int, 2>{-1, -1}) return "segment edge must have no faces";
    break;
  case CoreKind::Polygon:
    if (f != 2 || v < 3 || e != v) return counts + ", expected V = E >= 3, F = 2";
    if (dot(c.face_normals[0], c.face_normals[1]) > -1 + 1e-9) return "polygon faces' normals are not opposite";
    break;
  case CoreKind::Polyhedron:
    if (f < 4 || v - e + f != 2) return counts + ", expected V - E + F = 2 with F >= 4";
    break;
  }
  return "";
}

// Edges and half-edges: every face edge exists, is traversed once in each direction, and
// face_edges / edge_faces agree with the faces.
std::string check_edges(const ConvexCore &c) {
  if (c.kind == CoreKind::Point || c.kind == CoreKind::Segment) return "";
  std::map<std::array<int, 2>, int> half; // directed (a, b) -> face
  for (int f = 0; f < c.num_faces(); ++f)
    for (int k = 0; k < c.face_size(f); ++k) {
      const int a = vertex_of(c, f, k), b = vertex_of(c, f, k + 1);
      if (!half.emplace(std::array<int, 2>{a, b}, f).second)
        return fmt::format("half-edge {}->{} is traversed twice in the same direction (faces not consistently "
                           "oriented)",
                           a, b);
      const int e = c.face_edges[c.face_offsets[f] + k];
      if (e < 0 || e >= c.num_edges() || c.edges[e] != std::array<int, 2>{std::min(a, b), std::max(a, b)})
        return fmt::format("face_edges of face {} half-edge {} does not match edge {}->{}", f, k, a, b);
    }
  for (int e = 0; e < c.num_edges(); ++e) {
    const auto fwd = half.find(c.edges[e]), bwd = half.find({c.edges[e][1], c.edges[e][0]});
    if (fwd == half.end() || bwd == half.end())
      return fmt::format("edge {} ({}, {}) is not shared by exactly two faces with opposite directions", e,
                         c.edges[e][0], c.edges[e][1]);
    if (c.edge_faces[e] != std::array<int, 2>{fwd->second, bwd->second})
      return fmt::format("edge_faces of edge {} disagree with the faces", e);
  }
  if (half.size() != 2 * c.edges.size()) return "faces use edges missing from the edge list";
  return "";
}

std::string check_vertex_edges(const ConvexCore &c) {
  const int nv = c.num_vertices();
  if (static_cast<int>(c.vertex_edge_offsets.size()) != nv + 1 || c.vertex_edge_offsets[0] != 0 ||
      c.vertex_edge_offsets[nv] != static_cast<int>(c.vertex_edges.size()))
    return "vertex_edge_offsets does not fit the vertices";
  std::vector<std::vector<int>> expected(nv);
  for (int e = 0; e < c.num_edges(); ++e) {
    expected[c.edges[e][0]].push_back(e);
    expected[c.edges[e][1]].push_back(e);
  }
  for (int v = 0; v < nv; ++v) {
    const int begin = c.vertex_edge_offsets[v], end = c.vertex_edge_offsets[v + 1];
    if (end < begin || !std::equal(expected[v].begin(), expected[v].end(), c.vertex_edges.begin() + begin,
                                   c.vertex_edges.begin() + end))
      return fmt::format("vertex_edges of vertex {} do not list its incident edges", v);
    if (c.kind != CoreKind::Point && expected[v].empty()) return fmt::format("vertex {} is on no edge", v);
  }
  return "";
}

// Unit normals; planar faces; each face a convex polygon, counter-clockwise about its normal.
std::string check_face_geometry(const ConvexCore &c, CoreTolerance tol, Real diam) {
  for (int f = 0; f < c.num_faces(); ++f) {
    const Vec3 n = c.face_normals[f];
    if (!(std::abs(norm(n) - 1) <= 1e-9))
      return fmt::format("normal of face {} {} is not a unit vector", f, fmt_vec(n));
    const int size = c.face_size(f);
    const Real d = dot(n, c.vertices[vertex_of(c, f, 0)]);
    for (int k = 0; k < size; ++k) {
      const Vec3 p = c.vertices[vertex_of(c, f, k)];
      if (std::abs(dot(n, p) - d) > tol.planarity * diam)
        return fmt::format("face {} is not planar: vertex {} is {:.3g} off its plane", f, vertex_of(c, f, k),
                           dot(n, p) - d);
      const Vec3 turn = cross(p - c.vertices[vertex_of(c, f, k - 1)], c.vertices[vertex_of(c, f, k + 1)] - p);
      if (dot(turn, n) < -tol.convexity * diam * diam)
        return fmt::format("face {} turns clockwise about its normal at vertex {} (wrong orientation or not convex)", f,
                           vertex_of(c, f, k));
    }
    Vec3 area{0, 0, 0};
    for (int k = 0; k < size; ++k) area += cross(c.vertices[vertex_of(c, f, k)], c.vertices[vertex_of(c, f, k + 1)]);
    if (dot(area, n) <= 0) return fmt::format("face {} is clockwise about its normal", f);
  }
  return "";
}

// Every vertex on or below every face plane: a convex core with outward normals.
std::string check_convexity(const ConvexCore &c, CoreTolerance tol, Real diam) {
  for (int f = 0; f < c.num_faces(); ++f) {
    const Vec3 n = c.face_normals[f];
    const Real d = dot(n, c.vertices[vertex_of(c, f, 0)]);
    for (int v = 0; v < c.num_vertices(); ++v) {
      const Real h = dot(n, c.vertices[v]) - d;
      if (h > tol.convexity * diam)
        return fmt::format("vertex {} is {:.3g} above the plane of face {} (not convex or normal not outward)", v, h,
                           f);
    }
  }
  return "";
}

} // namespace

std::string check_core(const ConvexCore &core, CoreTolerance tol) {
  std::string msg = check_structure(core);
  if (msg.empty()) msg = check_counts(core);
  if (msg.empty() && core.kind == CoreKind::Segment && !(norm2(core.vertices[1] - core.vertices[0]) > 0))
    msg = "segment has zero length";
  if (msg.empty()) msg = check_edges(core);
  if (msg.empty()) msg = check_vertex_edges(core);
  const Real diam = msg.empty() ? diameter(core) : 0;
  if (msg.empty()) msg = check_face_geometry(core, tol, diam);
  if (msg.empty()) msg = check_convexity(core, tol, diam);
  return msg;
}

} // namespace polydem::geometry
