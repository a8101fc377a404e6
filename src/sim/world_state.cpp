// The World's dynamic state out (local_state) and back in (restart): what a checkpoint holds; and
// the contacts per body (for snapshots).
// A restart puts every body at its position of the last neighbour-list build, rebuilds from
// there (the same cells, ghosts, pair and wall lists as the original run's build: wrapping is a
// no-op on positions wrapped then), then moves the bodies to their current state and refreshes
// the ghosts. The forces of the last evaluation come from the state, so nothing is evaluated
// twice and the tangential springs advance exactly as in an uninterrupted run.

#include <algorithm>

#include <fmt/format.h>

#include "polydem/sim/world.hpp"

namespace polydem::sim {

DynamicState World::local_state() const {
  POLYDEM_VERIFY(started_, "World::local_state before start()");
  DynamicState s;
  s.time = time_;
  s.steps = steps_;
  for (int i = 0; i < store_.n_owned(); ++i)
    s.bodies.push_back({store_.gid[i], store_.x[i], store_.q[i], store_.v[i], store_.omega[i], store_.force[i],
                        store_.torque[i], x_at_build_[i]});
  std::sort(s.bodies.begin(), s.bodies.end(), [](const auto &a, const auto &b) { return a.gid < b.gid; });
  for (size_t w = 0; w < walls_.size(); ++w) {
    s.wall_points.push_back(walls_[w].plane.point);
    s.wall_points_at_build.push_back(wall_at_build_[w]);
  }
  for (int k = 0; k < history_.size(); ++k) s.contacts.push_back({history_.keys()[k], history_.states()[k]});
  return s;
}

void World::restart(const DynamicState &state) {
  POLYDEM_VERIFY(!started_, "World::restart after start()");
  POLYDEM_VERIFY(opt_.dt > 0, "World::restart: set_options() first");
  // Every rank holds every body here and checks the same things: the errors are alike everywhere.
  POLYDEM_VERIFY(
      static_cast<int>(state.bodies.size()) == store_.n_owned(),
      fmt::format("restart: the state holds {} bodies, the set-up {}", state.bodies.size(), store_.n_owned()));
  POLYDEM_VERIFY(
      state.wall_points.size() == walls_.size() && state.wall_points_at_build.size() == walls_.size(),
      fmt::format("restart: the state holds {} walls, the set-up {}", state.wall_points.size(), walls_.size()));
  POLYDEM_VERIFY(std::is_sorted(state.bodies.begin(), state.bodies.end(),
                                [](const auto &a, const auto &b) { return a.gid < b.gid; }),
                 "restart: the state's bodies are not sorted by gid");
  std::vector<Vec3> now(store_.n_owned());
  for (int i = 0; i < store_.n_owned(); ++i) {
    const Gid g = store_.gid[i];
    const auto it = std::lower_bound(state.bodies.begin(), state.bodies.end(), g,
                                     [](const DynamicState::Body &b, Gid x) { return b.gid < x; });
    POLYDEM_VERIFY(it != state.bodies.end() && it->gid == g,
                   fmt::format("restart: body gid {} of the set-up is not in the state", g));
    now[i] = it->x;
    store_.x[i] = it->x_at_build;
    store_.q[i] = it->q;
    store_.v[i] = it->v;
    store_.omega[i] = it->omega;
    store_.force[i] = it->force;
    store_.torque[i] = it->torque;
  }
  for (size_t w = 0; w < walls_.size(); ++w) walls_[w].plane.point = state.wall_points_at_build[w];
  time_ = state.time;
  steps_ = state.steps;
  mix_pair_laws();
  started_ = true;
  check_big_bodies();
  // Each body's current position travels with it through the share and the migration.
  std::vector<std::pair<Gid, Vec3>> current;
  for (int i = 0; i < store_.n_owned(); ++i) current.emplace_back(store_.gid[i], now[i]);
  std::sort(current.begin(), current.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
  keep_my_share();
  rebuild();
  for (int i = 0; i < store_.n_owned(); ++i) {
    const auto it = std::lower_bound(current.begin(), current.end(), store_.gid[i],
                                     [](const auto &e, Gid x) { return e.first < x; });
    store_.x[i] = it->second;
  }
  for (size_t w = 0; w < walls_.size(); ++w) walls_[w].plane.point = state.wall_points[w];
  update_ghosts();
  // The histories of the pairs this rank computes.
  std::vector<interactions::ContactHistory::Entry> mine;
  for (const interactions::ContactHistory::Entry &e : state.contacts) {
    const int i = store_.index_of(computing_body(e.key.gid_a, e.key.gid_b));
    if (i >= 0 && i < store_.n_owned()) mine.push_back(e);
  }
  history_.insert(mine);
  check_state_everywhere();
}

std::vector<std::pair<Gid, int>> World::contacts_per_body() const {
  struct Count {
    Gid gid;
    int n;
  };
  std::vector<Count> mine;
  for (size_t p = 0; p < pairs_.size() && p < pair_results_.size(); ++p) {
    const int n = pair_results_[p].contacts;
    if (n <= 0) continue;
    mine.push_back({store_.gid[pairs_[p].a], n});
    mine.push_back({store_.gid[pairs_[p].b], n});
  }
  for (size_t k = 0; k < wall_candidates_.size() && k < wall_results_.size(); ++k)
    if (wall_results_[k].contacts > 0) mine.push_back({store_.gid[wall_candidates_[k][0]], wall_results_[k].contacts});
  std::vector<Count> all = opt_.comm.allgather<Count>(mine);
  std::sort(all.begin(), all.end(), [](const Count &a, const Count &b) { return a.gid < b.gid; });
  std::vector<std::pair<Gid, int>> out;
  for (const Count &c : all) {
    if (!out.empty() && out.back().first == c.gid)
      out.back().second += c.n;
    else
      out.emplace_back(c.gid, c.n);
  }
  return out;
}

} // namespace polydem::sim
