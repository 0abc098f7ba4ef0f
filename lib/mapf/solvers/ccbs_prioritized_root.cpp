#include <mapf/solvers/ccbs_prioritized_root.hpp>

#include <string>

#include <mapf/solvers/sipp_pp_search.hpp>

namespace mapf {

namespace {

// At most this many priority orders, none started once this share of the time limit is gone:
// the root is a head start for the search, not a search of orders.
constexpr int kMaxOrders = 4;
constexpr double kOrderShare = 0.25;

// One pass over `order`, going on past the agents that find no path; false on timeout.
bool planPass(SippPpSearch& pp, const std::vector<int>& order, double w, const Deadline& deadline,
              std::vector<PrioritizedRootPath>& root, std::vector<int>& failed) {
  root.assign(order.size(), {});
  failed.clear();
  pp.clearReservations(order);
  for (int a : order) {
    if (deadline.expired()) return false;
    SippResult r = pp.planAgent(a);
    if (r.status == SippResult::Status::Timeout) return false;
    if (r.status != SippResult::Status::Found) {
      failed.push_back(a);
      continue;
    }
    pp.reserve(a, r.path);
    root[a].found = true;
    root[a].withinBound = r.cost <= w * pp.alone(a);
    root[a].cost = r.cost;
    root[a].lowerBound = pp.alone(a);
    root[a].path = std::move(r.path);
  }
  return true;
}

}  // namespace

bool prioritizedRoot(const Problem& problem, double w, const Deadline& deadline,
                     std::vector<PrioritizedRootPath>& root, SolveStats& stats,
                     std::unique_ptr<SippPpSearch>* search) {
  const int n = problem.numAgents();
  root.assign(n, {});
  SippPpOptions options;
  auto kept = std::make_unique<SippPpSearch>(problem, options, deadline);
  SippPpSearch& pp = *kept;
  std::string why;
  // Not ready but in time: ccbs's own checks decide (it found the problem feasible so far).
  if (pp.prepare(why) != SippPpSearch::Prepared::Ready) return !deadline.expired();
  const double limit = deadline.elapsedSeconds() + deadline.remainingSeconds();
  std::vector<int> order = pp.initialOrder(), failed;
  size_t fewestFailed = static_cast<size_t>(n) + 1;
  bool inTime = true;
  std::vector<PrioritizedRootPath> pass;
  for (int k = 0; k < kMaxOrders; ++k) {
    if (k > 0 && deadline.elapsedSeconds() > kOrderShare * limit) break;
    if (!(inTime = planPass(pp, order, w, deadline, pass, failed))) break;
    if (failed.size() < fewestFailed) {
      fewestFailed = failed.size();
      root.swap(pass);
    }
    if (failed.empty()) break;
    // The next order: the agents that failed first (as sipp-pp's restarts), then the others
    // in this order.
    std::vector<char> first(n, 0);
    for (int a : failed) first[a] = 1;
    std::vector<int> next = failed;
    for (int a : order)
      if (!first[a]) next.push_back(a);
    order.swap(next);
  }
  stats.lowLevelSearches += pp.stats().lowLevelSearches;
  stats.lowLevelExpanded += pp.stats().lowLevelExpanded;
  if (inTime && search && fewestFailed == 0) {
    pp.paths().assign(n, {});
    for (int a = 0; a < n; ++a) pp.paths()[a] = root[a].path;
    *search = std::move(kept);
  }
  return inTime;
}

}  // namespace mapf
