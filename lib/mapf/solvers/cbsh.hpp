#pragma once
// CBSH (Felner et al. 2018; Li et al. 2019): ICBS with an admissible high-level heuristic from
// the pairwise conflicts of a node's paths, the minimum (weighted) vertex cover of
//   CG:  the cardinal conflict graph (edge weight 1),
//   DG:  the pairwise dependency graph (cardinal, or no conflict-free pair of MDD paths),
//   WDG: DG weighted by each pair's extra cost, from a 2-agent CBS (cached per pair of
//        stored paths: the paths fix the agents' constraints).
// With triples (on by default, DG and WDG), the cover also has three-agent hyperedges
// (cbsh_triple_dependency.hpp): x_a + x_b + x_c >= 1 where the pairs are independent but the
// three have no conflict-free choice of cheapest paths. They end the long plateaus of
// non-cardinal conflicts at one cost that a third agent causes (den312d). They are costlier
// than the pairwise edges, so they are computed only when a node is first popped
// (refinedHeuristic).
// The heuristic bounds the sum of costs only: under the makespan objective it is 0 (the
// solver is then ICBS), as its description says.
#include <string>
#include <unordered_map>
#include <vector>

#include <mapf/solvers/cbsh_pair_cbs.hpp>
#include <mapf/solvers/cbsh_triple_dependency.hpp>
#include <mapf/solvers/cbsh_vertex_cover.hpp>
#include <mapf/solvers/icbs.hpp>

namespace mapf {

enum class CbshHeuristic { CG, DG, WDG };

class CbshSearch : public IcbsSearch {
 public:
  /// `triples`: also the three-agent hyperedges of cbsh_triple_dependency.hpp (DG and WDG).
  CbshSearch(const Problem& problem, CbsOptions options, CbshHeuristic h, int pairBudget,
             bool triples = true)
      : IcbsSearch(problem, options),
        kind_(h),
        pairBudget_(pairBudget),
        pairCbs_(problem, graph_, distances_, options_.targetReasoning),
        triples_(triples) {}

 protected:
  /// The vertex cover of the pairwise edges.
  long long heuristic(const CbsNode& node, const Deadline& deadline) override;
  /// With triples: the cover of the pairwise edges and the three-agent hyperedges.
  long long refinedHeuristic(const CbsNode& node, const Deadline& deadline) override;

 private:
  /// The edge weight of the pair (0: independent) at `node`; -1 when the deadline expired.
  int pairWeight(const CbsNode& node, const Conflict& c, const Deadline& deadline);
  std::vector<Constraint> constraintsOf(const CbsNode& node, int agent) const;
  /// The pairwise edges of `node` (false: deadline).
  bool pairEdges(const CbsNode& node, const Deadline& deadline, std::vector<WeightedEdge>& out);
  /// The jointly dependent triples (a, b, x) of `node` for its independent conflicting pairs
  /// (a, b) (weight 0) and the agents x whose paths meet the pair's conflict-free choices;
  /// agents joined to a or b by a positive edge are skipped (the triple would add nothing).
  /// Verdicts are cached per triple of stored paths. False: deadline.
  bool dependentTriples(const CbsNode& node, const std::vector<WeightedEdge>& edges,
                        const Deadline& deadline, std::vector<TripleEdge>& out);

  CbshHeuristic kind_;
  int pairBudget_;  // expansions of WDG's 2-agent CBS before it takes its lower bound
  PairCbs pairCbs_;
  std::unordered_map<unsigned long long, int> weights_;  // (stored path a, stored path b)
  bool triples_;
  long long tripleWork_ = 0;  // joint states expanded by the triple tests
  struct TripleKey {
    int p[3];  // the three stored paths, sorted
    bool operator==(const TripleKey& o) const {
      return p[0] == o.p[0] && p[1] == o.p[1] && p[2] == o.p[2];
    }
  };
  struct TripleHash {
    size_t operator()(const TripleKey& k) const {
      return (static_cast<size_t>(k.p[0]) * 0x9E3779B97F4A7C15ULL) ^
             (static_cast<size_t>(k.p[1]) * 0xC2B2AE3D27D4EB4FULL) ^ static_cast<size_t>(k.p[2]);
    }
  };
  std::unordered_map<TripleKey, bool, TripleHash> tripleCache_;
  // per pair of stored paths (as weights_): where their conflict-free pairs of paths run
  std::unordered_map<unsigned long long, PairJoint> joints_;
  const PairJoint& jointOf(const CbsNode& node, int a, int b);
  /// Whether x and the pair (a, b) (`ab`: their joint MDD at `node`) are jointly dependent.
  bool tripleDependent(const CbsNode& node, int a, int b, int x, const PairJoint& ab);
};

class CbshSolver : public CbsSolverBase {
 public:
  CbshSolver();
  std::string name() const override { return "cbsh"; }
  std::string description() const override;
  bool optimal() const override { return true; }
  SolveResult solve(const Problem& problem, const Deadline& deadline) override;
};

void registerCbsh();

}  // namespace mapf
