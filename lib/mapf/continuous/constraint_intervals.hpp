#pragma once
// CCBS's negative constraints (AgentConstraints of sipp.hpp) as a SippConstraints: the safe
// intervals of every constrained vertex (the complement of its forbidden open intervals) and,
// per move, the forbidden start windows [t1, t2), all sorted once per low-level search.
#include <vector>

#include <mapf/continuous/agent_graph.hpp>
#include <mapf/continuous/sipp.hpp>

namespace mapf {

class ConstraintIntervals final : public SippConstraints {
 public:
  explicit ConstraintIntervals(const AgentGraph& graph);

  /// Replaces the constraints (the previous ones are forgotten).
  void set(const std::vector<VertexConstraint>& vertices, const std::vector<MoveConstraint>& moves);

  const SafeInterval* safeIntervals(VertexId v, int& count) override;
  double earliestDeparture(VertexId from, int e, double t) override;
  /// The same for the move from -> to (no need for its edge index).
  double earliestDepartureTo(VertexId from, VertexId to, double t) const;

 private:
  void buildIntervals(const std::vector<VertexConstraint>& cons);
  void buildMoveIndex(const std::vector<MoveConstraint>& cons);

  const AgentGraph& graph_;
  // Safe intervals of constrained vertices (others have one: [0, inf]).
  std::vector<int> ivFirst_, ivCount_;
  std::vector<SafeInterval> ivs_;
  std::vector<VertexId> touchedV_;
  // Move constraints sorted by (from, to, t1); moveFirst_[from] indexes the first one.
  std::vector<MoveConstraint> moves_;
  std::vector<int> moveFirst_;
};

}  // namespace mapf
