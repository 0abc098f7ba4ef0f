#include <mapf/solvers/sipp_lns.hpp>

#include <algorithm>
#include <chrono>
#include <functional>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <mapf/continuous/paths_collide.hpp>
#include <mapf/solvers/lns_improvement.hpp>
#include <mapf/solvers/sipp_pp_search.hpp>

namespace mapf {

namespace {

struct LnsOptions {
  SippPpOptions initial;
  LnsImprovementOptions improvement;
  long long iterations = 0;  // 0: until the time limit
  double initialShare = 0.25;
  unsigned long long seed = 0;
};

class SippLnsSearch {
 public:
  SippLnsSearch(const Problem& p, const LnsOptions& o, const Deadline& d,
                std::function<void(double)> report)
      : problem_(p), opt_(o), deadline_(d), n_(p.numAgents()), report_(std::move(report)),
        rng_(o.seed) {}

  SolveResult run();

 private:
  // The first plan: sipp-pp's orders, then the repair; false when the time ran out.
  bool firstPlan(std::string& why);
  bool repair(std::string& why);
  // The improvement (lns_improvement.hpp) until the time limit, the bound on iterations or
  // the sum of the single-agent shortest times (no plan costs less).
  void improve(LnsImprovement& lns);

  // n with random agents added up to the neighbourhood's size.
  std::vector<int> randomNeighbourhood(std::vector<int> n);
  // The repair's replanning: the agents of n (a random order) against all others, each by
  // planOrSoft; false only on timeout.
  bool replan(const std::vector<int>& n, std::map<int, TimedPath>& fresh);
  // A path around every reservation (SIPP) or, when there is none, the one with the fewest
  // collisions with them (soft SIPP); false on timeout.
  bool planOrSoft(int a, TimedPath& path);
  // MAPF-LNS2's collision neighbourhood: a random colliding agent's connected component of
  // the collision graph, a random walk in it when it is larger than the neighbourhood, and
  // random agents when it is smaller.
  std::vector<int> collisionNeighbourhood(const std::vector<std::set<int>>& collisions);
  const std::vector<TimedPath>& paths() const { return pp_->paths(); }
  // The agents colliding with `a` in the current plan (the table holds all of it), by the
  // validator's rule (paths_collide.hpp).
  std::set<int> collisionsOf(int a);

