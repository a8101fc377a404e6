// Fast detector == reference detector on ≥ 100 000 random pose pairs of Voronoi shapes, boxes,
// tetrahedra, spheres, capsules and plates — generic, near-touching, face-parallel, edge-parallel
// and apart — each pair also revisited after a small and a larger motion with the warm cache.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "polydem/bench/pose_pairs.hpp"
#include "pose_generator.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

/// Empty when equal; else what differs.
std::string compare(const Detected &ref, const Detected &fast) {
  if (ref.status != fast.status)
    return std::string("status ") + contact::to_string(ref.status) + " vs " + contact::to_string(fast.status);
  if (ref.contacts.size() != fast.contacts.size())
    return "count " + std::to_string(ref.contacts.size()) + " vs " + std::to_string(fast.contacts.size());
  for (size_t k = 0; k < ref.contacts.size(); ++k) {
    const auto &r = ref.contacts[k], &f = fast.contacts[k];
    if (r.kind_a != f.kind_a || r.id_a != f.id_a || r.kind_b != f.kind_b || r.id_b != f.id_b || r.type != f.type)
      return "features of contact " + std::to_string(k);
    if (r.face_face != f.face_face || r.face_a != f.face_a || r.face_b != f.face_b)
      return "face-face grouping of contact " + std::to_string(k);
    const Real scale = std::max(std::abs(r.overlap), r.overlap + r.distance);
    if (!(std::abs(r.overlap - f.overlap) <= 1e-12 * scale)) return "overlap of contact " + std::to_string(k);
    if (!(norm(r.normal - f.normal) <= 1e-12)) return "normal of contact " + std::to_string(k);
  }
  return {};
}

TEST(DetectorProperty, FastEqualsReferenceOnRandomPosePairs) {
  const auto bodies = property_bodies();
  Rng rng(20261214);
  constexpr int kPairs = 34000; // each visited three times: 102 000 comparisons
  std::map<std::string, int> kinds, with_contacts, face_face;
  int failures = 0, compared = 0;
  for (int s = 0; s < kPairs; ++s) {
    const PosePair pp = random_pose_pair(bodies, rng);
    const Body &a = bodies[pp.body_a], &b = bodies[pp.body_b];
    test::FastCache cache;
    contact::Pose pb = pp.pb;
    // Visits: fresh cache; a small motion (cached lists still valid); a larger one (often not).
    for (int visit = 0; visit < 3; ++visit) {
      if (visit > 0) pb = bench::nudge(pb, pp.pb.scale * b.shape.bounding_radius, visit == 1 ? 1e-3 : 2e-2, rng);
      const Detected ref = detect_ref(a, pp.pa, b, pb), fast = detect_fast(a, pp.pa, b, pb, cache);
      ++compared;
      const std::string diff = compare(ref, fast);
      if (!diff.empty() && ++failures <= 10)
        ADD_FAILURE() << "pair " << s << " visit " << visit << " (" << to_string(pp.kind) << ", bodies " << pp.body_a
                      << "/" << pp.body_b << "): " << diff;
      const std::string k = to_string(pp.kind);
      ++kinds[k];
      with_contacts[k] += !ref.contacts.empty();
      face_face[k] += !ref.contacts.empty() && ref.contacts[0].face_face;
    }
  }
  EXPECT_EQ(failures, 0);
  EXPECT_GE(compared, 100000);
  for (const auto &[k, n] : kinds) {
    std::printf("  %-14s %6d visits, %6d with contacts, %6d face-face\n", k.c_str(), n, with_contacts[k], face_face[k]);
    EXPECT_GT(with_contacts[k] + (k == "apart" ? n : 0), n / 10) << k; // the generator really makes contacts
  }
  EXPECT_GT(face_face["face-parallel"], kinds["face-parallel"] / 10);
}

TEST(DetectorProperty, PairsSharingOneListStoreEqualTheReferenceStepAfterStep) {
  // As in a World: many pairs' caches keep their lists in one store, the pairs visited in turn each
  // step while they drift (touching, apart, touching again), some pairs ended and restarted, the
  // store compacted now and then.
  const auto bodies = property_bodies();
  Rng rng(7);
  constexpr int kPairs = 300, kSteps = 40;
  std::vector<PosePair> pairs;
  for (int s = 0; s < kPairs; ++s) pairs.push_back(random_pose_pair(bodies, rng));
  std::vector<contact::PairCache> caches(kPairs);
  contact::PairListStore lists;
  std::vector<contact::FeatureContact> buf(contact::kMaxPairContacts);
  int failures = 0, most_listed = 0;
  for (int step = 0; step < kSteps; ++step) {
    if (step % 10 == 5) lists.compact(caches);
    for (int s = 0; s < kPairs; ++s) {
      PosePair &pp = pairs[s];
      const Body &a = bodies[pp.body_a], &b = bodies[pp.body_b];
      pp.pb = bench::nudge(pp.pb, pp.pb.scale * b.shape.bounding_radius, 4e-3, rng);
      if (step % 10 == 9 && s % 7 == 0) { // the pair left the neighbour list and came back
        lists.release(caches[s]);
        caches[s] = contact::PairCache{};
      }
      contact::ContactBuffer out{buf.data(), contact::kMaxPairContacts};
      contact::detect_fast(a.view(), pp.pa, b.view(), pp.pb, contact::DetectorOptions(), caches[s], lists, out);
      const Detected fast{out.status, {buf.begin(), buf.begin() + out.count}};
      const std::string diff = compare(detect_ref(a, pp.pa, b, pp.pb), fast);
      if (!diff.empty() && ++failures <= 10) ADD_FAILURE() << "pair " << s << " step " << step << ": " << diff;
    }
    // Every held place lies inside the store, apart from every other, and live() counts them.
    std::vector<std::pair<int, int>> places;
    std::size_t room = 0;
    for (const contact::PairCache &c : caches) {
      if (c.list < 0) continue;
      ASSERT_GE(c.room, c.count[0] + c.count[1] + c.count[2]);
      places.push_back({c.list, c.list + c.room});
      room += c.room;
    }
    std::sort(places.begin(), places.end());
    for (size_t k = 0; k < places.size(); ++k) {
      ASSERT_LE(static_cast<size_t>(places[k].second), lists.size());
      if (k == 0) continue;
      ASSERT_LE(places[k - 1].second, places[k].first) << "two caches share entries";
    }
    ASSERT_EQ(lists.live(), room);
    most_listed = std::max(most_listed, static_cast<int>(places.size()));
  }
  EXPECT_EQ(failures, 0);
  EXPECT_GT(most_listed, kPairs / 20); // the pairs really were near
  lists.compact(caches);
  EXPECT_EQ(lists.size(), lists.live()); // compact keeps exactly the held places
}

} // namespace
