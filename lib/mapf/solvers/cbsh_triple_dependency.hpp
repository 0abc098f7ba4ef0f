#pragma once
// Three-agent dependency for CBSH's heuristic. WDG's edges only see pairs: when agents a and b
// have a conflict-free pair of cheapest paths, their edge weight is 0, even if every such pair
// meets a third agent c's cheapest paths. Then on a plateau of non-cardinal conflicts CBS
// splits a and b again and again at the same cost. Three agents are (jointly) dependent when
// no choice of one cheapest path each (one path of each MDD) is free of conflicts among the
// three: then at least one of them costs more in every plan below the node, a hyperedge
// x_a + x_b + x_c >= 1 of the vertex cover (cbsh_vertex_cover.hpp), which stays admissible
// beside the pairwise edges (the true extra costs satisfy every one of these inequalities).
//
// Found by a breadth-first search over the joint MDD of the three, one level per time step,
// as mddsDependent does for two. As there, only the vertex, edge and swapping conflicts the
// rules forbid are counted, and a joint level larger than `maxLevel` gives up with
// "independent": both can only miss a dependency, never invent one.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <mapf/model/plan.hpp>
#include <mapf/model/rules.hpp>
#include <mapf/search/mdd.hpp>

namespace mapf {

/// `work` (optional) is increased by the joint states expanded.
bool mddsTripleDependent(const Mdd& a, const Mdd& b, const Mdd& c, const Rules& rules,
                         size_t maxLevel = 4000, long long* work = nullptr);

/// Two agents' conflict-free pairs of cheapest paths, as the layers of their joint MDD that
/// lie on at least one such pair (after the last layer each agent rests at its goal or is
/// absent). `known` is false when a joint layer exceeded maxLevel (nothing is then known);
/// `dependent` when no conflict-free pair exists at all.
class PairJoint {
 public:
  PairJoint() = default;
  PairJoint(std::shared_ptr<const Mdd> a, std::shared_ptr<const Mdd> b, const Rules& rules,
            size_t maxLevel = 4000);
  bool known() const { return known_; }
  bool dependent() const { return dependent_; }
  /// Whether path p (at its last vertex after its end when `stays`) is ever at a vertex of
  /// the pair's conflict-free choices at its time. One that is not has no vertex conflict with
  /// any of them (it may still swap with one: callers only skip such agents, which can only
  /// miss a dependency).
  bool meets(const DiscretePath& p, bool stays) const;
  /// Whether some conflict-free pair is also free of conflicts with path p: a witness that
  /// the three are independent (found depth first: usually along the first branch).
  bool avoidable(const DiscretePath& p, bool stays) const;
  /// Whether the pair and a third agent of MDD x are jointly dependent: the joint search of
  /// mddsTripleDependent over the pair's kept layers only (every conflict-free choice of the
  /// three holds a conflict-free pair), so far fewer joint states. False when unknown or a
  /// joint layer exceeds maxLevel.
  bool dependentWith(const Mdd& x, size_t maxLevel = 4000) const;
  /// The joint states expanded so far (building, avoidable, dependentWith): a measure of work.
  long long work() const { return work_; }

 private:
  std::shared_ptr<const Mdd> a_, b_;
  Rules rules_;
  bool known_ = false, dependent_ = false;
  mutable long long work_ = 0;
  int last_ = 0;
  std::vector<std::vector<uint64_t>> levels_;  // packed (i, j) joint states, sorted
  std::vector<std::vector<VertexId>> usedA_, usedB_;  // their vertices, sorted
  std::vector<VertexId> anywhere_;  // every such vertex (and the rests), sorted
};

/// The MDD holding one path only (the agent at its last vertex after it, or absent under
/// disappear-at-target). With it in place of an agent's MDD, "independent" is a witness: a
/// conflict-free choice that uses that path, cheaper to find than the full joint search.
Mdd singlePathMdd(const DiscretePath& path, AtTarget atTarget);

}  // namespace mapf
