#include <mapf/solvers/sipp_pp_search.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numeric>
#include <set>

#include <mapf/model/point_agents.hpp>

namespace mapf {

namespace {

// The caches of unsafe intervals of one footprint and speed are kept across agents while
// they hold less than this; beyond it the least recently used one is dropped (and rebuilt
// when its footprint and speed come again).
constexpr size_t kCacheBudgetBytes = size_t{512} << 20;
// Up to this many agents (7! = 5040 orders) restarts try each order once and then stop (status
// error) rather than repeat orders until the time limit.
constexpr int kEnumerableAgents = 7;
// With SippPpOptions::agentDistances, the agents' own distance tables take at most this much.
constexpr size_t kAgentDistanceBytes = size_t{128} << 20;

}  // namespace

// Why the problem's rules or agents cannot be planned ("" when they can).
std::string sippPpRefusal(const Problem& problem, const std::string& solver) {
  if (problem.rules.atTarget != AtTarget::Stay)
    return solver + " supports stay-at-target only, not disappear-at-target";
  if (!(problem.rules.forbidden == ConflictSet::standard()))
    return solver + " forbids every overlap of the agents in continuous time (the default "
           "vertex,edge,swapping); it cannot plan with forbidden conflicts " +
           (problem.rules.forbidden.kinds().empty() ? std::string("none")
                                                    : problem.rules.forbidden.toString());
  if (problem.rules.objective != Objective::SumOfCosts &&
      problem.rules.objective != Objective::Makespan)
    return solver + std::string(" plans for soc or makespan, not ") +
           objectiveName(problem.rules.objective);
  if (!problem.graph) return solver + ": the problem has no graph";
  for (int a = 0; a < problem.numAgents(); ++a) {
    const Agent& ag = problem.agents[a];
    if (!problem.g().valid(ag.start) || !problem.g().valid(ag.goal))
      return "agent " + std::to_string(a) + " has an invalid source or target";
    if (!(ag.speed > 0) || !std::isfinite(ag.speed) || !(ag.radius >= 0) ||
        !std::isfinite(ag.radius))
      return "agent " + std::to_string(a) + " needs speed > 0 and radius >= 0";
  }
  return "";
}

SippPpSearch::SippPpSearch(const Problem& p, const SippPpOptions& o, const Deadline& d)
    : problem_(p), opt_(o), deadline_(d), n_(p.numAgents()) {}

bool SippPpSearch::buildGeometry(std::string& error) {
  std::vector<double> radii(n_);
  bool shaped = false;
  for (int a = 0; a < n_; ++a) {
    radii[a] = problem_.agents[a].radius;
    shaped = shaped || !problem_.agents[a].shape.empty();
  }
  if (!shaped) {
    geometry_ = std::make_unique<DiscPairGeometry>(std::move(radii), kPointHeadway);
    return true;
  }
  const ShapedGeometryFactory* factory = shapedGeometryFactory();
  if (!factory) {
    error = "sipp-pp: shaped agents need the geometry module (mapf::geometry::registerShapedAgents)";
    return false;
  }
  try {
    geometry_ = (*factory)(problem_, radii);
  } catch (const std::exception& ex) {
    error = std::string("sipp-pp: ") + ex.what();
    return false;
  }
  return true;
}

bool SippPpSearch::buildGraphs(std::string& infeasible) {
  std::vector<std::string> keys;
  std::map<std::string, int> classKeys;
  graphOf_.assign(n_, -1);
  classOf_.assign(n_, -1);
  for (int a = 0; a < n_; ++a) {
    const Agent& ag = problem_.agents[a];
    const bool shaped = !ag.shape.empty();
    std::string key;
    if (shaped) {
      key = geometry_->footprintKey(a);
    } else {
      char buf[40];
      std::snprintf(buf, sizeof buf, "radius %.17g", ag.radius);
      key = buf;
    }
    for (size_t k = 0; k < keys.size(); ++k)
      if (keys[k] == key) graphOf_[a] = static_cast<int>(k);
    if (graphOf_[a] < 0) {
      graphOf_[a] = static_cast<int>(graphs_.size());
      keys.push_back(key);
      if (shaped) {
        const PairGeometry& geo = *geometry_;
        const GridMap* map = problem_.grid ? &problem_.grid->map() : nullptr;
        graphs_.push_back(std::make_unique<AgentGraph>(
            problem_, [&geo, map, a](Cell u, Cell v) { return geo.footprintClear(a, *map, u, v); },
            ag.radius, deadline_));
      } else {
        graphs_.push_back(std::make_unique<AgentGraph>(problem_, ag.radius, deadline_));
      }
      sipps_.push_back(std::make_unique<Sipp>(*graphs_.back()));
      if (!graphs_.back()->complete()) return false;
      distances_.push_back(std::make_unique<GoalDistances>(problem_.g(), *graphs_.back()));
    }
    if (deadline_.expired()) return false;
    GoalDistances& dist = distancesOf(a);
    alone_.push_back(dist(ag.start) / ag.speed);
    if (!(alone_[a] < kInf)) {
      infeasible = "agent " + std::to_string(a) + " cannot reach its target with " +
                   (shaped ? "shape " + ag.shape : "radius " + std::to_string(ag.radius));
      return true;
    }
    char speed[40];
    std::snprintf(speed, sizeof speed, " speed %.17g", ag.speed);
    auto [it, fresh] = classKeys.emplace(key + speed, static_cast<int>(classes_.size()));
    if (fresh) {
      classes_.emplace_back();
      classes_.back().graph = graphOf_[a];
      classes_.back().speed = ag.speed;
    }
    classOf_[a] = it->second;
  }
  return true;
}

bool SippPpSearch::overlapAt(int a, VertexId pa, int b, VertexId pb) const {
  const Point& x = problem_.g().position(pa);
  const Point& y = problem_.g().position(pb);
  const double dx = x.x - y.x, dy = x.y - y.y, dz = x.z - y.z;
  const double reach = geometry_->reach(a) + geometry_->reach(b);
  if (pa != pb && dx * dx + dy * dy + dz * dz >= (reach + 1e-6) * (reach + 1e-6)) return false;
  return !geometry_
              ->collisionInterval(a, DiscMotion::wait({x.x, x.y, x.z}, 0, 1, 0), b,
                                  DiscMotion::wait({y.x, y.y, y.z}, 0, 1, 0))
              .empty();
}

// Overlapping sources collide at t = 0, overlapping targets forever: a proof that no plan
// exists. Empty when there is none (or the time ran out: the caller checks).
std::string SippPpSearch::overlapsAtEnds() const {
  for (int a = 0; a < n_; ++a) {
    if (deadline_.expired()) return "";
    for (int b = a + 1; b < n_; ++b) {
      const Agent &A = problem_.agents[a], &B = problem_.agents[b];
      if (A.start == B.start || overlapAt(a, A.start, b, B.start))
        return "agents " + std::to_string(a) + " and " + std::to_string(b) +
               " overlap at their sources";
      if (A.goal == B.goal || overlapAt(a, A.goal, b, B.goal))
        return "agents " + std::to_string(a) + " and " + std::to_string(b) +
               " overlap at their targets";
    }
  }
  return "";
}

std::vector<int> SippPpSearch::initialOrder() {
  std::vector<int> order(n_);
  std::iota(order.begin(), order.end(), 0);
  const std::vector<double>& alone = alone_;
  switch (opt_.order) {
    case SippPpOrder::Given:
      break;
    case SippPpOrder::ShortestFirst:
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return alone[a] < alone[b]; });
      break;
    case SippPpOrder::LongestFirst:
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return alone[a] > alone[b]; });
      break;
    case SippPpOrder::Random: {
      std::mt19937_64 rng(opt_.seed);
      std::shuffle(order.begin(), order.end(), rng);
      break;
    }
  }
  return order;
}

