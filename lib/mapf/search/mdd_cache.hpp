#pragma once
// A bounded cache of MDDs keyed by an integer (CBS: the index of a stored path, which fixes
// the agent, its cost and its constraints). Conflict classification, rectangle and corridor
// classification and CBSH's dependency test all ask for the MDDs of the same few new paths;
// building each once saves most of the MDD work. When the cached MDDs hold more than the
// budget of 4-byte entries (vertices, successor indices, per-level overhead), the oldest
// are dropped (first in, first out).
#include <cstddef>
#include <deque>
#include <memory>
#include <unordered_map>

#include <mapf/search/mdd.hpp>

namespace mapf {

class MddCache {
 public:
  /// The default budget is about 128 MB.
  explicit MddCache(size_t vertexBudget = size_t{1} << 25) : budget_(vertexBudget) {}

  /// The cached MDD of `key`, or null.
  std::shared_ptr<const Mdd> find(int key) const {
    auto it = byKey_.find(key);
    return it == byKey_.end() ? nullptr : it->second;
  }
  /// Caches `mdd` under `key` (replacing nothing: keys are new) and returns it.
  std::shared_ptr<const Mdd> insert(int key, Mdd mdd);

 private:
  size_t budget_;
  size_t held_ = 0;  // vertices over all cached MDDs
  std::unordered_map<int, std::shared_ptr<const Mdd>> byKey_;
  std::deque<int> order_;  // keys, oldest first
};

}  // namespace mapf
