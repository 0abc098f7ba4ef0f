#include <mapf/solvers/ccbs_group_bound.hpp>

#include <algorithm>
#include <tuple>

namespace mapf {

double groupBound(int numAgents, const std::vector<std::pair<int, int>>& candidates,
                  const std::function<double(const std::vector<int>&)>& delta,
                  const Deadline& deadline, const GroupBoundOptions& options) {
  const auto inTime = [&] {
    return !deadline.expired() && deadline.elapsedSeconds() < options.untilSeconds;
  };
  // 1. Pairs.
  std::vector<std::tuple<double, int, int>> pairs;  // (delta, a, b), delta > 0
  for (const auto& [a, b] : candidates) {
    if (!inTime()) break;
    const double d = delta({a, b});
    if (d > 0) pairs.emplace_back(d, a, b);
  }
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const auto& x, const auto& y) { return std::get<0>(x) > std::get<0>(y); });
  std::vector<int> groupOf(numAgents, -1);
  std::vector<std::vector<int>> members;
  std::vector<double> extra;
  for (const auto& [d, a, b] : pairs) {
    if (groupOf[a] >= 0 || groupOf[b] >= 0) continue;
    groupOf[a] = groupOf[b] = static_cast<int>(members.size());
    members.push_back({a, b});
    extra.push_back(d);
  }
  // 2. Groups.
  for (const auto& [d, a, b] : pairs) {
    if (!inTime()) break;
    const int ga = groupOf[a], gb = groupOf[b];
    if (ga >= 0 && ga == gb) continue;
    std::vector<int> uni = ga >= 0 ? members[ga] : std::vector<int>{a};
    const std::vector<int> other = gb >= 0 ? members[gb] : std::vector<int>{b};
    uni.insert(uni.end(), other.begin(), other.end());
    if (static_cast<int>(uni.size()) > options.maxGroup) continue;
    const double before = (ga >= 0 ? extra[ga] : 0) + (gb >= 0 ? extra[gb] : 0);
    const double now = delta(uni);
    if (!(now > before)) continue;
    // The union replaces both (their slots stay, emptied).
    for (int g : {ga, gb})
      if (g >= 0) {
        members[g].clear();
        extra[g] = 0;
      }
    for (int x : uni) groupOf[x] = static_cast<int>(members.size());
    members.push_back(std::move(uni));
    extra.push_back(now);
  }
  double h = 0;
  for (double x : extra) h += x;
  return h;
}

}  // namespace mapf
