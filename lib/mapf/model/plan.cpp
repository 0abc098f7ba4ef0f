#include <mapf/model/plan.hpp>

#include <algorithm>
#include <cmath>

namespace mapf {

Plan toTimedPlan(const DiscretePlan& plan) {
  Plan out;
  for (const DiscretePath& p : plan.paths) {
    TimedPath tp;
    for (size_t t = 0; t < p.size(); ++t) tp.push_back(Waypoint{double(t), p[t]});
    out.paths.push_back(std::move(tp));
  }
  return out;
}

std::optional<DiscretePlan> toDiscretePlan(const Plan& plan) {
  DiscretePlan out;
  for (const TimedPath& tp : plan.paths) {
    DiscretePath p;
    for (size_t k = 0; k < tp.size(); ++k) {
      if (tp[k].t != double(k)) return std::nullopt;
      p.push_back(tp[k].v);
    }
    out.paths.push_back(std::move(p));
  }
  return out;
}

int pathCost(const DiscretePath& path, VertexId goal) {
  int t = static_cast<int>(path.size());
  while (t > 0 && path[t - 1] == goal) --t;
  // path[t..] are all at goal; if the path never reaches the goal its cost is its length.
  return t == static_cast<int>(path.size()) ? static_cast<int>(path.size()) : t;
}

int pathFuel(const DiscretePath& path) {
  int f = 0;
  for (size_t t = 1; t < path.size(); ++t) f += path[t] != path[t - 1] ? 1 : 0;
  return f;
}

PlanCosts discreteCosts(const DiscretePlan& plan, const std::vector<VertexId>& goals) {
  PlanCosts c;
  for (size_t i = 0; i < plan.paths.size(); ++i) {
    const int cost = pathCost(plan.paths[i], goals[i]);
    c.soc += cost;
    c.makespan = std::max(c.makespan, double(cost));
    c.fuel += pathFuel(plan.paths[i]);
  }
  return c;
}

PlanCosts timedCosts(const Plan& plan, const Graph& graph, const std::vector<VertexId>& goals) {
  PlanCosts c;
  for (size_t i = 0; i < plan.paths.size(); ++i) {
    const TimedPath& p = plan.paths[i];
    if (p.empty()) continue;
    size_t k = p.size();
    while (k > 0 && p[k - 1].v == goals[i]) --k;
    const double cost = k == p.size() ? p.back().t : p[k == 0 ? 0 : k].t;
    c.soc += cost;
    c.makespan = std::max(c.makespan, cost);
    for (size_t j = 1; j < p.size(); ++j)
      if (p[j].v != p[j - 1].v) c.fuel += graph.distance(p[j - 1].v, p[j].v);
  }
  return c;
}

}  // namespace mapf
