#include <mapf/search/mdd_cache.hpp>

namespace mapf {

namespace {

// In 4-byte entries: vertices, successor indices, and about 12 entries (48 bytes: the vector
// and its allocation's header) per per-level vector.
size_t sizeOf(const Mdd& m) {
  size_t n = 16 + 12 * (m.levels.size() + m.kids.size() + m.kidOffsets.size());
  for (const auto& level : m.levels) n += level.size();
  for (const auto& k : m.kids) n += k.size();
  for (const auto& o : m.kidOffsets) n += o.size();
  return n;
}

}  // namespace

std::shared_ptr<const Mdd> MddCache::insert(int key, Mdd mdd) {
  auto stored = std::make_shared<const Mdd>(std::move(mdd));
  const size_t n = sizeOf(*stored);
  while (!order_.empty() && held_ + n > budget_) {
    auto it = byKey_.find(order_.front());
    held_ -= sizeOf(*it->second);
    byKey_.erase(it);
    order_.pop_front();
  }
  byKey_[key] = stored;
  order_.push_back(key);
  held_ += n;
  return stored;
}

}  // namespace mapf
