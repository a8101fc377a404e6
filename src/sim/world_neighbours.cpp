// The World's neighbour phase: wrap, periodic images, Verlet list, pair list in gid order, the
// per-particle canonical summation order, and the narrow-phase caches carried over by gid.

#include <algorithm>
#include <tuple>

#include <fmt/format.h>

#include "polydem/boundaries/periodic_images.hpp"
#include "polydem/sim/world.hpp"
#include "world_shape.hpp"

namespace polydem::sim {

bool World::needs_rebuild() const {
  const Real limit2 = Real(0.25) * opt_.skin * opt_.skin;
  for (int i = 0; i < store_.n_owned(); ++i)
    if (norm2(store_.x[i] - x_at_build_[i]) > limit2) return true;
  for (size_t w = 0; w < walls_.size(); ++w)
    if (norm2(walls_[w].plane.point - wall_at_build_[w]) > limit2) return true;
  return false;
}

void World::rebuild() {
  boundaries::wrap_owned(store_, opt_.box);
  Real r_max = 0;
  for (int i = 0; i < store_.n_owned(); ++i)
    r_max = std::max(r_max, store_.scale[i] * shapes_[store_.shape[i]]->tmpl.bounding_radius);
  const Real halo = 2 * r_max + opt_.skin;
  boundaries::check_periodic_box(opt_.box, halo);
  boundaries::add_periodic_images(store_, opt_.box, halo, ghost_owner_);
  std::vector<Vec3> at(store_.size());
  std::vector<Real> radius(store_.size());
  for (int i = 0; i < store_.size(); ++i) {
    at[i] = boundaries::image_position(store_, opt_.box, i);
    radius[i] = store_.scale[i] * shapes_[store_.shape[i]]->tmpl.bounding_radius;
  }
  verlet_.build(at, radius, opt_.skin);
  build_pairs();
  build_wall_candidates();
  build_order();
  x_at_build_.assign(store_.x.begin(), store_.x.begin() + store_.n_owned());
  wall_at_build_.clear();
  for (const WallInit &w : walls_) wall_at_build_.push_back(w.plane.point);
}

void World::build_pairs() {
  const int n_owned = store_.n_owned();
  const auto owner = [&](int i) { return i < n_owned ? i : ghost_owner_[i - n_owned]; };
  std::vector<std::tuple<Gid, Gid, Pair>> found;
  for (const neighbor::NeighborPair &np : verlet_.pairs()) {
    if (np.i >= n_owned && np.j >= n_owned) continue; // ghost–ghost: another pair's image
    const int oi = owner(np.i), oj = owner(np.j);
    // (owned i, image of j) and (owned j, image of i) are one pair: keep it from the lower gid.
    if (np.j >= n_owned && store_.gid[np.i] > store_.gid[oj]) continue;
    if (np.i >= n_owned && store_.gid[np.j] > store_.gid[oi]) continue;
    const bool i_first = store_.gid[oi] < store_.gid[oj];
    const int a = i_first ? np.i : np.j, b = i_first ? np.j : np.i;
    particles::Image dk;
    for (int k = 0; k < 3; ++k) dk[k] = static_cast<std::int8_t>(store_.image[b][k] - store_.image[a][k]);
    found.emplace_back(store_.gid[owner(a)], store_.gid[owner(b)], Pair{owner(a), owner(b), dk});
  }
  std::sort(found.begin(), found.end(), [](const auto &x, const auto &y) {
    return std::tie(std::get<0>(x), std::get<1>(x)) < std::tie(std::get<0>(y), std::get<1>(y));
  });
  // Carry each surviving pair's narrow-phase cache over, matched by gids.
  std::vector<std::array<Gid, 2>> gids;
  std::vector<Pair> pairs;
  std::vector<contact::PairCache> caches;
  gids.reserve(found.size());
  pairs.reserve(found.size());
  caches.reserve(found.size());
  size_t old = 0;
  for (const auto &[ga, gb, p] : found) {
    const std::array<Gid, 2> g{ga, gb};
    POLYDEM_VERIFY(gids.empty() || gids.back() < g,
                   fmt::format("pair ({}, {}) found twice: the periodic box is too small", ga, gb));
    while (old < pair_gids_.size() && pair_gids_[old] < g) ++old;
    caches.push_back(old < pair_gids_.size() && pair_gids_[old] == g ? caches_[old] : contact::PairCache{});
    gids.push_back(g);
    pairs.push_back(p);
  }
  pair_gids_ = std::move(gids);
  pairs_ = std::move(pairs);
  caches_ = std::move(caches);
}

void World::build_wall_candidates() {
  wall_candidates_.clear();
  for (int i = 0; i < store_.n_owned(); ++i) {
    const Real reach = store_.scale[i] * shapes_[store_.shape[i]]->tmpl.bounding_radius + opt_.skin;
    for (int w = 0; w < static_cast<int>(walls_.size()); ++w) {
      const contact::Wall &pl = walls_[w].plane;
      if (dot(pl.normal, store_.x[i] - pl.point) < reach + pl.radius) wall_candidates_.push_back({i, w});
    }
  }
}

void World::build_order() {
  const int n_owned = store_.n_owned();
  struct Entry {
    int particle;
    Gid partner;
    int pair, sign;
  };
  std::vector<Entry> e;
  e.reserve(2 * pairs_.size());
  for (int p = 0; p < static_cast<int>(pairs_.size()); ++p) {
    e.push_back({pairs_[p].a, store_.gid[pairs_[p].b], p, 1});
    e.push_back({pairs_[p].b, store_.gid[pairs_[p].a], p, -1});
  }
  std::sort(e.begin(), e.end(), [](const Entry &x, const Entry &y) {
    return std::tie(x.particle, x.partner) < std::tie(y.particle, y.partner);
  });
  order_offsets_.assign(n_owned + 1, 0);
  order_.clear();
  for (const Entry &x : e) {
    ++order_offsets_[x.particle + 1];
    order_.push_back({x.pair, x.sign});
  }
  for (int i = 0; i < n_owned; ++i) order_offsets_[i + 1] += order_offsets_[i];
  wall_order_offsets_.assign(n_owned + 1, 0);
  for (const auto &c : wall_candidates_) ++wall_order_offsets_[c[0] + 1];
  for (int i = 0; i < n_owned; ++i) wall_order_offsets_[i + 1] += wall_order_offsets_[i];
  // The walls' total forces are summed by particle gid, not by storage index (DESIGN.md §4).
  wall_sum_order_.resize(wall_candidates_.size());
  for (int k = 0; k < static_cast<int>(wall_candidates_.size()); ++k) wall_sum_order_[k] = k;
  std::sort(wall_sum_order_.begin(), wall_sum_order_.end(), [&](int x, int y) {
    return std::tuple(store_.gid[wall_candidates_[x][0]], wall_candidates_[x][1]) <
           std::tuple(store_.gid[wall_candidates_[y][0]], wall_candidates_[y][1]);
  });
}

} // namespace polydem::sim