  const Problem& problem_;
  LnsOptions opt_;
  const Deadline& deadline_;
  int n_;
  std::function<void(double)> report_;
  std::mt19937_64 rng_;
  std::unique_ptr<SippPpSearch> pp_;
  std::vector<char> inSet_;  // scratch: membership of a neighbourhood
  long long iterations_ = 0;
  long long repairIterations_ = 0;
};

std::vector<int> SippLnsSearch::randomNeighbourhood(std::vector<int> n) {
  addRandomAgents(n, opt_.improvement.neighborhood, n_, rng_);
  return n;
}

bool SippLnsSearch::planOrSoft(int a, TimedPath& path) {
  SippResult r = pp_->planAgent(a);
  if (r.status == SippResult::Status::Found) {
    path = std::move(r.path);
    return true;
  }
  if (r.status == SippResult::Status::Timeout) return false;
  SoftSippResult soft = pp_->planAgentSoft(a);
  if (soft.status != SippResult::Status::Found) return false;  // (timed out: the target is reachable)
  path = std::move(soft.path);
  return true;
}

bool SippLnsSearch::replan(const std::vector<int>& n, std::map<int, TimedPath>& fresh) {
  std::vector<int> order = n;
  std::shuffle(order.begin(), order.end(), rng_);
  for (int a : order) inSet_[a] = 1;
  pp_->clearReservations(order);
  for (int b = 0; b < n_; ++b)
    if (!inSet_[b]) pp_->reserve(b, paths()[b]);
  for (int a : order) inSet_[a] = 0;
  for (int a : order) {
    if (deadline_.expired()) return false;
    TimedPath path;
    if (!planOrSoft(a, path)) return false;
    pp_->reserve(a, path);
    fresh[a] = std::move(path);
  }
  return true;
}

std::set<int> SippLnsSearch::collisionsOf(int a) {
  const ReservationTable& table = pp_->table();
  const TimedPath& p = paths()[a];
  std::set<int> near;
  auto add = [&](const std::vector<int>& segments) {
    for (int s : segments)
      if (table.segment(s).agent != a) near.insert(table.segment(s).agent);
  };
  for (size_t k = 0; k < p.size(); ++k) {
    add(table.nearVertex(p[k].v));
    if (k + 1 < p.size() && p[k + 1].v != p[k].v) add(table.nearEdge(table.edgeOf(p[k].v, p[k + 1].v)));
  }
  std::set<int> colliding;
  for (int b : near)
    if (pathsCollide(problem_, pp_->geometry(), a, p, b, paths()[b])) colliding.insert(b);
  return colliding;
}

std::vector<int> SippLnsSearch::collisionNeighbourhood(
    const std::vector<std::set<int>>& collisions) {
  std::vector<int> colliding;
  for (int a = 0; a < n_; ++a)
    if (!collisions[a].empty()) colliding.push_back(a);
  const int centre = colliding[std::uniform_int_distribution<size_t>(0, colliding.size() - 1)(rng_)];
  // Its connected component, breadth first.
  std::vector<int> component{centre};
  inSet_[centre] = 1;
  for (size_t q = 0; q < component.size(); ++q)
    for (int b : collisions[component[q]])
      if (!inSet_[b]) {
        inSet_[b] = 1;
        component.push_back(b);
      }
  for (int b : component) inSet_[b] = 0;
  if (static_cast<int>(component.size()) <= opt_.improvement.neighborhood)
    return randomNeighbourhood(std::move(component));
  // A random walk on the collision graph from the centre until it has met enough agents
  // (bounded: a walk may circle in a dense part of the component).
  std::vector<int> n{centre};
  inSet_[centre] = 1;
  int at = centre;
  for (long long step = 0; static_cast<int>(n.size()) < opt_.improvement.neighborhood &&
                           step < 100LL * opt_.improvement.neighborhood; ++step) {
    const std::set<int>& next = collisions[at];
    auto it = next.begin();
    std::advance(it, std::uniform_int_distribution<size_t>(0, next.size() - 1)(rng_));
    at = *it;
    if (!inSet_[at]) {
      inSet_[at] = 1;
      n.push_back(at);
    }
  }
  for (int b : n) inSet_[b] = 0;
  return n;
}

bool SippLnsSearch::repair(std::string& why) {
  std::vector<TimedPath>& paths = pp_->paths();
  // The colliding first plan: the last order's agents up to its failure are reserved.
  std::vector<int> rest;
  for (int a = 0; a < n_; ++a)
    if (paths[a].empty()) rest.push_back(a);
  std::shuffle(rest.begin(), rest.end(), rng_);
  for (int a : rest) {
    if (deadline_.expired() || !planOrSoft(a, paths[a])) return false;
    pp_->reserve(a, paths[a]);
  }
  // Its collisions, as pairs (the table holds every path).
  std::vector<std::set<int>> collisions(n_);
  long long pairs = 0;
  for (int a = 0; a < n_; ++a) {
    if (deadline_.expired()) return false;
    collisions[a] = collisionsOf(a);
    pairs += static_cast<long long>(collisions[a].size());
  }
  pairs /= 2;
  while (pairs > 0) {
    if (deadline_.expired()) {
      why = "time limit reached while repairing the first plan (" + std::to_string(pairs) +
            " colliding pairs of agents left)";
      return false;
    }
    ++repairIterations_;
    const std::vector<int> n = collisionNeighbourhood(collisions);
    std::map<int, TimedPath> fresh;
    if (!replan(n, fresh)) continue;  // timed out: the loop ends
    // The table now holds the new plan: only the pairs with an agent of n change.
    std::map<int, TimedPath> old;
    for (auto& [a, p] : fresh) {
      old[a] = std::move(paths[a]);
      paths[a] = std::move(p);
    }
    for (int a : n) inSet_[a] = 1;
    auto pairsOf = [&](const std::vector<std::set<int>>& c) {
      long long k = 0;
      for (int a : n)
        for (int b : c[a]) k += inSet_[b] ? 1 : 2;  // (pairs inside n are seen twice)
      return k / 2;
    };
    const long long before = pairsOf(collisions);
    std::vector<std::set<int>> now = collisions;
    for (int a : n)
      for (int b : now[a]) now[b].erase(a);
    for (int a : n) {
      now[a] = collisionsOf(a);
      for (int b : now[a]) now[b].insert(a);
    }
    const long long after = pairsOf(now);
    for (int a : n) inSet_[a] = 0;
    if (after <= before) {  // (MAPF-LNS2 keeps a plan with as many collisions: it moves on)
      collisions = std::move(now);
      pairs += after - before;
    } else {
      for (auto& [a, p] : old) paths[a] = std::move(p);
    }
  }
  return true;
}

bool SippLnsSearch::firstPlan(std::string& why) {
  switch (pp_->searchOrders(why)) {
    case SippPpSearch::Orders::Solved:
      repairIterations_ = 0;
      return true;
    case SippPpSearch::Orders::Timeout:
      return false;
    case SippPpSearch::Orders::Failed:
    case SippPpSearch::Orders::Bounded:
      break;
  }
  why = "time limit reached";
  return repair(why);
}

void SippLnsSearch::improve(LnsImprovement& lns) {
  const double bound = lns.lowerBound() + 1e-9 * std::max(1.0, lns.lowerBound());
  while (!deadline_.expired() && (opt_.iterations == 0 || iterations_ < opt_.iterations) &&
         lns.soc() > bound) {
    ++iterations_;
    if (lns.step()) report_(lns.soc());
  }
}

SolveResult SippLnsSearch::run() {
  SolveResult res;
  pp_ = std::make_unique<SippPpSearch>(problem_, opt_.initial, deadline_);
  auto finish = [&](SolveStatus status, std::string message) {
    res.status = status;
    res.message = std::move(message);
    res.stats = pp_->stats();
    res.stats.iterations = iterations_;
    res.stats.repairIterations = repairIterations_;
    return res;
  };
  std::string why;
  switch (pp_->prepare(why)) {
    case SippPpSearch::Prepared::Ready:
      break;
    case SippPpSearch::Prepared::Timeout:
      return finish(SolveStatus::Timeout, why);
    case SippPpSearch::Prepared::Infeasible:
      return finish(SolveStatus::Infeasible, why);
    case SippPpSearch::Prepared::Error:
      return finish(SolveStatus::Error, "sipp-lns: " + why.substr(why.find(':') + 2));
  }
  inSet_.assign(n_, 0);
  if (!firstPlan(why)) return finish(SolveStatus::Timeout, why);
  LnsImprovement lns(*pp_, problem_, opt_.improvement, rng_, deadline_);
  const double initialSoc = lns.soc(), initialSeconds = deadline_.elapsedSeconds();
  report_(lns.soc());
  improve(lns);

  res.status = SolveStatus::Solved;
  res.plan.paths = pp_->paths();
  std::vector<VertexId> goals;
  for (const Agent& a : problem_.agents) goals.push_back(a.goal);
  res.costs = timedCosts(res.plan, problem_.g(), goals);
  res.stats = pp_->stats();
  res.stats.initialSoc = initialSoc;
  res.stats.initialRuntimeSeconds = initialSeconds;
  res.stats.iterations = iterations_;
  res.stats.repairIterations = repairIterations_;
  return res;
}

SippPpOrder orderOf(const std::string& v) {
  if (v == "given") return SippPpOrder::Given;
  if (v == "longest-first") return SippPpOrder::LongestFirst;
  if (v == "random") return SippPpOrder::Random;
  return SippPpOrder::ShortestFirst;
}

class SippLnsSolver : public Solver {
 public:
  SippLnsSolver() {
    declareParam("order", "shortest-first",
                 ParamDomain::oneOf({"given", "shortest-first", "longest-first", "random"}),
                 "the first plan's priority order (as sipp-pp's)");
    declareParam("seed", "0", ParamDomain::integer(0, 9007199254740992.0),  // 2^53: exact
                 "seed of the restarts' orders, the neighbourhoods and the replanning orders");
    declareParam("neighborhood", "8", ParamDomain::integer(2, 1e6),
                 "agents replanned per iteration");
    declareParam("neighborhood_kind", "adaptive",
                 ParamDomain::oneOf({"adaptive", "agent", "random", "map"}),
                 "how neighbourhoods are chosen: around the most delayed agent, at random, "
                 "around a random vertex, or adaptive (weights by recent improvements)");
    declareParam("iterations", "0", ParamDomain::integer(0, 9007199254740992.0),
                 "at most this many improvement iterations (0: until the time limit)");
    declareParam("initial_orders", "0", ParamDomain::integer(0, 9007199254740992.0),
                 "at most this many priority orders for the first plan before the repair (0: "
                 "no bound but initial_share)");
    declareParam("initial_share", "0.25", ParamDomain::real(0, 1),
                 "share of the time limit the first plan's orders may take before the repair");
  }
  std::string name() const override { return "sipp-lns"; }
  std::string description() const override {
    return "anytime large neighbourhood search in continuous time: sipp-pp's first plan "
           "(repaired when its orders fail), then neighbourhoods replanned by SIPP while the "
           "sum of costs drops (discs, point agents, shapes); suboptimal, incomplete";
  }
  bool optimal() const override { return false; }

