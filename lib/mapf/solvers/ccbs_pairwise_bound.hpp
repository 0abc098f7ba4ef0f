#pragma once
// A lower bound on the optimal sum of costs from pairs of agents, for ccbs's focal search
// (ccbs.hpp): the root of CBSH's weighted dependency graph (Felner et al. 2018; Li et al.
// 2019) in continuous time.
//
// Two agents planned together, ignoring all others, need `delta` more than the sum of their
// shortest times (0 when some pair of their shortest paths does not conflict). In every plan
// of all the agents, those two paths are a plan of the pair, so they cost at least that much.
// The pairs of a matching share no agent: the sum of the shortest times plus the deltas of a
// matching is at most the optimum. The matching is greedy, heaviest delta first (any matching
// is a lower bound; the greedy one is within half of the best).
#include <functional>
#include <utility>
#include <vector>

#include <mapf/solvers/solver.hpp>

namespace mapf {

/// The weight of a greedy matching of the pairs' deltas over `candidates` (pairs of agents
/// 0..numAgents-1, tried in this order). delta(a, b) is the pair's extra cost, or a negative
/// number when it was not found (the pair's budget ran out); no pair is tried once the
/// deadline's elapsed seconds reach `untilSeconds` (the search keeps the rest).
double pairwiseMatching(int numAgents, const std::vector<std::pair<int, int>>& candidates,
                        const std::function<double(int, int)>& delta, const Deadline& deadline,
                        double untilSeconds);

}  // namespace mapf