std::vector<int> SippPpSearch::restartOrder(int failed, std::mt19937_64& rng) {
  failed_.erase(std::remove(failed_.begin(), failed_.end(), failed), failed_.end());
  failed_.insert(failed_.begin(), failed);
  std::vector<char> first(n_, 0);
  for (int a : failed_) first[a] = 1;
  std::vector<int> rest;
  for (int a = 0; a < n_; ++a)
    if (!first[a]) rest.push_back(a);
  std::shuffle(rest.begin(), rest.end(), rng);
  std::vector<int> order = failed_;
  order.insert(order.end(), rest.begin(), rest.end());
  return order;
}

ReservedIntervals& SippPpSearch::intervalsFor(int agent) {
  SpeedClass& c = classes_[classOf_[agent]];
  c.lastUse = ++uses_;
  if (!c.intervals) {
    // Within the budget: drop the least recently used caches first.
    size_t bytes = 0;
    for (const SpeedClass& x : classes_)
      if (x.intervals) bytes += x.intervals->bytes();
    while (bytes > kCacheBudgetBytes) {
      SpeedClass* lru = nullptr;
      for (SpeedClass& x : classes_)
        if (x.intervals && (!lru || x.lastUse < lru->lastUse)) lru = &x;
      if (!lru) break;
      bytes -= lru->intervals->bytes();
      lru->intervals.reset();
    }
    c.intervals = std::make_unique<ReservedIntervals>(*table_, problem_.g(), *graphs_[c.graph],
                                                      *geometry_, c.speed);
  }
  c.intervals->setAgent(agent);
  return *c.intervals;
}