  SolveResult solve(const Problem& problem, const Deadline& deadline) override {
    LnsOptions o;  // (the values were checked when they were set)
    o.initial.order = orderOf(param("order"));
    o.seed = static_cast<unsigned long long>(doubleParam("seed"));
    o.initial.seed = o.seed;
    o.initial.restarts = true;
    o.initial.agentDistances = true;
    o.initial.maxOrders = static_cast<long long>(doubleParam("initial_orders"));
    o.improvement.kind = param("neighborhood_kind");
    o.improvement.neighborhood = static_cast<int>(doubleParam("neighborhood"));
    o.iterations = static_cast<long long>(doubleParam("iterations"));
    const double share = doubleParam("initial_share");
    o.initial.orderSeconds = deadline.elapsedSeconds() + share * deadline.remainingSeconds();
    if (std::isnan(o.initial.orderSeconds)) o.initial.orderSeconds = kInf;  // (0 x inf)
    if (std::string why = sippPpRefusal(problem, "sipp-lns"); !why.empty())
      return mapf::refusal(why);
    const auto t0 = std::chrono::steady_clock::now();
    auto report = [this, &deadline](double soc) {
      reportProgress({deadline.elapsedSeconds(), soc});
    };
    SolveResult res = keep(std::make_unique<SippLnsSearch>(problem, o, deadline, report)).run();
    res.stats.runtimeSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
  }
};

}  // namespace

void registerSippLns() {
  registerSolver("sipp-lns", [] { return std::make_unique<SippLnsSolver>(); });
}

}  // namespace mapf
