#pragma once
// A lower bound on the optimal sum of costs from disjoint groups of agents, for ccbs's focal
// search (ccbs.hpp). It starts as the root of CBSH's weighted dependency graph (Felner et al.
// 2018; Li et al. 2019) in continuous time and grows into groups, as independence detection
// (Standley 2010) grows its groups.
//
// A group of agents planned together, ignoring all the others, needs `delta` more than the
// sum of its agents' shortest times. In every plan of all the agents, the group's paths are a
// plan of the group, so they cost at least that much; groups that share no agent add up: the
// sum of the shortest times plus the deltas of disjoint groups is at most the optimum.
// 1. Pairs: each candidate pair (the caller's: those whose shortest paths conflict) is solved
//    alone; a greedy matching of their deltas, heaviest first, makes the first groups.
// 2. Groups: for each pair with a positive delta whose agents lie in different groups
//    (or none), heaviest first, the union of their groups (at most maxGroup agents) is
//    solved alone; it replaces them when its delta exceeds theirs together.
// Every delta comes from an optimal search with a budget; a group it cannot solve is skipped
// (the bound stays a bound, only a weaker one).
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include <mapf/solvers/solver.hpp>

namespace mapf {

struct GroupBoundOptions {
  int maxGroup = 8;            // agents in a group at most
  // no group is solved once the deadline's elapsed seconds reach this
  double untilSeconds = std::numeric_limits<double>::infinity();
};

/// The sum of the deltas of the disjoint groups found. delta(agents) is the group's extra cost
/// over its agents' shortest times, or a negative number when it was not found (its budget
/// ran out); `candidates` are pairs of agents 0..numAgents-1.
double groupBound(int numAgents, const std::vector<std::pair<int, int>>& candidates,
                  const std::function<double(const std::vector<int>&)>& delta,
                  const Deadline& deadline, const GroupBoundOptions& options);

}  // namespace mapf