void SippPpSearch::clearReservations(const std::vector<int>& next) {
  table_->clear();
  for (SpeedClass& c : classes_) {
    c.intervals.reset();  // they hold intervals of the previous reservations
    c.remaining = 0;
  }
  for (int a : next) ++classes_[classOf_[a]].remaining;
}

GoalDistances& SippPpSearch::distancesOf(int agent) {
  const Agent& ag = problem_.agents[agent];
  if (opt_.agentDistances) {
    if (agentDistances_.empty()) agentDistances_.resize(n_);
    const size_t perAgent = static_cast<size_t>(problem_.g().numVertices()) * 16;
    if (!agentDistances_[agent] && (distanceBytes_ + perAgent) <= kAgentDistanceBytes) {
      agentDistances_[agent] =
          std::make_unique<GoalDistances>(problem_.g(), *graphs_[graphOf_[agent]]);
      agentDistances_[agent]->reset(ag.goal, ag.start);
      distanceBytes_ += perAgent;
    }
    if (agentDistances_[agent]) return *agentDistances_[agent];
  }
  GoalDistances& dist = *distances_[graphOf_[agent]];
  dist.reset(ag.goal, ag.start);
  return dist;
}

std::vector<int> SippPpSearch::withdraw(int agent) {
  std::vector<int> ids = table_->withdraw(agent);
  for (SpeedClass& c : classes_)
    if (c.intervals) c.intervals->invalidate(*table_, ids);
  return ids;
}

void SippPpSearch::reinstate(int agent, const std::vector<int>& segments) {
  table_->reinstate(agent, segments);
  for (SpeedClass& c : classes_)
    if (c.intervals) c.intervals->invalidate(*table_, segments);
}

void SippPpSearch::holdCaches() {
  for (SpeedClass& c : classes_) c.remaining = std::numeric_limits<int>::max();
}

SippResult SippPpSearch::planAgent(int agent) {
  const Agent& ag = problem_.agents[agent];
  ReservedIntervals& intervals = intervalsFor(agent);
  GoalDistances& dist = distancesOf(agent);
  SippResult r =
      sipps_[graphOf_[agent]]->plan(ag.start, ag.goal, ag.speed, dist, intervals, deadline_);
  ++stats_.lowLevelSearches;
  stats_.lowLevelExpanded += r.expanded;
  stats_.expanded += r.expanded;
  SpeedClass& c = classes_[classOf_[agent]];
  if (r.status == SippResult::Status::Found && --c.remaining == 0)
    c.intervals.reset();  // no agent of this class is left
  return r;
}

SoftSippResult SippPpSearch::planAgentSoft(int agent) {
  const Agent& ag = problem_.agents[agent];
  const int graph = graphOf_[agent];
  if (softSipps_.empty()) softSipps_.resize(graphs_.size());
  if (!softSipps_[graph])
    softSipps_[graph] = std::make_unique<SoftSipp>(*table_, problem_.g(), *graphs_[graph], *geometry_);
  GoalDistances& dist = distancesOf(agent);
  SoftSippResult r = softSipps_[graph]->plan(agent, ag.start, ag.goal, ag.speed, dist, deadline_);
  ++stats_.lowLevelSearches;
  stats_.lowLevelExpanded += r.expanded;
  stats_.expanded += r.expanded;
  return r;
}

const TimedPath& SippPpSearch::alonePath(int agent) {
  if (alonePaths_.empty()) alonePaths_.assign(n_, {});
  if (alonePaths_[agent].empty()) {
    const Agent& ag = problem_.agents[agent];
    const SpeedClass& c = classes_[classOf_[agent]];
    ReservedIntervals free(*emptyTable_, problem_.g(), *graphs_[c.graph], *geometry_, c.speed);
    free.setAgent(agent);
    GoalDistances& dist = distancesOf(agent);
    SippResult r = sipps_[graphOf_[agent]]->plan(ag.start, ag.goal, ag.speed, dist, free, deadline_);
    ++stats_.lowLevelSearches;
    stats_.lowLevelExpanded += r.expanded;
    if (r.status == SippResult::Status::Found) alonePaths_[agent] = std::move(r.path);
  }
  return alonePaths_[agent];  // (empty only on timeout: the target is reachable)
}

