#pragma once
// ContactHistory: the state that persists for a feature contact between steps — the tangential
// force, the contact's age and its last point — keyed by gids and feature ids, never by local
// indices, so it survives neighbour-list rebuilds, sorting and migration (DESIGN.md §3).
//
// A step: begin_step(); claim(key) for every contact detected this step; for each, at(slot) gives
// its stored state (zero at first touch; hand_over_unclaimed() offers a pair's vanished entries
// to its new keys) and update(slot, key, s) stores the new one; end_step() drops every entry not
// claimed (the contact ended, or was handed over) and merges the new ones. Entries are kept sorted by
// key, so the storage — and a checkpoint of it — does not depend on the order contacts were
// visited.

#include <compare>
#include <cstdint>
#include <utility>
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
  Vec3 lever{0, 0, 0};            ///< m: the contact point minus a's centre (world frame), at the last step
};

class ContactHistory {
public:
  void begin_step();
  /// The stored state of this contact, or a zero state with age 0 if it is new.
  ContactState state(const ContactKey &key) const;
  /// Stores the state for this step (marks the contact alive; age counts the steps it lived).
  void update(const ContactKey &key, const ContactState &s);
  /// Marks the stored entry of this key as continued this step and returns its slot, or -1 for a
  /// new key. Claiming a key again returns the same slot.
  int claim(const ContactKey &key);
  /// The state of a slot from claim(); a zero state with age 0 for -1.
  ContactState at(int slot) const { return slot >= 0 ? states_[slot] : ContactState{}; }
  /// Stores the state of a contact claimed this step (`slot` from claim()).
  void update(int slot, const ContactKey &key, const ContactState &s);

  /// Offers each stored entry of the pair (gid_a, gid_b) that nothing claimed this step to
  /// `take(const ContactState &)`; an entry it takes (returns true for) is handed over: update()
  /// refuses it and end_step() drops it. Called once all the pair's contacts of this step are
  /// claimed, such entries are touchings that ended, or that go on under other features (a
  /// vertex–face contact turned edge–edge, a patch corner moved on to another edge): pair_forces
  /// gives those springs to the new keys at the same place.
  template <class Take> void hand_over_unclaimed(Gid gid_a, Gid gid_b, Take take) {
    for (size_t k = pair_begin(gid_a, gid_b); k < keys_.size() && keys_[k].gid_a == gid_a && keys_[k].gid_b == gid_b;
         ++k)
      if (alive_[k] == 0 && take(std::as_const(states_[k]))) alive_[k] = 2;
  }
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
  size_t pair_begin(Gid gid_a, Gid gid_b) const; ///< the first slot of the pair's keys
  mutable size_t cursor_ = 0;                    ///< find()'s last answer, where the next search starts
  std::vector<ContactKey> keys_;
  std::vector<ContactState> states_;
  std::vector<char> alive_; ///< per entry this step: 0 unclaimed, 1 claimed, 2 handed over
  std::vector<std::pair<ContactKey, ContactState>> fresh_;
  std::vector<ContactKey> spare_keys_; ///< end_step's output buffers (swapped with keys_, states_)
  std::vector<ContactState> spare_states_;
};

} // namespace polydem::interactions
