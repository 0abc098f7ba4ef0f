#include <mapf/solvers/ccbs_pairwise_bound.hpp>

#include <algorithm>
#include <tuple>

namespace mapf {

double pairwiseMatching(int numAgents, const std::vector<std::pair<int, int>>& candidates,
                        const std::function<double(int, int)>& delta, const Deadline& deadline,
                        double untilSeconds) {
  std::vector<std::tuple<double, int, int>> weighted;  // (delta, a, b), delta > 0
  for (const auto& [a, b] : candidates) {
    if (deadline.expired() || deadline.elapsedSeconds() >= untilSeconds) break;
    const double d = delta(a, b);
    if (d > 0) weighted.emplace_back(d, a, b);
  }
  std::sort(weighted.begin(), weighted.end(),
            [](const auto& x, const auto& y) { return std::get<0>(x) > std::get<0>(y); });
  std::vector<char> matched(numAgents, 0);
  double h = 0;
  for (const auto& [d, a, b] : weighted) {
    if (matched[a] || matched[b]) continue;
    matched[a] = matched[b] = 1;
    h += d;
  }
  return h;
}

}  // namespace mapf
