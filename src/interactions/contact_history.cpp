#include "polydem/interactions/contact_history.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "polydem/core/error.hpp"

namespace polydem::interactions {

int ContactHistory::find(const ContactKey &key) const {
  const auto it = std::lower_bound(keys_.begin(), keys_.end(), key);
  return it != keys_.end() && *it == key ? static_cast<int>(it - keys_.begin()) : -1;
}

void ContactHistory::begin_step() {
  alive_.assign(keys_.size(), 0);
  fresh_.clear();
}

ContactState ContactHistory::state(const ContactKey &key) const {
  const int k = find(key);
  return k >= 0 ? states_[k] : ContactState{};
}

void ContactHistory::update(const ContactKey &key, const ContactState &s) { update(find(key), key, s); }

ContactState ContactHistory::state(const ContactKey &key, int &slot) const {
  slot = find(key);
  return slot >= 0 ? states_[slot] : ContactState{};
}

void ContactHistory::update(int k, const ContactKey &key, const ContactState &s) {
  POLYDEM_VERIFY(key.gid_a < key.gid_b,
                 fmt::format("contact key must have gid_a < gid_b, got {} and {}", key.gid_a, key.gid_b));
  if (k >= 0) {
    states_[k] = s;
    alive_[k] = 1;
  } else {
    fresh_.emplace_back(key, s);
  }
}

void ContactHistory::end_step() {
  // Into the spare buffers, swapped in at the end: no allocation once the sizes have settled.
  std::vector<ContactKey> &keys = spare_keys_;
  std::vector<ContactState> &states = spare_states_;
  keys.clear();
  states.clear();
  std::sort(fresh_.begin(), fresh_.end(), [](const auto &x, const auto &y) { return x.first < y.first; });
  // Merge the surviving old entries with the new ones, both sorted.
  size_t f = 0;
  for (size_t k = 0; k <= keys_.size(); ++k) {
    while (f < fresh_.size() && (k == keys_.size() || fresh_[f].first < keys_[k])) {
      POLYDEM_VERIFY(f == 0 || fresh_[f - 1].first < fresh_[f].first, "a contact was updated twice in one step");
      keys.push_back(fresh_[f].first);
      states.push_back(fresh_[f++].second);
    }
    if (k < keys_.size() && alive_[k]) {
      keys.push_back(keys_[k]);
      states.push_back(states_[k]);
    }
  }
  keys_.swap(keys);
  states_.swap(states);
  alive_.assign(keys_.size(), 0);
  fresh_.clear();
}

void ContactHistory::insert(const std::vector<Entry> &entries) {
  if (entries.empty()) return;
  std::vector<std::pair<ContactKey, ContactState>> all;
  all.reserve(keys_.size() + entries.size());
  for (size_t k = 0; k < keys_.size(); ++k) all.emplace_back(keys_[k], states_[k]);
  for (const Entry &e : entries) all.emplace_back(e.key, e.state);
  std::sort(all.begin(), all.end(), [](const auto &x, const auto &y) { return x.first < y.first; });
  keys_.clear();
  states_.clear();
  for (size_t k = 0; k < all.size(); ++k) {
    POLYDEM_VERIFY(k == 0 || all[k - 1].first < all[k].first,
                   fmt::format("contact history: the contact of gids {} and {} arrived twice", all[k].first.gid_a,
                               all[k].first.gid_b));
    keys_.push_back(all[k].first);
    states_.push_back(all[k].second);
  }
}

} // namespace polydem::interactions
