#pragma once
// Brute-force optimal MAPF for tests: A* over joint configurations of all agents, with one
// "done" flag per agent (an agent at its target may finish: from then on it stays there for
// ever, or leaves the graph, by the rules; its cost is the time it finished). Each joint
// step is checked against the forbidden conflict kinds by a plain loop over the agents,
// independent of CBS's conflict code. Exhaustive, so for tiny instances only (2-4 agents on
// grids up to about 5x5); it proves infeasibility by exhausting the joint state space.
#include <string>

#include <mapf/model/problem.hpp>
#include <mapf/solvers/solver.hpp>

namespace mapf {

/// Optimal for the problem's objective (soc, makespan or fuel) under its rules. Gives status
/// Error when the joint state space is too large to enumerate (`maxStates` stored states).
SolveResult solveJointState(const Problem& problem, const Deadline& deadline,
                            long long maxStates = 20'000'000);

/// The registered solver "joint-astar".
class JointStateSolver : public Solver {
 public:
  JointStateSolver();
  std::string name() const override { return "joint-astar"; }
  std::string description() const override {
    return "exhaustive A* over joint states: optimal for every rule, tiny instances only; "
           "point agents only (refuses shapes and radii)";
  }
  bool optimal() const override { return true; }
  SolveResult solve(const Problem& problem, const Deadline& deadline) override;
};

void registerJointState();

}  // namespace mapf
