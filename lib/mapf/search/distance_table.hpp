#pragma once
// Per-agent heuristic of the space-time searches: the number of steps from every vertex to the
// agent's target, by a reverse breadth-first search (exact on the graph without other agents).
#include <limits>
#include <vector>

#include <mapf/search/step_graph.hpp>
#include <mapf/util/deadline.hpp>

namespace mapf {

constexpr int kUnreachable = std::numeric_limits<int>::max() / 4;

/// Steps from every vertex to `target` (kUnreachable where no path leads to it).
std::vector<int> stepsToTarget(const StepGraph& g, VertexId target);

/// One table per target, for all agents of a problem.
class DistanceTable {
 public:
  DistanceTable() = default;
  /// The tables of `targets`, in order. Stops early when `deadline` expires: then complete()
  /// is false and only the first tables are built (the caller reports the timeout).
  DistanceTable(const StepGraph& g, const std::vector<VertexId>& targets,
                const Deadline& deadline = Deadline::never());
  /// Whether every target's table was built.
  bool complete() const { return complete_; }
  const std::vector<int>& toTarget(int agent) const { return tables_[agent]; }
  int steps(int agent, VertexId v) const { return tables_[agent][v]; }

 private:
  std::vector<std::vector<int>> tables_;
  bool complete_ = false;
};

}  // namespace mapf
