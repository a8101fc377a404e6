// Face clean-up after qhull: merge coplanar neighbours, drop non-corner vertices.

#include <algorithm>
#include <map>
#include <numeric>

#include "hull_internal.hpp"
#include "polydem/core/error.hpp"

namespace polydem::geometry::detail {

namespace {

using HalfEdge = std::array<int, 2>;

// Directed half-edge (a, b) -> face.
std::map<HalfEdge, int> half_edge_faces(const std::vector<HullFace> &faces) {
  std::map<HalfEdge, int> half;
  for (int f = 0; f < static_cast<int>(faces.size()); ++f) {
    const auto &ids = faces[f].ids;
    for (std::size_t k = 0; k < ids.size(); ++k)
      if (!half.emplace(HalfEdge{ids[k], ids[(k + 1) % ids.size()]}, f).second)
        throw Error("convex_hull: qhull facets are not consistently oriented");
  }
  return half;
}

// Region growing: a cluster of faces with one plane (area-weighted normal through the mean of
// its vertices); a neighbour joins when all its vertices lie within tol of that plane. Testing
// against the cluster's plane, not face against face, keeps tilted slivers from chaining two
// distinct planes together.
class PlaneCluster {
public:
  PlaneCluster(const std::vector<Vec3> &points, Real tol) : points_(points), tol_(tol) {}

  void add(const HullFace &face, const Vec3 &area) {
    area_sum_ += area;
    for (int id : face.ids) point_sum_ += points_[id];
    count_ += static_cast<Real>(face.ids.size());
  }
  bool accepts(const HullFace &face, const Vec3 &area) const {
    const Vec3 n = normalized(area_sum_);
    if (dot(n, area) <= 0) return false;
    const Real d = dot(n, point_sum_) / count_;
    for (int id : face.ids)
      if (std::abs(dot(n, points_[id]) - d) > tol_) return false;
    return true;
  }

private:
  const std::vector<Vec3> &points_;
  Real tol_;
  Vec3 area_sum_{0, 0, 0}, point_sum_{0, 0, 0};
  Real count_ = 0;
};

// Grows clusters from the largest faces first; returns each face's cluster id.
std::vector<int> grow_clusters(const std::vector<HullFace> &faces, const std::vector<Vec3> &points,
                               const std::map<HalfEdge, int> &half, Real tol) {
  const int nf = static_cast<int>(faces.size());
  std::vector<Vec3> area(nf);
  for (int f = 0; f < nf; ++f) area[f] = newell_normal(faces[f].ids, points);
  std::vector<int> order(nf), cluster(nf, -1);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return norm2(area[a]) > norm2(area[b]); });
  for (int seed : order) {
    if (cluster[seed] >= 0) continue;
    PlaneCluster plane(points, tol);
    plane.add(faces[seed], area[seed]);
    cluster[seed] = seed;
    std::vector<int> queue{seed};
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const auto &ids = faces[queue[q]].ids;
      for (std::size_t k = 0; k < ids.size(); ++k) {
        const int g = half.at({ids[(k + 1) % ids.size()], ids[k]});
        if (cluster[g] >= 0 || !plane.accepts(faces[g], area[g])) continue;
        plane.add(faces[g], area[g]);
        cluster[g] = seed;
        queue.push_back(g);
      }
    }
  }
  return cluster;
}

// The boundary cycle of a cluster: its half-edges whose twin lies outside the cluster. Empty
// when the boundary is not one simple cycle (e.g. a ring of faces around a bump).
std::vector<int> cluster_boundary(const std::vector<int> &members, const std::vector<HullFace> &faces,
                                  const std::map<HalfEdge, int> &half, const std::vector<int> &cluster) {
  std::map<int, int> next;
  const int c = cluster[members.front()];
  for (int f : members) {
    const auto &ids = faces[f].ids;
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const int a = ids[k], b = ids[(k + 1) % ids.size()];
      if (cluster[half.at({b, a})] == c) continue;
      if (!next.emplace(a, b).second) return {};
    }
  }
  if (next.size() < 3) return {};
  std::vector<int> cycle{next.begin()->first};
  for (int v = next.begin()->second; v != cycle.front(); v = next.at(v)) {
    cycle.push_back(v);
    if (cycle.size() > next.size()) return {};
  }
  if (cycle.size() != next.size()) return {};
  return cycle;
}

} // namespace

Vec3 newell_normal(const std::vector<int> &ids, const std::vector<Vec3> &points) {
  Vec3 n{0, 0, 0};
  const Vec3 o = points[ids.front()];
  for (std::size_t k = 0; k < ids.size(); ++k) n += cross(points[ids[k]] - o, points[ids[(k + 1) % ids.size()]] - o);
  return n;
}

bool is_collinear(const Vec3 &a, const Vec3 &p, const Vec3 &b, Real tol) {
  const Vec3 ab = b - a;
  const Real len = norm(ab);
  if (len == 0) return norm(p - a) <= tol;
  return norm(cross(ab, p - a)) <= tol * len;
}

bool merge_coplanar_faces(std::vector<HullFace> &faces, const std::vector<Vec3> &points, Real tol) {
  const auto half = half_edge_faces(faces);
  for (const auto &entry : half)
    if (!half.contains({entry.first[1], entry.first[0]}))
      throw Error("convex_hull: qhull facets do not form a closed surface");
  const std::vector<int> cluster = grow_clusters(faces, points, half, tol);
  std::map<int, std::vector<int>> members;
  for (int f = 0; f < static_cast<int>(faces.size()); ++f) members[cluster[f]].push_back(f);
  if (members.size() == faces.size()) return false;
  std::vector<HullFace> out;
  bool merged = false;
  for (const auto &[c, list] : members) {
    std::vector<int> cycle = list.size() > 1 ? cluster_boundary(list, faces, half, cluster) : std::vector<int>{};
    if (cycle.empty()) {
      for (int f : list) out.push_back(faces[f]);
      continue;
    }
    HullFace face;
    face.ids = std::move(cycle);
    face.normal = normalized(newell_normal(face.ids, points));
    out.push_back(std::move(face));
    merged = true;
  }
  faces = std::move(out);
  return merged;
}

bool remove_collinear_vertices(std::vector<HullFace> &faces, const std::vector<Vec3> &points, Real tol) {
  for (bool removed = false;; removed = true) {
    std::map<int, std::array<int, 2>> count; // id -> {faces holding it, faces where it is collinear}
    for (const auto &face : faces) {
      const auto &ids = face.ids;
      const std::size_t n = ids.size();
      for (std::size_t k = 0; k < n; ++k) {
        auto &c = count[ids[k]];
        ++c[0];
        if (is_collinear(points[ids[(k + n - 1) % n]], points[ids[k]], points[ids[(k + 1) % n]], tol)) ++c[1];
      }
    }
    std::vector<char> drop(points.size(), 0);
    bool any = false;
    for (const auto &[id, c] : count)
      if (c[0] == c[1]) {
        drop[id] = 1;
        any = true;
      }
    if (!any) return removed;
    for (auto &face : faces) {
      std::erase_if(face.ids, [&](int id) { return drop[id] != 0; });
      if (face.ids.size() >= 3) face.normal = normalized(newell_normal(face.ids, points));
    }
    // A sliver whose apex was a non-corner vertex (a point a hair off a hull edge) collapses
    // onto the edge: its neighbours now share that edge directly, so the surface stays closed.
    std::erase_if(faces, [](const HullFace &face) { return face.ids.size() < 3; });
  }
}

} // namespace polydem::geometry::detail
