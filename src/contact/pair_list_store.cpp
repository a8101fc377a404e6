#include <algorithm>

#include "polydem/contact/detector.hpp"

namespace polydem::contact {

PairCache::Entry *PairListStore::reserve(PairCache &cache, int n) {
  if (cache.list >= 0 && n <= cache.room) return data_.data() + cache.list;
  release(cache);
  // Some room to spare (lists often grow by an entry or two when relisted), within the largest.
  const int room = std::min(PairCache::kMaxPairs, (n + 3) / 4 * 4);
  cache.list = static_cast<std::int32_t>(data_.size());
  cache.room = static_cast<std::uint8_t>(room);
  data_.resize(data_.size() + static_cast<std::size_t>(room));
  live_ += static_cast<std::size_t>(room);
  return data_.data() + cache.list;
}

void PairListStore::release(PairCache &cache) {
  if (cache.list >= 0) live_ -= cache.room;
  cache.list = -1;
  cache.room = 0;
}

void PairListStore::compact(std::span<PairCache> caches) {
  spare_.clear();
  for (PairCache &c : caches) {
    if (c.list < 0) continue;
    const std::size_t at = spare_.size();
    spare_.insert(spare_.end(), data_.begin() + c.list, data_.begin() + c.list + c.room);
    c.list = static_cast<std::int32_t>(at);
  }
  data_.swap(spare_);
  live_ = data_.size();
}

} // namespace polydem::contact
