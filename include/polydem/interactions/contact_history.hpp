#pragma once
// ContactHistory: the state that persists for a feature contact between steps — the tangential
// force and the contact's age — keyed by gids and feature ids, never by local indices, so it
// survives neighbour-list rebuilds, sorting and (later) migration (DESIGN.md §3).
//
// A step: begin_step(); for each detected contact, state(key) gives its stored state (zero at
// first touch) and update(key, s) stores the new one; end_step() drops every contact not
// detected this step (the contact ended) and merges the new ones. Entries are kept sorted by
// key, so the storage — and a checkpoint of it — does not depend on the order contacts were
// visited.

#include <compare>
#include <cstdint>
#include <vector>

#include "polydem/core/vec3.hpp"

namespace polydem::interactions {

struct ContactKey {
  Gid gid_a = 0, gid_b = 0; ///< gid_a < gid_b
  std::uint8_t kind_a = 0, kind_b = 0;
  std::int32_t id_a = 0, id_b = 0;
  auto operator<=>(const ContactKey &) const = default;
};

struct ContactState {
  Vec3 tangential_force{0, 0, 0}; ///< N, on particle a
  std::int64_t age = 0;           ///< steps since first touch
};

class ContactHistory {
public:
  void begin_step();
  /// The stored state of this contact, or a zero state with age 0 if it is new.
  ContactState state(const ContactKey &key) const;
  /// Stores the state for this step (marks the contact alive; age counts the steps it lived).
  void update(const ContactKey &key, const ContactState &s);
  /// state() and update() with one lookup: `slot` from the first is passed to the second.
  ContactState state(const ContactKey &key, int &slot) const;
  void update(int slot, const ContactKey &key, const ContactState &s);
  void end_step();

  /// One stored entry, as migration moves it between ranks (between steps only).
  struct Entry {
    ContactKey key;
    ContactState state;
  };
  /// Removes the entries whose key `leaves` and appends them to `out` (between steps).
  template <class Pred> void extract(Pred leaves, std::vector<Entry> &out) {
    size_t kept = 0;
    for (size_t k = 0; k < keys_.size(); ++k) {
      if (leaves(keys_[k])) {
        out.push_back({keys_[k], states_[k]});
        continue;
      }
      keys_[kept] = keys_[k];
      states_[kept++] = states_[k];
    }
    keys_.resize(kept);
    states_.resize(kept);
  }
  /// Adds entries (between steps), keeping the store sorted; throws on a key already stored.
  void insert(const std::vector<Entry> &entries);

  int size() const { return static_cast<int>(keys_.size()); }
  const std::vector<ContactKey> &keys() const { return keys_; }
  const std::vector<ContactState> &states() const { return states_; }

private:
  int find(const ContactKey &key) const;
  mutable size_t cursor_ = 0; ///< find()'s last answer, where the next search starts
  std::vector<ContactKey> keys_;
  std::vector<ContactState> states_;
  std::vector<char> alive_;
  std::vector<std::pair<ContactKey, ContactState>> fresh_;
  std::vector<ContactKey> spare_keys_; ///< end_step's output buffers (swapped with keys_, states_)
  std::vector<ContactState> spare_states_;
};

} // namespace polydem::interactions
