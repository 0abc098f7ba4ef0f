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
  ConflictKind kind;
  std::vector<int> agents;
  int t = 0;
};

/// A collision of a continuous plan between two agents over [tEnter, tExit].
/// kind: "vertex-vertex" (both waiting), "edge-vertex" (one moving), "edge-edge" (both moving).
struct CollisionReport {
  std::string kind;
  std::vector<int> agents;
  double tEnter = 0, tExit = 0;
};

struct ValidationReport {
  bool valid = true;
  std::vector<std::string> errors;  // "agent 3: path does not start at its source (2, 5)"
  std::vector<ConflictReport> conflicts;
  std::vector<CollisionReport> collisions;
  double soc = 0, makespan = 0, fuel = 0;
};

}  // namespace mapf
