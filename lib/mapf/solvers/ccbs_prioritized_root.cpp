#include <mapf/solvers/ccbs_prioritized_root.hpp>

#include <string>

#include <mapf/solvers/sipp_pp_search.hpp>

namespace mapf {

bool prioritizedRoot(const Problem& problem, double w, const Deadline& deadline,
                     std::vector<PrioritizedRootPath>& root, SolveStats& stats) {
  const int n = problem.numAgents();
  root.assign(n, {});
  SippPpOptions options;
  options.restarts = false;
  SippPpSearch pp(problem, options, deadline);
  std::string why;
  // Not ready but in time: ccbs's own checks decide (it found the problem feasible so far).
  if (pp.prepare(why) != SippPpSearch::Prepared::Ready) return !deadline.expired();
  const std::vector<int> order = pp.initialOrder();
  pp.clearReservations(order);
  bool inTime = true;
  for (int a : order) {
    if (deadline.expired()) {
      inTime = false;
      break;
    }
    SippResult r = pp.planAgent(a);
    if (r.status == SippResult::Status::Timeout) {
      inTime = false;
      break;
    }
    if (r.status != SippResult::Status::Found) continue;
    pp.reserve(a, r.path);
    root[a].found = true;
    root[a].withinBound = r.cost <= w * pp.alone(a);
    root[a].cost = r.cost;
    root[a].lowerBound = pp.alone(a);
    root[a].path = std::move(r.path);
  }
  stats.lowLevelSearches += pp.stats().lowLevelSearches;
  stats.lowLevelExpanded += pp.stats().lowLevelExpanded;
  return inTime;
}

}  // namespace mapf
