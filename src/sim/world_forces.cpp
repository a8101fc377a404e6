// The World's force phases: narrow phase (feature contacts per pair and per wall candidate),
// contact laws (pair totals, history) and the assembly of each particle's force and torque in the
// canonical order (world.hpp).

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "polydem/sim/world.hpp"
#include "world_shape.hpp"

namespace polydem::sim {

namespace {

using integration::Motion;

bool is_inertial(std::uint32_t flags) {
  const Motion m = integration::motion_of(flags);
  return m == Motion::Free || m == Motion::Axis;
}

/// Appends a detection's contacts and, when some are face–face, its patch; returns the patch's
/// place in `patches`, else -1.
int append(std::vector<contact::FeatureContact> &all, std::vector<contact::FacePatch> &patches,
           const contact::ContactBuffer &buf) {
  all.insert(all.end(), buf.contacts, buf.contacts + buf.count);
  if (!contact::has_face_face({buf.contacts, static_cast<size_t>(buf.count)})) return -1;
  patches.push_back(buf.patch);
  return static_cast<int>(patches.size()) - 1;
}

const contact::FacePatch *patch_at(const std::vector<contact::FacePatch> &patches, const std::vector<int> &patch_of,
                                   size_t k) {
  return patch_of[k] >= 0 ? &patches[patch_of[k]] : nullptr;
}

} // namespace

contact::Pose World::pose(int i) const { return {store_.x[i], store_.q[i], store_.scale[i]}; }

void World::narrow_phase() {
  contact::FeatureContact scratch[contact::kMaxPairContacts];
  contact::ContactBuffer buf{scratch, contact::kMaxPairContacts, 0, contact::DetectStatus::Ok};
  const size_t n_pairs = pairs_.size();
  contacts_buf_.clear();
  contact_offsets_.resize(n_pairs + 1); // written by index: push_back's calls were ~2 % of a step
  contact_offsets_[0] = 0;
  patches_.clear();
  pair_patch_.resize(n_pairs);
  touching_.clear();
  if (pair_lists_.wasteful()) pair_lists_.compact(caches_);
  advance_travel();
  for (size_t p = 0; p < n_pairs; ++p) {
    // The caches are too many for the CPU caches: ask for the next pairs' ahead of time.
    if (p + 16 < n_pairs) __builtin_prefetch(&caches_[p + 16]);
    const auto [a, b, dk] = pairs_[p];
    const Real travel = travel_[a] + travel_[b];
    if (!opt_.reference_detector && contact::proven_apart(caches_[p], travel)) {
      contact_offsets_[p + 1] = static_cast<int>(contacts_buf_.size());
      pair_patch_[p] = -1;
      continue;
    }
    // B relative to A from unshifted coordinates plus the integer image offset (DESIGN.md §4).
    const contact::Pose pa{{0, 0, 0}, store_.q[a], store_.scale[a]};
    const contact::Pose pb{(store_.x[b] - store_.x[a]) + opt_.box.shift(dk), store_.q[b], store_.scale[b]};
    const contact::CoreView &va = shapes_[store_.shape[a]]->view, &vb = shapes_[store_.shape[b]]->view;
    if (opt_.reference_detector)
      contact::detect_reference(va, pa, vb, pb, detector_, buf);
    else
      contact::detect_fast(va, pa, vb, pb, detector_, caches_[p], pair_lists_, buf, travel);
    if (buf.status == contact::DetectStatus::CoresIntersect)
      throw Unstable(fmt::format("unstable at step {} (t = {:.6g} s): the cores of particles gid {} and {} "
                                 "intersect (overlap beyond both dilation radii); reduce the time step",
                                 steps_, time_, store_.gid[a], store_.gid[b]));
    POLYDEM_VERIFY(buf.status == contact::DetectStatus::Ok,
                   fmt::format("particles gid {} and {}: more than {} feature contacts", store_.gid[a], store_.gid[b],
                               contact::kMaxPairContacts));
    pair_patch_[p] = append(contacts_buf_, patches_, buf);
    contact_offsets_[p + 1] = static_cast<int>(contacts_buf_.size());
    if (buf.count > 0) touching_.push_back(static_cast<int>(p));
  }
  wall_contacts_.clear();
  wall_offsets_.assign(1, 0);
  wall_patches_.clear();
  wall_patch_.clear();
  for (const auto &[i, w] : wall_candidates_) {
    contact::detect_wall(shapes_[store_.shape[i]]->view, pose(i), walls_[w].plane, detector_, buf);
    if (buf.status == contact::DetectStatus::CoresIntersect)
      throw Unstable(fmt::format("unstable at step {} (t = {:.6g} s): particle gid {} passed through wall '{}'; "
                                 "reduce the time step",
                                 steps_, time_, store_.gid[i], walls_[w].name));
    wall_patch_.push_back(append(wall_contacts_, wall_patches_, buf));
    wall_offsets_.push_back(static_cast<int>(wall_contacts_.size()));
  }
}

interactions::PairSetup World::pair_setup(int a, int b) const {
  interactions::PairSetup s;
  s.law = &pair_law(store_.material[a], store_.material[b]);
  const bool fa = is_inertial(store_.flags[a]), fb = is_inertial(store_.flags[b]);
  const Real ma = store_.mass[a], mb = store_.mass[b];
  s.m_eff = fa && fb ? ma * mb / (ma + mb) : (fa ? ma : (fb ? mb : Real(0)));
  s.rho_a = store_.scale[a] * shapes_[store_.shape[a]]->tmpl.radius;
  s.rho_b = store_.scale[b] * shapes_[store_.shape[b]]->tmpl.radius;
  s.a = {store_.v[a], store_.omega[a]};
  s.b = {store_.v[b], store_.omega[b]};
  s.dt = opt_.dt;
  s.gid_a = store_.gid[a];
  s.gid_b = store_.gid[b];
  s.overlap_scale = std::min(s.rho_a, s.rho_b);
  return s;
}

void World::contact_laws() {
  history_.begin_step();
  contacts_ = 0;
  max_ratio_ = max_overlap_ = 0;
  int worst_pair = -1, worst_wall = -1; // where max δ/r is
  POLYDEM_VERIFY(pair_results_.size() == pairs_.size(), "World: the pairs changed without build_pairs");
  // Most listed pairs do not touch: only the last step's touching pairs need their results zeroed.
  for (const int p : lawed_) pair_results_[p] = interactions::PairResult{};
  for (const int p : touching_) {
    const std::span<const contact::FeatureContact> c(contacts_buf_.data() + contact_offsets_[p],
                                                     contacts_buf_.data() + contact_offsets_[p + 1]);
    interactions::PairResult &r = pair_results_[p];
    interactions::pair_forces(c, patch_at(patches_, pair_patch_, p), pair_setup(pairs_[p].a, pairs_[p].b), history_, r);
    contacts_ += r.contacts;
    max_overlap_ = std::max(max_overlap_, r.max_overlap);
    if (r.worst >= 0 && !(r.max_overlap_ratio <= max_ratio_)) max_ratio_ = r.max_overlap_ratio, worst_pair = p;
  }
  lawed_.assign(touching_.begin(), touching_.end());
  wall_results_.resize(wall_candidates_.size());
  for (size_t k = 0; k < wall_candidates_.size(); ++k) {
    const std::span<const contact::FeatureContact> c(wall_contacts_.data() + wall_offsets_[k],
                                                     wall_contacts_.data() + wall_offsets_[k + 1]);
    interactions::PairResult &r = wall_results_[k];
    if (c.empty()) {
      r = interactions::PairResult{};
      continue;
    }
    interactions::pair_forces(c, patch_at(wall_patches_, wall_patch_, k),
                              wall_setup(wall_candidates_[k][0], wall_candidates_[k][1]), history_, r);
    contacts_ += r.contacts;
    max_overlap_ = std::max(max_overlap_, r.max_overlap);
    if (r.worst >= 0 && !(r.max_overlap_ratio <= max_ratio_))
      max_ratio_ = r.max_overlap_ratio, worst_wall = int(k), worst_pair = -1;
  }
  history_.end_step();
  if (!(max_ratio_ <= 1)) throw Unstable(overlap_diagnostic(worst_pair, worst_wall));
}

std::string World::overlap_diagnostic(int pair, int wall) const {
  std::string what;
  if (pair >= 0) {
    const interactions::PairSetup s = pair_setup(pairs_[pair].a, pairs_[pair].b);
    const contact::FeatureContact &c = contacts_buf_[contact_offsets_[pair] + pair_results_[pair].worst];
    what = fmt::format("particles gid {} and {}: overlap {:.4g} m > dilation radius {:.4g} m", s.gid_a, s.gid_b,
                       c.overlap, s.overlap_scale);
  } else {
    const auto [i, w] = wall_candidates_[wall];
    const contact::FeatureContact &c = wall_contacts_[wall_offsets_[wall] + wall_results_[wall].worst];
    what = fmt::format("particle gid {} on wall '{}': overlap {:.4g} m > dilation radius {:.4g} m", store_.gid[i],
                       walls_[w].name, c.overlap, wall_setup(i, w).overlap_scale);
  }
  return fmt::format("unstable at step {} (t = {:.6g} s): {} (δ/r = {:.3g}); reduce the time step", steps_, time_, what,
                     max_ratio_);
}

Real World::elastic_energy() const {
  // Summed in pair-key order (walls first, by particle gid), whichever rank holds the pairs.
  struct Item {
    PairKey key;
    Real e;
  };
  std::vector<Item> mine;
  for (size_t p = 0; p < pairs_.size(); ++p)
    mine.push_back({pair_keys_[p],
                    interactions::pair_elastic_energy(
                        {contacts_buf_.data() + contact_offsets_[p], contacts_buf_.data() + contact_offsets_[p + 1]},
                        patch_at(patches_, pair_patch_, p), pair_setup(pairs_[p].a, pairs_[p].b))});
  for (size_t k = 0; k < wall_candidates_.size(); ++k) {
    const auto [i, w] = wall_candidates_[k];
    mine.push_back({{-1 - w, store_.gid[i], 0},
                    interactions::pair_elastic_energy(
                        {wall_contacts_.data() + wall_offsets_[k], wall_contacts_.data() + wall_offsets_[k + 1]},
                        patch_at(wall_patches_, wall_patch_, k), wall_setup(i, w))});
  }
  std::vector<Item> all = opt_.comm.allgather<Item>(mine);
  std::sort(all.begin(), all.end(), [](const Item &x, const Item &y) { return x.key < y.key; });
  Real e = 0;
  for (const Item &x : all) e += x.e;
  return e;
}

std::vector<interactions::ContactKey> World::feature_keys() const {
  std::vector<interactions::ContactKey> keys;
  for (size_t p = 0; p < pairs_.size(); ++p) {
    const interactions::PairSetup s = pair_setup(pairs_[p].a, pairs_[p].b);
    for (int k = contact_offsets_[p]; k < contact_offsets_[p + 1]; ++k)
      keys.push_back(interactions::contact_key(s.gid_a, s.gid_b, contacts_buf_[k]));
  }
  for (size_t k = 0; k < wall_candidates_.size(); ++k) {
    const interactions::PairSetup s = wall_setup(wall_candidates_[k][0], wall_candidates_[k][1]);
    for (int c = wall_offsets_[k]; c < wall_offsets_[k + 1]; ++c)
      keys.push_back(interactions::contact_key(s.gid_a, s.gid_b, wall_contacts_[c]));
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

ContactCensus World::census() const {
  ContactCensus c;
  const auto count = [&c](std::span<const contact::FeatureContact> cs) {
    bool face_face = false;
    for (const contact::FeatureContact &f : cs) {
      if (!(f.overlap > 0)) continue;
      if (f.face_face) {
        face_face = true;
        continue;
      }
      switch (f.type) {
      case contact::ContactType::VertexVertex:
      case contact::ContactType::VertexEdge:
        ++c.vertex_edge;
        break;
      case contact::ContactType::EdgeEdge:
        ++c.edge_edge;
        break;
      case contact::ContactType::VertexFace:
        ++c.vertex_face;
        break;
      }
    }
    c.face_face += face_face ? 1 : 0;
  };
  std::int64_t touching = 0, free_bodies = 0;
  for (size_t p = 0; p < pairs_.size(); ++p) {
    count({contacts_buf_.data() + contact_offsets_[p], contacts_buf_.data() + contact_offsets_[p + 1]});
    const bool both_free = integration::motion_of(store_.flags[pairs_[p].a]) == Motion::Free &&
                           integration::motion_of(store_.flags[pairs_[p].b]) == Motion::Free;
    if (both_free && pair_results_[p].contacts > 0) ++touching;
  }
  for (size_t k = 0; k < wall_candidates_.size(); ++k)
    count({wall_contacts_.data() + wall_offsets_[k], wall_contacts_.data() + wall_offsets_[k + 1]});
  for (int i = 0; i < store_.n_owned(); ++i) free_bodies += integration::motion_of(store_.flags[i]) == Motion::Free;
  const parallel::Comm &m = opt_.comm;
  c.vertex_edge = m.sum(c.vertex_edge);
  c.edge_edge = m.sum(c.edge_edge);
  c.vertex_face = m.sum(c.vertex_face);
  c.face_face = m.sum(c.face_face);
  touching = m.sum(touching);
  free_bodies = m.sum(free_bodies);
  c.coordination = free_bodies > 0 ? Real(2 * touching) / Real(free_bodies) : Real(0);
  return c;
}

interactions::PairSetup World::wall_setup(int i, int w) const {
  interactions::PairSetup s;
  s.law = &pair_law(store_.material[i], walls_[w].material);
  s.m_eff = is_inertial(store_.flags[i]) ? store_.mass[i] : Real(0);
  s.rho_a = store_.scale[i] * shapes_[store_.shape[i]]->tmpl.radius;
  s.a = {store_.v[i], store_.omega[i]};
  s.b = {walls_[w].velocity, {0, 0, 0}};
  s.dt = opt_.dt;
  s.gid_a = -1 - w; // wall keys sort before every particle pair
  s.gid_b = store_.gid[i];
  s.overlap_scale = s.rho_a;
  return s;
}

void World::assemble() {
  for (int i = 0; i < store_.n_owned(); ++i) {
    Vec3 f = is_inertial(store_.flags[i]) ? store_.mass[i] * opt_.gravity : Vec3{0, 0, 0}, t{0, 0, 0};
    for (int k = order_offsets_[i]; k < order_offsets_[i + 1]; ++k) {
      const auto [p, sign] = order_[k];
      if (sign == 0) { // computed on another rank (its B side arrives negated: the same bits)
        f += remote_terms_[p].force;
        t += remote_terms_[p].torque;
        continue;
      }
      const interactions::PairResult &r = pair_results_[p];
      if (sign > 0) {
        f += r.force_a;
        t += r.torque_a;
      } else {
        f -= r.force_a;
        t += r.torque_b;
      }
    }
    for (int k = wall_order_offsets_[i]; k < wall_order_offsets_[i + 1]; ++k) {
      f += wall_results_[k].force_a;
      t += wall_results_[k].torque_a;
    }
    if (opt_.drag > 0 && integration::motion_of(store_.flags[i]) == Motion::Free) {
      const Quat q = store_.q[i];
      f -= (opt_.drag * store_.mass[i]) * store_.v[i];
      const Vec3 w = rotate_inv(q, store_.omega[i]), in = store_.inertia[i];
      t -= opt_.drag * rotate(q, Vec3{in.x * w.x, in.y * w.y, in.z * w.z});
    }
    store_.force[i] = f;
    store_.torque[i] = t;
  }
  for (Load &l : loads_) {
    if (l.particle < 0) continue; // owned by another rank
    l.last = l.force(time_);
    store_.force[l.particle] += l.last;
  }
}

Vec3 World::wall_force(int w) const {
  // Summed by particle gid, not by storage index or rank (DESIGN.md §4).
  struct Item {
    Gid gid;
    Vec3 f;
  };
  std::vector<Item> mine;
  for (size_t k = 0; k < wall_candidates_.size(); ++k)
    if (wall_candidates_[k][1] == w) mine.push_back({store_.gid[wall_candidates_[k][0]], wall_results_[k].force_a});
  std::vector<Item> all = opt_.comm.allgather<Item>(mine);
  std::sort(all.begin(), all.end(), [](const Item &x, const Item &y) { return x.gid < y.gid; });
  Vec3 f{0, 0, 0};
  for (const Item &x : all) f -= x.f;
  return f;
}

void World::integrate_first_half() {
  for (int i = 0; i < store_.n_owned(); ++i)
    integration::step_first_half(integration::motion_of(store_.flags[i]),
                                 {store_.x[i], store_.v[i], store_.omega[i], store_.q[i]}, store_.force[i],
                                 store_.torque[i], store_.mass[i], store_.inertia[i], axes_[i], opt_.dt);
}

void World::integrate_second_half() {
  for (int i = 0; i < store_.n_owned(); ++i)
    integration::step_second_half(integration::motion_of(store_.flags[i]),
                                  {store_.x[i], store_.v[i], store_.omega[i], store_.q[i]}, store_.force[i],
                                  store_.torque[i], store_.mass[i], store_.inertia[i], axes_[i], opt_.dt);
}

} // namespace polydem::sim
