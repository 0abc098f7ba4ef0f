#pragma once
// Multi-valued decision diagram (Sharon et al. 2013; ICBS, Boyarski et al. 2015): every
// (vertex, time) that lies on some path of one agent from its start to its target of exactly
// a given cost under its constraints. Level t holds the vertices at time t (sorted).
// Under stay-at-target the agent is at its target at every time after the last level;
// under disappear-at-target it is absent then, and the target appears only in the last level.
#include <vector>

#include <mapf/model/rules.hpp>
#include <mapf/search/constraint_table.hpp>
#include <mapf/search/step_graph.hpp>
#include <mapf/util/deadline.hpp>

namespace mapf {

struct Mdd {
  std::vector<std::vector<VertexId>> levels;  // empty when no path of that cost exists
  /// Per level t < depth: the successors of levels[t][i] are levels[t+1][k] for k in
  /// kids[t][kidOffsets[t][i] .. kidOffsets[t][i+1]).
  std::vector<std::vector<int>> kidOffsets, kids;
  VertexId goal = kNoVertex;
  AtTarget atTarget = AtTarget::Stay;

  int depth() const { return static_cast<int>(levels.size()) - 1; }
  bool contains(int t, VertexId v) const;
  /// The only vertex at time t, or kNoVertex when several (or none) are possible.
  VertexId singleton(int t) const;
};

/// Builds the MDD of the paths from start to goal of exactly `cost` steps under `ct`;
/// stepsToGoal is the reverse-BFS table of goal.
Mdd buildMdd(const StepGraph& g, VertexId start, VertexId goal, int cost,
             const std::vector<int>& stepsToGoal, const ConstraintTable& ct, AtTarget atTarget);

/// Whether every path of the MDD is at one of the (vertex, time) pairs of the Vertex and
/// Range constraints given (other kinds are ignored), by a forward sweep over the MDD without
/// them.
bool mddAllPathsHit(const StepGraph& g, const Mdd& mdd, const std::vector<Constraint>& vertexHits);

/// Per level, the single vertex of the MDD or kNoVertex (what conflict classification needs).
std::vector<VertexId> mddSingletons(const Mdd& mdd);

}  // namespace mapf
