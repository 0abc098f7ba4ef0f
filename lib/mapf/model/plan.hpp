#pragma once
// Plans: one path per agent.
// - DiscretePlan: paths[i][t] is agent i's vertex at time step t (t = 0, 1, ...). A path may
//   end before the makespan; under stay-at-target the agent then stays at its last vertex,
//   under disappear-at-target it is gone after its last step.
// - Plan (timed): waypoints (t, v) with real t; between consecutive waypoints the agent
//   moves along the edge at constant speed (or waits, when the vertex is the same).
//   Discrete plans are Plans with t = 0, 1, 2, ...; this is the type at every boundary.
#include <optional>
#include <vector>

#include <mapf/model/graph.hpp>
#include <mapf/model/rules.hpp>

namespace mapf {

using DiscretePath = std::vector<VertexId>;
struct DiscretePlan {
  std::vector<DiscretePath> paths;
};

struct Waypoint {
  double t = 0;
  VertexId v = kNoVertex;
};
using TimedPath = std::vector<Waypoint>;
struct Plan {
  std::vector<TimedPath> paths;
};

Plan toTimedPlan(const DiscretePlan& plan);
/// The discrete plan, when every path has waypoints at t = 0, 1, 2, ... exactly.
std::optional<DiscretePlan> toDiscretePlan(const Plan& plan);

/// Cost of one discrete path under the paper's rule: the time step from which the agent is
/// at `goal` and never leaves it again (0 for a path that starts there and stays).
int pathCost(const DiscretePath& path, VertexId goal);
/// Number of non-wait actions.
int pathFuel(const DiscretePath& path);

struct PlanCosts {
  double soc = 0;
  double makespan = 0;
  double fuel = 0;
  double value(Objective o) const {
    return o == Objective::SumOfCosts ? soc : o == Objective::Makespan ? makespan : fuel;
  }
};
PlanCosts discreteCosts(const DiscretePlan& plan, const std::vector<VertexId>& goals);
/// Timed plan: cost = time of the final arrival at the goal; fuel = distance travelled.
PlanCosts timedCosts(const Plan& plan, const Graph& graph, const std::vector<VertexId>& goals);

}  // namespace mapf
