// ContactHistory: created at first touch, kept while detected, dropped when the contact ends,
// independent of the visiting order; checked against a std::map model on random sequences; a
// pair's unclaimed entries offered for handing over, dropped once taken.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "polydem/core/error.hpp"
#include "polydem/interactions/contact_history.hpp"

using namespace polydem;
using namespace polydem::interactions;

namespace {

ContactKey key(Gid a, Gid b, int fa = 0, int fb = 0) { return {a, b, 0, 2, fa, fb}; }

TEST(ContactHistory, CreatedAtFirstTouchKeptWhileDetectedDroppedWhenEnded) {
  ContactHistory h;
  h.begin_step();
  EXPECT_EQ(h.state(key(1, 2)).age, 0);
  h.update(key(1, 2), {{1, 0, 0}, 1});
  h.end_step();
  ASSERT_EQ(h.size(), 1);
  h.begin_step();
  ContactState s = h.state(key(1, 2));
  EXPECT_EQ(s.tangential_force.x, 1);
  s.age += 1;
  h.update(key(1, 2), s);
  h.end_step();
  EXPECT_EQ(h.state(key(1, 2)).age, 2);
  h.begin_step(); // not detected: the contact ended
  h.end_step();
  EXPECT_EQ(h.size(), 0);
  EXPECT_EQ(h.state(key(1, 2)).tangential_force.x, 0);
}

TEST(ContactHistory, OffersOnlyThePairsUnclaimedEntriesAndDropsWhatWasTaken) {
  ContactHistory h;
  h.begin_step();
  h.update(key(1, 2, 0), {{1, 0, 0}, 5});
  h.update(key(1, 2, 1), {{0, 2, 0}, 9});
  h.update(key(1, 2, 2), {{0, 0, 4}, 3});
  h.update(key(1, 3, 0), {{8, 0, 0}, 1});  // another pair
  h.update(key(0, 2, 0), {{16, 0, 0}, 1}); // another pair, just before (1, 2) in key order
  h.end_step();
  h.begin_step();
  const int kept = h.claim(key(1, 2, 1)); // the pair keeps one contact, two vanished
  ASSERT_GE(kept, 0);
  EXPECT_EQ(h.claim(key(1, 2, 1)), kept); // claiming again: the same slot
  EXPECT_EQ(h.at(kept).tangential_force.y, 2);
  EXPECT_EQ(h.claim(key(1, 2, 7)), -1); // a new key
  EXPECT_EQ(h.at(-1).age, 0);
  std::vector<std::int64_t> offered; // by age: (1, 2, 0) and (1, 2, 2), not the claimed one
  h.hand_over_unclaimed(1, 2, [&](const ContactState &st) {
    offered.push_back(st.age);
    return st.age == 3; // takes (1, 2, 2) only
  });
  EXPECT_EQ(offered, (std::vector<std::int64_t>{5, 3}));
  offered.clear();
  h.hand_over_unclaimed(1, 2, [&](const ContactState &st) {
    offered.push_back(st.age);
    return false;
  });
  EXPECT_EQ(offered, (std::vector<std::int64_t>{5})); // the taken one is offered no more
  int calls = 0;
  h.hand_over_unclaimed(5, 6, [&](const ContactState &) { return ++calls, false; });
  EXPECT_EQ(calls, 0); // no such pair
  h.update(kept, key(1, 2, 1), {{0, 3, 0}, 10});
  h.update(-1, key(1, 2, 7), {{0, 0, 4}, 4});
  EXPECT_THROW(h.update(h.claim(key(1, 2, 2)), key(1, 2, 2), {}), Error); // handed over: gone
  h.end_step();
  // Kept: the claimed and the new key; dropped: the handed-over, the unclaimed, the other pairs'.
  ASSERT_EQ(h.size(), 2);
  EXPECT_EQ(h.keys()[0], key(1, 2, 1));
  EXPECT_EQ(h.keys()[1], key(1, 2, 7));
  EXPECT_EQ(h.states()[1].tangential_force.z, 4);
  EXPECT_EQ(h.states()[1].age, 4);
}

TEST(ContactHistory, StorageDoesNotDependOnTheVisitingOrder) {
  std::vector<ContactKey> ks;
  for (Gid a = 0; a < 20; ++a) ks.push_back(key(a, a + 5, static_cast<int>(a % 3), 1));
  ContactHistory h1, h2;
  std::mt19937 rng(1);
  for (int step = 0; step < 3; ++step) {
    h1.begin_step();
    h2.begin_step();
    auto shuffled = ks;
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    for (const auto &k : ks) h1.update(k, {{Real(k.gid_a), 0, 0}, step});
    for (const auto &k : shuffled) h2.update(k, {{Real(k.gid_a), 0, 0}, step});
    h1.end_step();
    h2.end_step();
  }
  EXPECT_EQ(h1.keys(), h2.keys());
  EXPECT_TRUE(std::is_sorted(h1.keys().begin(), h1.keys().end()));
}

TEST(ContactHistory, MatchesAMapModelOnRandomContactSequences) {
  ContactHistory h;
  std::map<ContactKey, ContactState> model;
  std::mt19937 rng(7);
  for (int step = 0; step < 200; ++step) {
    h.begin_step();
    std::map<ContactKey, ContactState> next;
    for (Gid a = 0; a < 30; ++a)
      if (rng() % 3 == 0) {
        const ContactKey k = key(a, a + 1 + static_cast<Gid>(rng() % 4), static_cast<int>(rng() % 2));
        if (next.count(k)) continue;
        ContactState s = h.state(k);
        const auto it = model.find(k);
        EXPECT_EQ(s.age, it == model.end() ? 0 : it->second.age);
        s.age += 1;
        s.tangential_force.y = static_cast<Real>(step);
        h.update(k, s);
        next[k] = s;
      }
    h.end_step();
    model = next;
    ASSERT_EQ(h.size(), static_cast<int>(model.size()));
  }
}

TEST(ContactHistory, LookupsInAnyOrderFindWhatAFreshSearchFinds) {
  // find() gallops from its last answer: ascending (the World's order), descending, random and
  // missing keys must all give the stored state.
  ContactHistory h;
  std::map<ContactKey, ContactState> model;
  std::mt19937 rng(11);
  h.begin_step();
  for (Gid a = 0; a < 400; ++a)
    for (int f = 0; f < 3; ++f)
      if (rng() % 2 == 0) {
        const ContactKey k = key(a, a + 1 + static_cast<Gid>(rng() % 7), f, static_cast<int>(rng() % 5));
        if (model.count(k)) continue;
        const ContactState s{{Real(a), Real(f), 0}, static_cast<std::int64_t>(rng() % 1000)};
        h.update(k, s);
        model[k] = s;
      }
  h.end_step();
  std::vector<ContactKey> queries;
  for (const auto &[k, s] : model) queries.push_back(k);
  for (Gid a = 0; a < 400; a += 3) queries.push_back(key(a, a + 9)); // never stored
  std::sort(queries.begin(), queries.end());
  std::vector<std::vector<ContactKey>> orders{queries, {queries.rbegin(), queries.rend()}, queries};
  std::shuffle(orders[2].begin(), orders[2].end(), rng);
  for (const auto &order : orders) {
    h.begin_step();
    for (const ContactKey &k : order) {
      const auto it = model.find(k);
      const ContactState s = h.state(k);
      ASSERT_EQ(s.age, it == model.end() ? 0 : it->second.age);
      ASSERT_EQ(s.tangential_force.x, it == model.end() ? 0 : it->second.tangential_force.x);
    }
  }
}

TEST(ContactHistory, RejectsBadKeysAndDoubleUpdates) {
  ContactHistory h;
  h.begin_step();
  EXPECT_THROW(h.update(key(3, 2), {}), Error);
  h.update(key(1, 2), {});
  h.update(key(1, 2), {});
  EXPECT_THROW(h.end_step(), Error);
}

} // namespace
