#pragma once
// WDG's edge weights (Li et al. 2019): the least sum of costs of two agents alone under their
// constraints, by a small CBS over the two, minus their current costs. Within a budget of
// expansions it returns the exact optimum, beyond it the lowest cost left in its open list
// (still a lower bound, so the weight stays admissible).
#include <vector>

#include <mapf/model/problem.hpp>
#include <mapf/search/constraint.hpp>
#include <mapf/search/constraint_table.hpp>
#include <mapf/search/distance_table.hpp>
#include <mapf/search/space_time_astar.hpp>
#include <mapf/search/step_graph.hpp>
#include <mapf/solvers/cbs_conflicts.hpp>
#include <mapf/util/deadline.hpp>

namespace mapf {

struct PairAgent {
  int agent = -1;
  std::vector<Constraint> constraints;  // the agent's constraints at the CBS node
  DiscretePath path;                    // its current (cheapest) path
  int cost = 0;
};

class PairCbs {
 public:
  PairCbs(const Problem& problem, const StepGraph& graph, const DistanceTable& distances,
          bool targetReasoning);
  /// A lower bound on the pair's least sum of costs (exact when found within the budget);
  /// a large value when the pair has no joint plan; -1 when the deadline expired.
  long long lowerBound(const PairAgent& a, const PairAgent& b, int budget, const Deadline& deadline);

 private:
  struct Node {
    std::vector<Constraint> extra[2];
    DiscretePath path[2];
    int cost[2];
    long long f() const { return cost[0] + cost[1]; }
  };
  /// Replans side k of `n`; false when no path.
  bool replan(Node& n, int k, const PairAgent& who, const Deadline& deadline, bool& timedOut);

  const Problem& problem_;
  const DistanceTable& distances_;
  ConflictFinder finder_;
  SpaceTimeAStar search_;
  ConstraintTable table_;
};

}  // namespace mapf
