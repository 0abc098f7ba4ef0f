#pragma once
// The minimum (weighted) vertex cover of CBSH's conflict graphs (Felner et al. 2018; Li et al.
// 2019): non-negative integer values x_i per agent with x_i + x_j >= w_ij on every edge, of
// least sum (optionally also x_a + x_b + x_c >= 1 on triples of agents). It is an admissible high-level heuristic for sum of costs when w_ij is a lower
// bound on the extra cost of the pair (i, j). Solved exactly per connected component by a
// branch and bound; a component beyond the budget gets a matching lower bound instead.
#include <vector>

namespace mapf {

struct WeightedEdge {
  int a, b;
  int weight;  // >= 1
};

/// A hyperedge of weight 1 on three nodes: x_a + x_b + x_c >= 1 (cbsh_triple_dependency.hpp).
struct TripleEdge {
  int a, b, c;
};

/// The least sum of x over nodes 0..numNodes-1 with x_i + x_j >= w_ij on every edge and
/// x_a + x_b + x_c >= 1 on every triple (or a lower bound on it when the search exceeds
/// `budget` steps in a component).
int minWeightedVertexCover(int numNodes, const std::vector<WeightedEdge>& edges,
                           long long budget = 200000,
                           const std::vector<TripleEdge>& triples = {});

}  // namespace mapf
