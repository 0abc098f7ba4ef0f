#pragma once
// Prioritized planning (Silver 2005): agents one after the other in a priority order, each
// planned by the space-time A* around the reserved paths of the agents before it. Fast but
// neither optimal nor complete.
//
// The reservations encode every forbidden conflict kind with respect to earlier paths (and,
// under stay-at-target, their final vertices for ever). When an agent finds no path around
// them the solver stops with status Error, "prioritized planning found no plan for agent i":
// another order might succeed, so that is not a proof of infeasibility. Infeasible is
// returned only when the preflight proves it (e.g. a target unreachable from its source).
#include <string>
#include <vector>

#include <mapf/model/problem.hpp>
#include <mapf/search/constraint_table.hpp>
#include <mapf/solvers/solver.hpp>

namespace mapf {

/// Adds to `table` what an agent planned after `path` may not do, under `rules`.
/// `moves` (may be null) receives the path's moves when cycle conflicts are forbidden.
void reservePath(const DiscretePath& path, const Rules& rules, ConstraintTable& table,
                 MoveReservations* moves);

/// Plans the agents in `order`; the result has status Solved, Timeout, Error or Infeasible.
SolveResult planPrioritized(const Problem& problem, const std::vector<int>& order,
                            const Deadline& deadline);

/// The registered solver "pp" (parameters: order=index|random, seed).
class PrioritizedSolver : public Solver {
 public:
  PrioritizedSolver();
  std::string name() const override { return "pp"; }
  std::string description() const override;
  bool optimal() const override { return false; }
  SolveResult solve(const Problem& problem, const Deadline& deadline) override;
};

void registerPrioritized();

}  // namespace mapf
