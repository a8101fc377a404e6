// The World's neighbour phase: wrap, periodic images, Verlet list, pair list in gid order, the
// per-particle canonical summation order, the narrow-phase caches carried over by gid, and the
// bodies' travel clocks (restarted at each build, advanced each step).

#include <algorithm>
#include <cmath>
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
  const bool first = cell_owner_.empty();
  boundaries::wrap_owned(store_, opt_.box);
  Real r_max = 0;
  for (int i = 0; i < store_.n_owned(); ++i)
    if (!big_[i]) r_max = std::max(r_max, store_.scale[i] * shapes_[store_.shape[i]]->tmpl.bounding_radius);
  r_max = opt_.comm.max(r_max);
  const Real halo = 2 * r_max + opt_.skin;
  boundaries::check_periodic_box(opt_.box, halo);
  // Cells of half the halo (stencil reach 2): finer pieces for the partitioner to balance.
  if (first) grid_ = domain::CellGrid::of(opt_.box, halo, 2);
  partition_cells(first);
  migrate();
  exchange_ghosts();
  std::exception_ptr failed;
  try {
    verlet_index_.clear();
    for (int i = 0; i < store_.size(); ++i)
      if (!big_[i]) verlet_index_.push_back(i);
    std::vector<Vec3> at(verlet_index_.size());
    std::vector<Real> radius(verlet_index_.size());
    for (size_t k = 0; k < verlet_index_.size(); ++k) {
      const int i = verlet_index_[k];
      at[k] = boundaries::image_position(store_, opt_.box, i);
      radius[k] = store_.scale[i] * shapes_[store_.shape[i]]->tmpl.bounding_radius;
    }
    verlet_.build(at, radius, opt_.skin);
    build_pairs();
  } catch (...) {
    failed = std::current_exception();
  }
  agree(failed);
  build_wall_candidates();
  build_returns();
  build_order();
  for (Load &l : loads_) {
    const int i = store_.index_of(l.gid);
    l.particle = i >= 0 && i < store_.n_owned() ? i : -1;
  }
  x_at_build_.assign(store_.x.begin(), store_.x.begin() + store_.n_owned());
  wall_at_build_.clear();
  for (const WallInit &w : walls_) wall_at_build_.push_back(w.plane.point);
  restart_travel();
}

void World::restart_travel() {
  travel_.assign(store_.size(), 0);
  travel_radius_.resize(store_.size());
  for (int i = 0; i < store_.size(); ++i)
    travel_radius_[i] = store_.scale[i] * shapes_[store_.shape[i]]->view.core_radius;
  travel_x_.assign(store_.x.begin(), store_.x.end());
  travel_q_.assign(store_.q.begin(), store_.q.end());
}

void World::advance_travel() {
  POLYDEM_VERIFY(travel_.size() == static_cast<size_t>(store_.size()),
                 "World: the bodies changed without a neighbour-list rebuild");
  for (int i = 0; i < store_.size(); ++i) {
    // A core point at r from the centre moves by |Δx| + |R(Δq) r − r| ≤ |Δx| + 2 |r| |vec(Δq)|.
    const Quat d = store_.q[i] * conj(travel_q_[i]);
    travel_[i] +=
        norm(store_.x[i] - travel_x_[i]) + 2 * travel_radius_[i] * std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    travel_x_[i] = store_.x[i];
    travel_q_[i] = store_.q[i];
  }
}

namespace {

Gid image_code(const particles::Image &k) { return (k[0] + 64) * 16384 + (k[1] + 64) * 128 + (k[2] + 64); }

} // namespace

