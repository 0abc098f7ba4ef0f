#pragma once
// Increasing Cost Tree Search (Sharon et al. 2013) with pairwise pruning, a second optimal
// solver independent of CBS. The high level visits vectors of per-agent costs by increasing
// sum (breadth-first over the increasing cost tree, each vector once); a vector is a goal when
// the agents' MDDs of those costs hold one conflict-free combination of paths. Pairwise
// pruning: a vector whose MDDs of some two agents already admit no conflict-free pair
// (the joint MDD test of cbsh_dependency.hpp) is rejected before the k-agent search.
//
// Supported: sum of costs, stay at target, vertex and edge/swapping conflicts forbidden or
// allowed (following and cycle conflicts are refused: the k-agent step check below does not
// model them), on any graph. Other rules are refused with a message.
#include <string>

#include <mapf/model/problem.hpp>
#include <mapf/solvers/solver.hpp>

namespace mapf {

SolveResult solveIcts(const Problem& problem, const Deadline& deadline, bool pairwisePruning);

class IctsSolver : public Solver {
 public:
  IctsSolver();
  std::string name() const override { return "icts"; }
  std::string description() const override;
  bool optimal() const override { return true; }
  SolveResult solve(const Problem& problem, const Deadline& deadline) override;
};

void registerIcts();

}  // namespace mapf
