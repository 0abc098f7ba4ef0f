#pragma once
// Improved CBS (Boyarski et al. 2015): conflicts classified with MDDs as cardinal,
// semi-cardinal or non-cardinal, and split in that order; bypass (CbsOptions::bypass).
//
// For every pair of agents the node keeps its best conflict (cardinal first, then earliest),
// not just its earliest one. A branch is "forced" for its agent when every path of the
// agent's MDD (its cheapest paths under its constraints) violates one of the branch's
// constraints: then that child's cost rises. Cardinal: every branch forced; semi-cardinal:
// some. Classification changes only which conflict is split, so ICBS stays optimal under
// every rule CBS supports.
#include <memory>
#include <vector>

#include <mapf/search/mdd.hpp>
#include <mapf/search/mdd_cache.hpp>
#include <mapf/solvers/cbs.hpp>
#include <mapf/solvers/cbs_corridor_reasoning.hpp>

namespace mapf {

class IcbsSearch : public CbsSearch {
 public:
  IcbsSearch(const Problem& problem, CbsOptions options) : CbsSearch(problem, options) {}

 protected:
  ConflictPtr chooseConflict(const CbsNode& node) const override;
  ConflictPtr findPairConflict(const CbsNode& node, int a, int b,
                               const Deadline& deadline) override;

  /// The MDD of `agent`'s path at `node` (its cost, its constraints), built once per stored
  /// path while the cache keeps it.
  std::shared_ptr<const Mdd> mddOf(const CbsNode& node, int agent);
  /// Per time step, the only vertex of the agent's MDD at `node` (cached per stored path).
  const std::vector<VertexId>& singletonsOf(const CbsNode& node, int agent);
  /// Whether every MDD path of the branch's agent violates a constraint of the branch.
  bool branchForced(const CbsNode& node, const std::vector<Constraint>& branch);
  Cardinality classify(const CbsNode& node, const Conflict& c);
  /// Steps from the agent's start to every vertex on the empty map (built once per agent).
  const std::vector<int>& fromStartOf(int agent);

 private:
  std::vector<std::vector<VertexId>> singletons_;  // per stored path; empty: not yet built
  std::vector<char> singletonsBuilt_;
  ConstraintTable mddConstraints_{problem_.g().numVertices()};
  MddCache mdds_;
  std::vector<std::vector<int>> fromStart_;  // per agent; empty: not yet built
  CorridorReasoning corridor_{graph_};
};

/// The registered solver "icbs".
class IcbsSolver : public CbsSolverBase {
 public:
  IcbsSolver();
  std::string name() const override { return "icbs"; }
  std::string description() const override;
  bool optimal() const override { return true; }
  SolveResult solve(const Problem& problem, const Deadline& deadline) override;
};

void registerIcbs();

}  // namespace mapf