void World::build_pairs() {
  const int n_owned = store_.n_owned();
  const auto owner = [&](int i) { return i < n_owned ? i : ghost_owner_[i - n_owned]; };
  std::vector<std::pair<PairKey, Pair>> found;
  for (const neighbor::NeighborPair &vp : verlet_.pairs()) {
    const neighbor::NeighborPair np{verlet_index_[vp.i], verlet_index_[vp.j], vp.image};
    if (np.i >= n_owned && np.j >= n_owned) continue; // ghost–ghost: another pair's image
    const int oi = owner(np.i), oj = owner(np.j);
    // (owned i, image of j) and (owned j, image of i) are one pair: keep it from the lower gid.
    if (np.j >= n_owned && store_.gid[np.i] > store_.gid[oj]) continue;
    if (np.i >= n_owned && store_.gid[np.j] > store_.gid[oi]) continue;
    const bool i_first = store_.gid[oi] < store_.gid[oj];
    const int a = i_first ? np.i : np.j, b = i_first ? np.j : np.i;
    particles::Image dk;
    for (int k = 0; k < 3; ++k) dk[k] = static_cast<std::int8_t>(store_.image[b][k] - store_.image[a][k]);
    found.push_back({{store_.gid[owner(a)], store_.gid[owner(b)], image_code(dk)}, Pair{owner(a), owner(b), dk}});
  }
  add_big_body_pairs(found);
  std::sort(found.begin(), found.end(), [](const auto &x, const auto &y) { return x.first < y.first; });
  // Carry each surviving pair's narrow-phase cache over, matched by its key.
  std::vector<PairKey> keys;
  std::vector<Pair> pairs;
  // Into the spare buffer, swapped in at the end: no fresh pages once the sizes have settled.
  std::vector<contact::PairCache> &caches = spare_caches_;
  caches.clear();
  keys.reserve(found.size());
  pairs.reserve(found.size());
  caches.reserve(found.size());
  size_t old = 0;
  for (const auto &[key, p] : found) {
    POLYDEM_VERIFY(keys.empty() || keys.back()[0] != key[0] || keys.back()[1] != key[1],
                   fmt::format("pair ({}, {}) found twice: the periodic box is too small", key[0], key[1]));
    while (old < pair_keys_.size() && pair_keys_[old] < key) ++old;
    caches.push_back(old < pair_keys_.size() && pair_keys_[old] == key ? caches_[old] : contact::PairCache{});
    caches.back().travel_limit = 0; // the travel clocks restart with the build
    keys.push_back(key);
    pairs.push_back(p);
  }
  pair_keys_ = std::move(keys);
  pairs_ = std::move(pairs);
  caches_.swap(caches);
  pair_results_.assign(pairs_.size(), interactions::PairResult{});
  lawed_.clear();
  pair_lists_.compact(caches_); // the lists in pair order; those of ended pairs dropped
}

void World::check_big_bodies() const {
  Real r_max = 0;
  for (int i = 0; i < store_.n_owned(); ++i)
    if (!big_[i]) r_max = std::max(r_max, store_.scale[i] * shapes_[store_.shape[i]]->tmpl.bounding_radius);
  const Real reach = r_max + opt_.skin;
  const Vec3 len = opt_.box.length();
  for (int b = 0; b < store_.n_owned(); ++b) {
    if (!big_[b]) continue;
    const geometry::ShapeTemplate &t = shapes_[store_.shape[b]]->tmpl;
    for (int a = 0; a < 3; ++a) {
      if (!opt_.box.periodic[a]) continue;
      Real lo = 0, hi = 0;
      for (const Vec3 &v : t.core.vertices) {
        const Real c = store_.scale[b] * rotate(store_.q[b], v)[a];
        lo = std::min(lo, c), hi = std::max(hi, c);
      }
      const Real extent = hi - lo;
      POLYDEM_VERIFY(extent < len[a] - 2 * reach || extent > len[a] + 2 * reach,
                     fmt::format("body gid {}: its core is {:g} m long along the periodic axis {} of length {:g} m; "
                                 "a big body must be shorter than L - 2(R + skin) = {:g} m or longer than "
                                 "L + 2(R + skin) = {:g} m (R = {:g} m the largest other bounding radius)",
                                 store_.gid[b], extent, "xyz"[a], len[a], len[a] - 2 * reach, len[a] + 2 * reach,
                                 r_max));
    }
  }
}