SippPpSearch::Attempt SippPpSearch::plan(const std::vector<int>& order) {
  Attempt attempt;
  clearReservations(order);
  for (int agent : order) {
    if (deadline_.expired()) {
      attempt.timeout = true;
      return attempt;
    }
    SippResult r = planAgent(agent);
    if (r.status == SippResult::Status::Timeout) {
      attempt.timeout = true;
      return attempt;
    }
    if (r.status != SippResult::Status::Found) {
      attempt.failed = agent;
      return attempt;
    }
    table_->reserve(agent, r.path);
    paths_[agent] = std::move(r.path);
  }
  return attempt;
}

SippPpSearch::Prepared SippPpSearch::prepare(std::string& why) {
  if (!buildGeometry(why)) return Prepared::Error;
  if (!buildGraphs(why)) {
    why = "time limit reached";
    return Prepared::Timeout;
  }
  if (!why.empty()) return Prepared::Infeasible;
  why = overlapsAtEnds();
  if (deadline_.expired()) {
    why = "time limit reached";
    return Prepared::Timeout;
  }
  if (!why.empty()) return Prepared::Infeasible;
  std::vector<double> reach(n_);
  for (int a = 0; a < n_; ++a) reach[a] = geometry_->reach(a);
  emptyTable_ = std::make_unique<ReservationTable>(problem_.g(), reach);
  table_ = std::make_unique<ReservationTable>(problem_.g(), std::move(reach));
  paths_.assign(n_, {});
  return Prepared::Ready;
}

SippPpSearch::Orders SippPpSearch::searchOrders(std::string& why) {
  std::vector<int> order = initialOrder();
  std::mt19937_64 rng(opt_.seed);
  // A few agents have few orders: each is tried once, then the run ends.
  std::set<std::vector<int>> triedOrders;
  long long orders = 1;
  for (int k = 2; k <= n_ && n_ <= kEnumerableAgents; ++k) orders *= k;
  for (long long tried = 1;; ++tried) {
    paths_.assign(n_, {});
    const Attempt attempt = plan(order);
    ++stats_.generated;  // orders tried
    if (attempt.timeout) {
      why = tried == 1 ? "time limit reached"
                       : "time limit reached; " + std::to_string(tried - 1) +
                             " priority orders failed";
      return Orders::Timeout;
    }
    if (attempt.failed < 0) return Orders::Solved;
    lastFailed_ = attempt.failed;
    if (!opt_.restarts) {
      why = "sipp-pp: agent " + std::to_string(attempt.failed) +
            " found no path around the agents before it in this order (not a proof "
            "that no plan exists; --param restarts=on tries other orders)";
      return Orders::Failed;
    }
    if ((opt_.maxOrders > 0 && tried >= opt_.maxOrders) ||
        deadline_.elapsedSeconds() >= opt_.orderSeconds)
      return Orders::Bounded;
    if (n_ <= kEnumerableAgents) {
      triedOrders.insert(order);
      if (static_cast<long long>(triedOrders.size()) == orders) {
        why = "sipp-pp: every one of the " + std::to_string(orders) +
              " priority orders failed (prioritized planning cannot plan these "
              "agents; not a proof that no plan exists)";
        return Orders::Failed;
      }
    }
    order = restartOrder(attempt.failed, rng);
    // (the next order not tried yet: the permutations form one cycle)
    while (n_ <= kEnumerableAgents && triedOrders.count(order))
      std::next_permutation(order.begin(), order.end());
  }
}

SolveResult SippPpSearch::run() {
  SolveResult res;
  auto finish = [&](SolveStatus status, std::string message) {
    res.status = status;
    res.message = std::move(message);
    res.stats = stats_;
    return res;
  };
  std::string why;
  switch (prepare(why)) {
    case Prepared::Ready:
      break;
    case Prepared::Timeout:
      return finish(SolveStatus::Timeout, why);
    case Prepared::Infeasible:
      return finish(SolveStatus::Infeasible, why);
    case Prepared::Error:
      return finish(SolveStatus::Error, why);
  }
  switch (searchOrders(why)) {
    case Orders::Solved:
      break;
    case Orders::Timeout:
      return finish(SolveStatus::Timeout, why);
    case Orders::Failed:
    case Orders::Bounded:  // (sipp-pp sets no bound)
      return finish(SolveStatus::Error, why);
  }
  res.status = SolveStatus::Solved;
  res.plan.paths = std::move(paths_);
  std::vector<VertexId> goals;
  for (const Agent& a : problem_.agents) goals.push_back(a.goal);
  res.costs = timedCosts(res.plan, problem_.g(), goals);
  res.stats = stats_;
  return res;
}

}  // namespace mapf
