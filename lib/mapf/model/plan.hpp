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

/// An agent's vertex at time steps 0, 1, 2, ...
using DiscretePath = std::vector<VertexId>;
/// One DiscretePath per agent, in the problem's agent order.
struct DiscretePlan {
  std::vector<DiscretePath> paths;  ///< paths[i] is agent i's
};

/// An agent is at vertex v at time t.
struct Waypoint {
  double t = 0;            ///< time (integral in discrete plans)
  VertexId v = kNoVertex;  ///< the vertex
};
/// Waypoints with non-decreasing times; the agent moves at constant speed between them.
using TimedPath = std::vector<Waypoint>;
/// A plan: one timed path per agent, in the problem's agent order (the type solvers return
/// and validators check).
struct Plan {
  std::vector<TimedPath> paths;  ///< paths[i] is agent i's
};

/// The plan with waypoints at t = 0, 1, 2, ...
Plan toTimedPlan(const DiscretePlan& plan);
/// The discrete plan, when every path has waypoints at t = 0, 1, 2, ... exactly.
std::optional<DiscretePlan> toDiscretePlan(const Plan& plan);

/// Cost of one discrete path under the paper's rule: the time step from which the agent is
/// at `goal` and never leaves it again (0 for a path that starts there and stays).
int pathCost(const DiscretePath& path, VertexId goal);
/// Number of non-wait actions.
int pathFuel(const DiscretePath& path);

/// A plan's value under each Objective.
struct PlanCosts {
  double soc = 0;       ///< sum of costs: sum over agents of the final arrival time at the target
  double makespan = 0;  ///< the latest final arrival
  double fuel = 0;      ///< non-wait actions (discrete) or distance travelled (timed)
  /// The cost under objective o.
  double value(Objective o) const {
    return o == Objective::SumOfCosts ? soc : o == Objective::Makespan ? makespan : fuel;
  }
};
/// The costs of a discrete plan (pathCost, pathFuel); goals[i] is agent i's target.
PlanCosts discreteCosts(const DiscretePlan& plan, const std::vector<VertexId>& goals);
/// Timed plan: cost = time of the final arrival at the goal; fuel = distance travelled.
PlanCosts timedCosts(const Plan& plan, const Graph& graph, const std::vector<VertexId>& goals);

}  // namespace mapf
