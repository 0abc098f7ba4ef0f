#pragma once
// An independent reference for the large-agent solvers' tests: every answer comes from the
// exact validator (geometry::validateShapedPlan) on tiny one- or two-agent plans, and the
// optimum from an exhaustive joint-state search over those answers. Shares no code with
// lib/search/footprint_table or lib/solvers/large_agents.
#include <map>
#include <optional>
#include <queue>
#include <tuple>
#include <vector>

#include <mapf/model/plan.hpp>
#include <mapf/model/problem.hpp>
#include <mapf/geometry/shaped_validation.hpp>

namespace mapf::test {

class LargeAgentOracle {
 public:
  explicit LargeAgentOracle(const Problem& problem) : p_(problem) {}

  /// Whether agent i may rest at v (from == to) or move from -> to: the validator accepts the
  /// one-agent plan doing just that.
  bool usable(int i, VertexId from, VertexId to) {
    auto key = std::make_tuple(i, from, to);
    auto it = usable_.find(key);
    if (it != usable_.end()) return it->second;
    Problem one = p_;
    one.agents = {p_.agents[i]};
    one.agents[0].start = from;
    one.agents[0].goal = to;
    one.rules.atTarget = AtTarget::Disappear;  // just the step
    Plan plan;
    plan.paths = {{{0, from}, {1, to}}};
    const bool ok = geometry::validateShapedPlan(one, plan).valid;
    usable_[key] = ok;
    return ok;
  }

  /// Whether agents i and j collide doing u1 -> v1 and u2 -> v2 in one unit step: the
  /// validator reports a collision for the two-agent plan of that step alone.
  bool collide(int i, VertexId u1, VertexId v1, int j, VertexId u2, VertexId v2) {
    const Point a = p_.g().position(u1), b = p_.g().position(u2);
    const double reach = boundingRadius(i) + boundingRadius(j) + 2.5;
    if (std::abs(a.x - b.x) > reach || std::abs(a.y - b.y) > reach) return false;
    auto key = std::make_tuple(i, u1, v1, j, u2, v2);
    auto it = collide_.find(key);
    if (it != collide_.end()) return it->second;
    Problem two = p_;
    two.agents = {p_.agents[i], p_.agents[j]};
    two.agents[0].start = u1, two.agents[0].goal = v1;
    two.agents[1].start = u2, two.agents[1].goal = v2;
    two.rules.atTarget = AtTarget::Disappear;
    Plan plan;
    plan.paths = {{{0, u1}, {1, v1}}, {{0, u2}, {1, v2}}};
    const bool hit = !geometry::validateShapedPlan(two, plan).collisions.empty();
    collide_[key] = hit;
    return hit;
  }

  /// The least sum of costs (the paper's: each agent's time of arrival at its target for
  /// good, staying there for ever), by Dijkstra over joint states; nullopt when no plan
  /// exists with at most `maxGoalWait` steps spent at a target before leaving it again.
  std::optional<int> optimalSoc(int maxGoalWait = 8) {
    const int n = p_.numAgents();
    // State: positions, then per agent the waits at its target not yet charged (they are
    // charged if it leaves again).
    using State = std::vector<int>;
    std::map<State, int> best;
    using Item = std::pair<int, State>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    State start(2 * n, 0);
    for (int i = 0; i < n; ++i) start[i] = p_.agents[i].start;
    best[start] = 0;
    open.push({0, start});
    while (!open.empty()) {
      auto [g, s] = open.top();
      open.pop();
      if (best[s] < g) continue;
      bool done = true;
      for (int i = 0; i < n; ++i) done = done && s[i] == p_.agents[i].goal;
      if (done) return g;
      std::vector<std::vector<VertexId>> options(n);
      for (int i = 0; i < n; ++i) {
        options[i].push_back(s[i]);
        for (const Edge& e : p_.g().neighbors(s[i]))
          if (usable(i, s[i], e.to)) options[i].push_back(e.to);
      }
      std::vector<int> pick(n, 0);
      while (true) {
        bool ok = true;
        for (int i = 0; i < n && ok; ++i)
          for (int j = i + 1; j < n && ok; ++j)
            ok = !collide(i, s[i], options[i][pick[i]], j, s[j], options[j][pick[j]]);
        if (ok) {
          State t(2 * n);
          int cost = 0;
          for (int i = 0; i < n; ++i) {
            const VertexId to = options[i][pick[i]];
            t[i] = to;
            const bool stays = s[i] == p_.agents[i].goal && to == s[i];
            t[n + i] = stays ? s[n + i] + 1 : 0;
            if (!stays) cost += s[n + i] + 1;
            if (t[n + i] > maxGoalWait) ok = false;
          }
          if (ok) {
            auto it = best.find(t);
            if (it == best.end() || it->second > g + cost) {
              best[t] = g + cost;
              open.push({g + cost, t});
            }
          }
        }
        int k = 0;
        while (k < n && ++pick[k] == static_cast<int>(options[k].size())) pick[k++] = 0;
        if (k == n) break;
      }
    }
    return std::nullopt;
  }

 private:
  double boundingRadius(int i) {
    return geometry::agentShape(p_.agents[i], 2).boundingRadius();
  }

  const Problem& p_;
  std::map<std::tuple<int, VertexId, VertexId>, bool> usable_;
  std::map<std::tuple<int, VertexId, VertexId, int, VertexId, VertexId>, bool> collide_;
};

}  // namespace mapf::test
