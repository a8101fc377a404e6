// The World's parallel pieces (world.hpp, "Parallel"): the share of the bodies at start, the
// partition of the cell grid, migration with the contact histories, the ghost halo (full at a
// rebuild, state only each step), the contributions returned to bodies owned elsewhere, the
// collective agreement on errors, and the gathers behind the collective observers.
// With a serial Comm every exchange is a local copy and nothing calls MPI.

#include <algorithm>
#include <numeric>

#include <fmt/format.h>

#include "polydem/domain/halo.hpp"
#include "polydem/sim/world.hpp"
#include "world_shape.hpp"

namespace polydem::sim {

namespace {

/// A body moving to another rank.
struct Migrant {
  particles::Particle p;
  Vec3 axis;
  char big;
};

struct GhostInit {
  particles::Particle p;
  char big;
};

struct ReturnKey {
  Gid target, partner, code;
};

struct CellCost {
  int cell;
  std::int64_t cost;
};

/// The partition's cost model (docs/architecture.md §9.3), in units of about 2.5 CPU cycles of the
/// work each item took per step, measured pair by pair on the loaded demo bed. (Units this fine
/// keep the partitioners' weight of 1 per empty cell small beside the bodies' costs.)
constexpr std::int64_t kBodyCost = 280;     ///< a body: integration and its share of the neighbour phase
constexpr std::int64_t kApartPairCost = 10; ///< a pair whose cache proves it apart
constexpr std::int64_t kNearPairCost = 240; ///< a pair (or wall candidate) looked at …
constexpr std::int64_t kListedCost = 10;    ///< … plus this per listed feature pair
constexpr std::int64_t kContactCost = 100;  ///< per feature contact: its law
constexpr std::int64_t kPatchCost = 1240;   ///< a face–face pressure patch: its polygon and integrals

/// The cost of one pair or wall candidate at the last force evaluation.
std::int64_t contact_cost(bool apart, int listed, int contacts, bool patch) {
  if (apart) return kApartPairCost;
  return kNearPairCost + kListedCost * listed + kContactCost * contacts + (patch ? kPatchCost : 0);
}

} // namespace

bool World::is_big_gid(Gid g) const { return std::binary_search(big_gids_.begin(), big_gids_.end(), g); }

Gid World::computing_body(Gid a, Gid b) const { return a < 0 || is_big_gid(a) ? b : a; }

void World::remove_body(int i) {
  // The store moves its last owned body into i; the per-body vectors follow (ghosts are dropped).
  big_.resize(store_.n_owned());
  const int last = store_.n_owned() - 1;
  axes_[i] = axes_[last];
  big_[i] = big_[last];
  axes_.pop_back();
  big_.pop_back();
  store_.remove_owned(i);
}

void World::keep_my_share() {
  const parallel::Comm &c = opt_.comm;
  for (int i = 0; i < store_.n_owned(); ++i)
    if (big_[i]) big_gids_.push_back(store_.gid[i]);
  std::sort(big_gids_.begin(), big_gids_.end());
  if (c.serial()) return;
  // Every rank holds every body: keep every size()-th one; the first partition sends them home.
  for (int i = store_.n_owned() - 1; i >= 0; --i) {
    if (i % c.size() == c.rank()) continue;
    remove_body(i);
  }
}

void World::partition_cells(bool first) {
  const parallel::Comm &c = opt_.comm;
  if (c.serial()) {
    cell_owner_.assign(grid_.count(), 0);
    if (first) ++partitions_;
    return;
  }
  // Cost per cell, summed over the ranks (integers: every rank gets the same sums).
  std::vector<std::int64_t> per_body(store_.n_owned(), kBodyCost);
  const int n_owned = store_.n_owned();
  // Each pair's cost goes to the body that computes it (not a big one); the arrays are those of
  // the last force evaluation (none before the first).
  if (pair_patch_.size() == pairs_.size())
    for (size_t p = 0; p < pairs_.size(); ++p) {
      const contact::PairCache &cache = caches_[p];
      const int a = pairs_[p].a, i = a < n_owned && !big_[a] ? a : pairs_[p].b;
      if (i >= n_owned || big_[i]) continue;
      per_body[i] += contact_cost(cache.state == contact::PairCache::State::Apart,
                                  cache.count[0] + cache.count[1] + cache.count[2],
                                  contact_offsets_[p + 1] - contact_offsets_[p], pair_patch_[p] >= 0);
    }
  if (wall_patch_.size() == wall_candidates_.size())
    for (size_t k = 0; k < wall_candidates_.size(); ++k)
      per_body[wall_candidates_[k][0]] +=
          contact_cost(false, 0, wall_offsets_[k + 1] - wall_offsets_[k], wall_patch_[k] >= 0);
  std::vector<CellCost> mine;
  for (int i = 0; i < store_.n_owned(); ++i)
    if (!big_[i]) mine.push_back({grid_.cell_of(store_.x[i]), per_body[i]});
  std::vector<std::int64_t> cost(grid_.count(), 0);
  for (const CellCost &e : c.allgather<CellCost>(mine)) cost[e.cell] += e.cost;
  if (!first) {
    imbalance_ = domain::imbalance(cell_owner_, cost, c.size());
    // The first partition saw the bodies only: the first build with pair costs may redo it.
    const bool due = !costed_partition_ || steps_ - partitioned_at_ >= opt_.domain.rebalance_every;
    if (!due || imbalance_ <= opt_.domain.rebalance_threshold) return;
  }
  // One rank partitions and broadcasts, so every rank holds the very same owners.
  std::vector<int> owner;
  std::string error;
  if (c.root()) try {
      owner = domain::partition(grid_, cost, c.size(), opt_.domain.partitioner);
    } catch (const std::exception &e) {
      error = e.what();
    }
  c.broadcast(error, 0);
  POLYDEM_VERIFY(error.empty(), error);
  c.broadcast(owner, 0);
  cell_owner_ = std::move(owner);
  imbalance_ = domain::imbalance(cell_owner_, cost, c.size());
  partitioned_at_ = steps_;
  costed_partition_ = !first;
  ++partitions_;
}

void World::migrate() {
  const parallel::Comm &c = opt_.comm;
  if (c.serial()) return;
  std::vector<std::vector<Migrant>> out(c.size());
  std::vector<std::vector<interactions::ContactHistory::Entry>> histories(c.size());
  std::vector<int> leaving_rank(store_.n_owned(), -1);
  for (int i = 0; i < store_.n_owned(); ++i) {
    const int r = cell_owner_[grid_.cell_of(store_.x[i])];
    if (r != c.rank()) leaving_rank[i] = r;
  }
  for (int i = 0; i < store_.n_owned(); ++i)
    if (leaving_rank[i] >= 0) out[leaving_rank[i]].push_back({store_.get(i), axes_[i], big_[i]});
  // The histories of the pairs a leaving body computes go with it.
  for (int r = 0; r < c.size(); ++r) {
    if (out[r].empty()) continue;
    std::vector<Gid> gids;
    for (const Migrant &m : out[r]) gids.push_back(m.p.gid);
    std::sort(gids.begin(), gids.end());
    history_.extract(
        [&](const interactions::ContactKey &k) {
          return std::binary_search(gids.begin(), gids.end(), computing_body(k.gid_a, k.gid_b));
        },
        histories[r]);
  }
  big_.resize(store_.n_owned()); // the ghosts' flags go: arrivals are appended to the owned ones
  for (int i = store_.n_owned() - 1; i >= 0; --i) {
    if (leaving_rank[i] < 0) continue;
    remove_body(i);
  }
  for (const auto &from : c.exchange(out))
    for (const Migrant &m : from) {
      store_.add_owned(m.p);
      axes_.push_back(m.axis);
      big_.push_back(m.big);
    }
  std::vector<interactions::ContactHistory::Entry> arrived;
  for (const auto &from : c.exchange(histories)) arrived.insert(arrived.end(), from.begin(), from.end());
  history_.insert(arrived);
}

void World::exchange_ghosts() {
  const parallel::Comm &c = opt_.comm;
  const int n_owned = store_.n_owned();
  store_.clear_ghosts();
  big_.resize(n_owned);
  halo_send_.assign(c.size(), {});
  std::vector<std::vector<GhostInit>> out(c.size());
  std::vector<domain::Target> targets;
  for (int i = 0; i < n_owned; ++i) {
    targets.clear();
    if (big_[i]) {
      for (int r = 0; r < c.size(); ++r)
        if (r != c.rank()) targets.push_back({r, {0, 0, 0}});
    } else {
      domain::halo_targets(grid_, cell_owner_, grid_.cell_of(store_.x[i]), c.rank(), targets);
    }
    for (const domain::Target &t : targets) {
      particles::Particle p = store_.get(i);
      p.image = t.k;
      out[t.rank].push_back({p, big_[i]});
      halo_send_[t.rank].push_back(i);
    }
  }
  const std::vector<std::vector<GhostInit>> in = c.exchange(out);
  halo_recv_.assign(c.size(), 0);
  ghost_owner_.clear();
  ghost_rank_.clear();
  for (int r = 0; r < c.size(); ++r) {
    halo_recv_[r] = static_cast<int>(in[r].size());
    for (size_t k = 0; k < in[r].size(); ++k) {
      store_.add_ghost(in[r][k].p);
      big_.push_back(in[r][k].big);
      // A periodic image of my own body refers to it; another rank's body to its ghost.
      ghost_owner_.push_back(r == c.rank() ? halo_send_[r][k] : store_.size() - 1);
      ghost_rank_.push_back(r);
    }
  }
}

void World::update_ghosts() {
  const parallel::Comm &c = opt_.comm;
  // Kept buffers: ~100 bytes per ghost each step, no allocation once the halo has settled.
  std::vector<std::vector<GhostState>> &out = ghost_out_, &in = ghost_in_;
  out.resize(c.size());
  for (int r = 0; r < c.size(); ++r) {
    out[r].clear();
    for (const int i : halo_send_[r]) out[r].push_back({store_.x[i], store_.q[i], store_.v[i], store_.omega[i]});
  }
  c.exchange(out, halo_recv_, in); // the plan: no collective
  int g = store_.n_owned();
  for (int r = 0; r < c.size(); ++r) {
    POLYDEM_VERIFY(static_cast<int>(in[r].size()) == halo_recv_[r],
                   fmt::format("halo update: rank {} sent {} ghosts, {} expected", r, in[r].size(), halo_recv_[r]));
    for (const GhostState &s : in[r]) {
      store_.x[g] = s.x;
      store_.q[g] = s.q;
      store_.v[g] = s.v;
      store_.omega[g++] = s.omega;
    }
  }
}

void World::build_returns() {
  const parallel::Comm &c = opt_.comm;
  const int n_owned = store_.n_owned();
  return_send_.assign(c.size(), {});
  std::vector<std::vector<ReturnKey>> keys(c.size());
  for (int p = 0; p < static_cast<int>(pairs_.size()); ++p) {
    const auto [a, b, dk] = pairs_[p];
    const Gid code = pair_keys_[p][2];
    if (a >= n_owned) {
      const int r = ghost_rank_[a - n_owned];
      return_send_[r].push_back({p, 1});
      keys[r].push_back({store_.gid[a], store_.gid[b], code});
    }
    if (b >= n_owned) {
      const int r = ghost_rank_[b - n_owned];
      return_send_[r].push_back({p, -1});
      keys[r].push_back({store_.gid[b], store_.gid[a], code});
    }
  }
  remote_slots_.clear();
  return_recv_.assign(c.size(), 0);
  const std::vector<std::vector<ReturnKey>> arrived = c.exchange(keys);
  for (int r = 0; r < c.size(); ++r) return_recv_[r] = static_cast<int>(arrived[r].size());
  for (const auto &from : arrived)
    for (const ReturnKey &k : from) {
      const int i = store_.index_of(k.target);
      POLYDEM_VERIFY(i >= 0,
                     fmt::format("a contribution to body gid {} arrived at a rank that does not own it", k.target));
      remote_slots_.push_back({i, k.partner, k.code});
    }
  remote_terms_.assign(remote_slots_.size(), Term{});
}

void World::exchange_returns() {
  const parallel::Comm &c = opt_.comm;
  if (remote_slots_.empty() && c.serial()) return;
  std::vector<std::vector<Term>> &out = return_out_, &in = return_in_; // kept, as the halo's
  out.resize(c.size());
  for (int r = 0; r < c.size(); ++r) {
    out[r].clear();
    for (const auto [p, sign] : return_send_[r]) {
      const interactions::PairResult &res = pair_results_[p];
      out[r].push_back(sign > 0 ? Term{res.force_a, res.torque_a} : Term{-res.force_a, res.torque_b});
    }
  }
  c.exchange(out, return_recv_, in); // the plan: no collective
  size_t k = 0;
  for (const auto &from : in)
    for (const Term &t : from) remote_terms_[k++] = t;
  POLYDEM_VERIFY(k == remote_slots_.size(),
                 fmt::format("contributions: {} arrived, {} expected", k, remote_slots_.size()));
}

void World::agree(std::exception_ptr local) const {
  const parallel::Comm &c = opt_.comm;
  if (c.serial()) {
    if (local) std::rethrow_exception(local);
    return;
  }
  const int who = c.first(local != nullptr);
  if (who < 0) return;
  std::string message;
  if (c.rank() == who) try {
      std::rethrow_exception(local);
    } catch (const Unstable &e) {
      message = std::string("U") + e.what();
    } catch (const std::exception &e) {
      message = std::string("E") + e.what();
    }
  c.broadcast(message, who);
  const std::string text = fmt::format("rank {}: {}", who, message.substr(1));
  if (message[0] == 'U') throw Unstable(text);
  throw CollectiveError(text);
}

std::vector<particles::Particle> World::gather() const {
  std::vector<particles::Particle> mine;
  mine.reserve(store_.n_owned());
  for (int i = 0; i < store_.n_owned(); ++i) mine.push_back(store_.get(i));
  std::vector<particles::Particle> all = opt_.comm.allgather<particles::Particle>(mine);
  std::sort(all.begin(), all.end(), [](const auto &x, const auto &y) { return x.gid < y.gid; });
  return all;
}

World::BodyState World::body(Gid gid) const {
  const int i = store_.index_of(gid);
  const bool mine = i >= 0 && i < store_.n_owned();
  const int who = opt_.comm.first(mine);
  POLYDEM_VERIFY(who >= 0, fmt::format("no body with gid {}", gid));
  std::vector<BodyState> s;
  if (mine) s.push_back({store_.get(i), load_on(i)});
  opt_.comm.broadcast(s, who);
  return s.at(0);
}

World::HaloStats World::halo_stats() const {
  const parallel::Comm &c = opt_.comm;
  HaloStats h;
  for (int r = 0; r < c.size(); ++r) {
    if (r == c.rank()) continue;
    h.ghosts += halo_recv_[r];
    const auto halo = static_cast<std::int64_t>(halo_send_[r].size()),
               back = static_cast<std::int64_t>(return_send_[r].size());
    h.messages += (halo > 0) + (back > 0);
    h.bytes += halo * static_cast<std::int64_t>(sizeof(GhostState)) + back * static_cast<std::int64_t>(sizeof(Term));
  }
  return {c.sum(h.ghosts), c.sum(h.messages), c.sum(h.bytes)};
}

std::int64_t World::bodies() const { return opt_.comm.sum(std::int64_t{store_.n_owned()}); }

} // namespace polydem::sim
