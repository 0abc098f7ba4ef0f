#include "plan_check.hpp"

#include <algorithm>
#include <functional>
#include <sstream>

#include <mapf/validate/discrete_validator.hpp>

namespace mapf::test {

namespace {

PlanCheck ownCheck(const Problem& problem, const DiscretePlan& plan) {
  PlanCheck out;
  std::ostringstream why;
  const int n = problem.numAgents();
  const bool stay = problem.rules.atTarget == AtTarget::Stay;
  const ConflictSet& f = problem.rules.forbidden;
  if (static_cast<int>(plan.paths.size()) != n) {
    out.problems = "wrong number of paths";
    return out;
  }
  int horizon = 0;
  for (int i = 0; i < n; ++i) {
    const DiscretePath& p = plan.paths[i];
    if (p.empty()) {
      why << "agent " << i << ": empty path; ";
      continue;
    }
    horizon = std::max(horizon, static_cast<int>(p.size()));
    if (p.front() != problem.agents[i].start) why << "agent " << i << ": wrong start; ";
    if (p.back() != problem.agents[i].goal) why << "agent " << i << ": does not end at goal; ";
    for (size_t t = 1; t < p.size(); ++t)
      if (p[t] != p[t - 1] && !problem.g().hasEdge(p[t - 1], p[t]))
        why << "agent " << i << ": jumps at " << t << "; ";
  }
  if (!why.str().empty()) {
    out.problems = why.str();
    return out;
  }
  // where agent i is at t (-1: gone, under disappear-at-target)
  auto at = [&](int i, int t) -> VertexId {
    const DiscretePath& p = plan.paths[i];
    if (t < static_cast<int>(p.size())) return p[t];
    return stay ? p.back() : -1;
  };
  for (int t = 0; t <= horizon; ++t) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        if (i == j) continue;
        const VertexId a = at(i, t), b = at(j, t);
        if (f.forbids(ConflictKind::Vertex) && i < j && a != -1 && a == b)
          why << "vertex " << i << "," << j << " at " << t << "; ";
        if (t == 0) continue;
        const VertexId a0 = at(i, t - 1), b0 = at(j, t - 1);
        const bool iMoves = a0 != -1 && a != -1 && a0 != a;
        const bool jMoves = b0 != -1 && b != -1 && b0 != b;
        if (f.forbids(ConflictKind::Edge) && i < j && iMoves && jMoves && a0 == b0 && a == b)
          why << "edge " << i << "," << j << " at " << t << "; ";
        if (f.forbids(ConflictKind::Swapping) && i < j && iMoves && jMoves && a0 == b && a == b0)
          why << "swapping " << i << "," << j << " at " << t << "; ";
        if (f.forbids(ConflictKind::Following) && iMoves && b0 != -1 && b0 == a)
          why << "following " << j << "->" << i << " at " << t << "; ";
      }
    }
    if (t > 0 && f.forbids(ConflictKind::Cycle)) {
      // agents moving at t; i -> j when i enters the vertex j leaves
      std::vector<int> state(n, 0);
      std::function<bool(int)> cyclic = [&](int i) {
        state[i] = 1;
        for (int j = 0; j < n; ++j) {
          const VertexId j0 = at(j, t - 1), j1 = at(j, t);
          if (j == i || j0 == -1 || j1 == -1 || j0 == j1 || j0 != at(i, t)) continue;
          if (state[j] == 1 || (state[j] == 0 && cyclic(j))) return true;
        }
        state[i] = 2;
        return false;
      };
      for (int i = 0; i < n; ++i) {
        const VertexId i0 = at(i, t - 1), i1 = at(i, t);
        if (i0 == -1 || i1 == -1 || i0 == i1 || state[i] != 0) continue;
        if (cyclic(i)) {
          why << "cycle at " << t << "; ";
          break;
        }
      }
    }
  }
  out.problems = why.str();
  std::vector<VertexId> goals;
  for (const Agent& a : problem.agents) goals.push_back(a.goal);
  out.costs = discreteCosts(plan, goals);
  return out;
}

}  // namespace

PlanCheck checkDiscretePlan(const Problem& problem, const DiscretePlan& plan) {
  PlanCheck out = ownCheck(problem, plan);
  const ValidationReport report = validateDiscretePlan(problem, plan);
  std::ostringstream why;
  for (const std::string& e : report.errors) why << "validator: " << e << "; ";
  for (const ConflictReport& c : report.conflicts) {
    why << "validator: " << conflictKindName(c.kind) << " [";
    for (int a : c.agents) why << a << " ";
    why << "] at " << c.t << "; ";
  }
  if (report.valid != why.str().empty()) why << "validator: valid flag disagrees; ";
  if (out.valid() && report.valid &&
      (report.soc != out.costs.soc || report.makespan != out.costs.makespan ||
       report.fuel != out.costs.fuel))
    why << "validator costs differ; ";
  out.problems += why.str();
  return out;
}

PlanCheck checkPlan(const Problem& problem, const Plan& plan) {
  auto d = toDiscretePlan(plan);
  if (!d) {
    PlanCheck out;
    out.problems = "plan is not discrete";
    return out;
  }
  return checkDiscretePlan(problem, *d);
}

}  // namespace mapf::test