void World::add_big_body_pairs(std::vector<std::pair<PairKey, Pair>> &found) const {
  const int n_owned = store_.n_owned();
  const Vec3 len = opt_.box.length();
  for (int b = 0; b < store_.size(); ++b) { // big bodies: owned here or ghosts of another rank's
    if (!big_[b]) continue;
    const geometry::ShapeTemplate &tb = shapes_[store_.shape[b]]->tmpl;
    const Real sb = store_.scale[b];
    // A body that cannot rotate keeps its body-frame box; one that can is bounded by its sphere.
    const integration::Motion m = integration::motion_of(store_.flags[b]);
    const bool boxed = m == integration::Motion::Axis || m == integration::Motion::Fixed ||
                       (m == integration::Motion::Velocity && norm2(store_.omega[b]) == 0);
    Real lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    for (const Vec3 &v : tb.core.vertices)
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], sb * v[a]), hi[a] = std::max(hi[a], sb * v[a]);
    const Real rb = sb * tb.radius, Rb = sb * tb.bounding_radius;
    for (int i = 0; i < n_owned; ++i) {
      if (big_[i]) continue;
      const Real reach = store_.scale[i] * shapes_[store_.shape[i]]->tmpl.bounding_radius + opt_.skin;
      // The nearest image of the big body (big_body_images_ok() makes it the only one in reach).
      const Vec3 d = store_.x[i] - store_.x[b];
      particles::Image k{0, 0, 0};
      for (int a = 0; a < 3; ++a)
        if (opt_.box.periodic[a]) k[a] = static_cast<std::int8_t>(std::lround(d[a] / len[a]));
      const Vec3 r = d - opt_.box.shift(k); // the stone seen from image k of the body
      bool near = true;
      if (boxed) {
        const Vec3 l = rotate_inv(store_.q[b], r);
        for (int a = 0; a < 3; ++a) near = near && l[a] > lo[a] - rb - reach && l[a] < hi[a] + rb + reach;
      } else {
        near = norm(r) < Rb + reach;
      }
      if (!near) continue;
      // The pair in the lower-gid frame: dk is the image of the second body minus the first's.
      const bool stone_first = store_.gid[i] < store_.gid[b];
      particles::Image dk = k;
      if (!stone_first)
        for (int a = 0; a < 3; ++a) dk[a] = static_cast<std::int8_t>(-k[a]);
      const int pa = stone_first ? i : b, pb = stone_first ? b : i;
      found.push_back({{store_.gid[pa], store_.gid[pb], image_code(dk)}, Pair{pa, pb, dk}});
    }
  }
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
    Gid partner, code;
    int index, sign;
  };
  std::vector<Entry> e;
  e.reserve(2 * pairs_.size() + remote_slots_.size());
  for (int p = 0; p < static_cast<int>(pairs_.size()); ++p) {
    const auto [a, b, dk] = pairs_[p];
    if (a < n_owned) e.push_back({a, store_.gid[b], pair_keys_[p][2], p, 1});
    if (b < n_owned) e.push_back({b, store_.gid[a], pair_keys_[p][2], p, -1});
  }
  for (int k = 0; k < static_cast<int>(remote_slots_.size()); ++k)
    e.push_back({remote_slots_[k].particle, remote_slots_[k].partner, remote_slots_[k].code, k, 0});
  // By partner gid, then the pair's image code (one body met through several of a big body's
  // images): the pair-key order, whichever rank computed the pair.
  std::sort(e.begin(), e.end(), [](const Entry &x, const Entry &y) {
    return std::tie(x.particle, x.partner, x.code) < std::tie(y.particle, y.partner, y.code);
  });
  order_offsets_.assign(n_owned + 1, 0);
  order_.clear();
  for (const Entry &x : e) {
    ++order_offsets_[x.particle + 1];
    order_.push_back({x.index, x.sign});
  }
  for (int i = 0; i < n_owned; ++i) order_offsets_[i + 1] += order_offsets_[i];
  wall_order_offsets_.assign(n_owned + 1, 0);
  for (const auto &c : wall_candidates_) ++wall_order_offsets_[c[0] + 1];
  for (int i = 0; i < n_owned; ++i) wall_order_offsets_[i + 1] += wall_order_offsets_[i];
}

} // namespace polydem::sim
