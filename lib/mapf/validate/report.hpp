#pragma once
// What a validator finds in a plan: path errors, forbidden conflicts (discrete plans),
// collisions (continuous plans), and the plan's costs as the validator computes them.
#include <string>
#include <vector>

#include <mapf/model/rules.hpp>

namespace mapf {

/// A forbidden conflict of a discrete plan: its kind, the agents, the time step.
/// For vertex/edge conflicts t is the step at which they meet (edge: the step they arrive);
/// for following/cycle/swapping, t is the step at which the moves end (t-1 -> t).
struct ConflictReport {
  ConflictKind kind;        ///< which of the paper's conflicts
  std::vector<int> agents;  ///< the agents involved (two; more for a cycle)
  int t = 0;                ///< the time step (see above)
};

/// A collision of a continuous plan between two agents over [tEnter, tExit].
/// kind: "vertex-vertex" (both waiting), "edge-vertex" (one moving), "edge-edge" (both moving).
struct CollisionReport {
  std::string kind;             ///< "vertex-vertex", "edge-vertex" or "edge-edge"
  std::vector<int> agents;      ///< the two agents
  double tEnter = 0;            ///< when they start overlapping
  double tExit = 0;             ///< when they stop overlapping
};

/// The verdict of mapf::validate on a plan.
struct ValidationReport {
  bool valid = true;  ///< no errors, no forbidden conflicts, no collisions
  /// Path errors: "agent 3: path does not start at its source (2, 5)"
  std::vector<std::string> errors;
  std::vector<ConflictReport> conflicts;    ///< forbidden conflicts (discrete plans)
  std::vector<CollisionReport> collisions;  ///< collisions (continuous plans, shaped agents)
  double soc = 0;       ///< the plan's sum of costs (as PlanCosts)
  double makespan = 0;  ///< the plan's makespan
  double fuel = 0;      ///< the plan's fuel
};

}  // namespace mapf
