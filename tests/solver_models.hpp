#pragma once
// What the property tests need to know of a listed solver beyond mapf::SolverInfo.
#include <string>

namespace mapf::test {

/// Solvers whose plans are timed by the edges' lengths over the agents' speeds (continuous
/// time), not by unit steps: their optimum is not the discrete one (ccbs:
/// lib/mapf/solvers/ccbs.hpp). Every other solver plans unit steps.
inline bool continuousTimeSolver(const std::string& solver) { return solver == "ccbs"; }

}  // namespace mapf::test
