#pragma once
// The root of ccbs's focal search (w > 1) by prioritized planning: the agents, shortest
// first, are planned by SIPP against the exact reservations of the ones before them (the
// search of sipp-pp, sipp_pp_search.hpp); an agent that finds no path is skipped, and the
// next order puts the skipped agents first (up to 4 orders, within a quarter of the time
// limit; the order with the fewest skipped is kept). ccbs uses these paths in two ways:
// - When every agent found one, the plan is conflict-free; when its cost is also at most w
//   times the sum (makespan: the largest) of the agents' single-agent shortest times, it is
//   within w of the optimum, and ccbs returns it as it is.
// - Otherwise the root keeps the paths that cost at most w times their agent's shortest time
//   (its lower bound at the root), so that the node keeps the invariant every node of the
//   focal search has (each agent's path within w of its bound, ccbs.hpp), and the other
//   agents get the focal low level's paths.
// ECBS's root plans each agent to avoid the paths before it as far as its focal low level
// finds; prioritized planning forbids every collision with them instead, which on sparse
// roadmaps (long edges, where the focal low level leaves many conflicts) is often the plan.
#include <memory>
#include <vector>

#include <mapf/solvers/sipp_pp_search.hpp>
#include <mapf/solvers/solver.hpp>

namespace mapf {

struct PrioritizedRootPath {
  bool found = false;        // false: no path around the agents before it
  bool withinBound = false;  // cost <= w * lowerBound
  TimedPath path;
  double cost = 0;
  double lowerBound = 0;  // the agent's single-agent shortest time
};

/// One entry per agent; false when the deadline passed. The low-level work is
/// added to `stats`. When every agent found a path and `search` is given, it receives the
/// search with that plan in its paths() (for ccbs's incumbent, lns_improvement.hpp).
bool prioritizedRoot(const Problem& problem, double w, const Deadline& deadline,
                     std::vector<PrioritizedRootPath>& root, SolveStats& stats,
                     std::unique_ptr<SippPpSearch>* search = nullptr);

}  // namespace mapf
