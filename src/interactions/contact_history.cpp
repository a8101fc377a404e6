#include "polydem/interactions/contact_history.hpp"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include "polydem/core/error.hpp"

namespace polydem::interactions {

int ContactHistory::find(const ContactKey &key) const {
  // A galloping search from the last answer: the World visits pairs in key order, so the next key
  // is usually a few slots on (the same slot as a full binary search, in O(log distance)).
  const size_t n = keys_.size(), hint = std::min(cursor_, n);
  const auto first = keys_.begin();
  size_t lo, hi;
  if (hint < n && keys_[hint] < key) { // the answer is after hint
    size_t step = 1;
    while (hint + step < n && keys_[hint + step] < key) step *= 2;
    lo = hint + step / 2 + 1;
    hi = std::min(hint + step, n);
  } else { // at or before hint
    size_t step = 1;
    while (step <= hint && !(keys_[hint - step] < key)) step *= 2;
    lo = step > hint ? 0 : hint - step + 1;
    hi = hint - step / 2;
  }
  cursor_ = static_cast<size_t>(
      std::lower_bound(first + static_cast<std::ptrdiff_t>(lo), first + static_cast<std::ptrdiff_t>(hi), key) - first);
  return cursor_ < n && keys_[cursor_] == key ? static_cast<int>(cursor_) : -1;
}

void ContactHistory::begin_step() {
  alive_.assign(keys_.size(), 0);
  fresh_.clear();
  cursor_ = 0;
}

ContactState ContactHistory::state(const ContactKey &key) const {
  const int k = find(key);
  return k >= 0 ? states_[k] : ContactState{};
}

void ContactHistory::update(const ContactKey &key, const ContactState &s) { update(find(key), key, s); }

int ContactHistory::claim(const ContactKey &key) {
  const int k = find(key);
  if (k >= 0 && alive_[k] == 0) alive_[k] = 1; // a handed-over entry stays so: update() refuses it
  return k;
}

size_t ContactHistory::pair_begin(Gid gid_a, Gid gid_b) const {
  const ContactKey first{
      gid_a, gid_b, 0, 0, std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::min()};
  return static_cast<size_t>(std::lower_bound(keys_.begin(), keys_.end(), first) - keys_.begin());
}

void ContactHistory::update(int k, const ContactKey &key, const ContactState &s) {
  POLYDEM_VERIFY(key.gid_a < key.gid_b,
                 fmt::format("contact key must have gid_a < gid_b, got {} and {}", key.gid_a, key.gid_b));
  if (k >= 0) {
    POLYDEM_VERIFY(alive_[k] != 2, "a contact history entry was updated after it was handed over");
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
    if (k < keys_.size() && alive_[k] == 1) {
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
