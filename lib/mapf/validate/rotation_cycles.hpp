#pragma once
// Rotations of one time step, for the validator's cycle conflicts: given the moves u -> v
// that agents make from step t-1 to step t, the simple cycles v0 -> v1 -> ... -> v0 through
// k >= 3 distinct vertices (a 2-cycle is a swap, not a rotation).
//
// When every vertex is left by agents going to one place and entered from one place (always
// so when no two agents share a vertex), the moves form disjoint chains and cycles and the
// search is linear. Only when agents share vertices (vertex conflicts allowed) can a vertex
// have several moves out or in; then the simple cycles are enumerated by backtracking under
// a work budget, since their number can grow exponentially.
#include <utility>
#include <vector>

#include <mapf/model/graph.hpp>

namespace mapf {

struct RotationSearch {
  /// Each cycle starts at its smallest vertex id; cycles are sorted by that start.
  std::vector<std::vector<VertexId>> cycles;
  bool complete = true;  // false when the budget ran out before every cycle was found
};

/// `moves` are (from, to) pairs with from != to; duplicates are ignored. `budget` bounds the
/// number of backtracking steps spent on shared vertices.
RotationSearch findRotations(std::vector<std::pair<VertexId, VertexId>> moves,
                             long long budget = 1000000);

}  // namespace mapf
