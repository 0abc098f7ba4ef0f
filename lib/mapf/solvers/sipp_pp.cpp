#include <mapf/solvers/sipp_pp.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <mapf/continuous/agent_graph.hpp>
#include <mapf/continuous/goal_distances.hpp>
#include <mapf/continuous/pair_geometry.hpp>
#include <mapf/continuous/reservation_table.hpp>
#include <mapf/continuous/reserved_intervals.hpp>
#include <mapf/continuous/sipp.hpp>
#include <mapf/model/point_agents.hpp>

namespace mapf {

namespace {

enum class Order { Given, ShortestFirst, LongestFirst, Random };

struct SippPpOptions {
  Order order = Order::ShortestFirst;
  bool restarts = true;
  unsigned long long seed = 0;
};

// The caches of unsafe intervals of one footprint and speed are kept across agents while
// they hold less than this; beyond it the least recently used one is dropped (and rebuilt
// when its footprint and speed come again).
constexpr size_t kCacheBudgetBytes = size_t{512} << 20;
// Up to this many agents (7! = 5040 orders) restarts try each order once and then stop (status
// error) rather than repeat orders until the time limit.
constexpr int kEnumerableAgents = 7;

class SippPpSearch {
 public:
  SippPpSearch(const Problem& p, const SippPpOptions& o, const Deadline& d)
      : problem_(p), opt_(o), deadline_(d), n_(p.numAgents()) {}

  SolveResult run();

 private:
  // What one order gives: solved, timed out, or the agent that found no path.
  struct Attempt {
    bool timeout = false;
    int failed = -1;
  };
  // One footprint and speed: its interval caches, kept across agents.
  struct SpeedClass {
    int graph = -1;
    double speed = 1;
    int remaining = 0;  // agents of the class not yet planned in this order
    unsigned long long lastUse = 0;
    std::unique_ptr<ReservedIntervals> intervals;
  };

  bool buildGeometry(std::string& error);
  // Usable subgraphs (one per footprint), the classes of footprint and speed, and each
  // agent's single-agent shortest time; false on timeout, with `infeasible` set when some
  // target is unreachable.
  bool buildGraphs(std::string& infeasible);
  std::string overlapsAtEnds() const;
  bool overlapAt(int a, VertexId pa, int b, VertexId pb) const;
  std::vector<int> initialOrder();
  // The next order after one failed at `failed`: a random one, with the agents that failed so
  // far first (the most recent first).
  std::vector<int> restartOrder(int failed, std::mt19937_64& rng);
  Attempt plan(const std::vector<int>& order);
  ReservedIntervals& intervalsFor(int agent);

  const Problem& problem_;
  SippPpOptions opt_;
  const Deadline& deadline_;
  int n_;
  std::unique_ptr<PairGeometry> geometry_;
  std::vector<std::unique_ptr<AgentGraph>> graphs_;  // one per distinct footprint
  std::vector<std::unique_ptr<Sipp>> sipps_;
  std::vector<std::unique_ptr<GoalDistances>> distances_;  // one per footprint, reset per agent
  std::vector<int> graphOf_;
  std::vector<double> alone_;  // each agent's single-agent shortest time
  std::vector<SpeedClass> classes_;
  std::vector<int> classOf_;
  unsigned long long uses_ = 0;
  std::unique_ptr<ReservationTable> table_;
  std::vector<TimedPath> paths_;
  std::vector<int> failed_;  // the agents whose orders failed, the most recent first
  SolveStats stats_;
};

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
    GoalDistances& dist = *distances_[graphOf_[a]];
    dist.reset(ag.goal, ag.start);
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
    case Order::Given:
      break;
    case Order::ShortestFirst:
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return alone[a] < alone[b]; });
      break;
    case Order::LongestFirst:
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return alone[a] > alone[b]; });
      break;
    case Order::Random: {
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

SippPpSearch::Attempt SippPpSearch::plan(const std::vector<int>& order) {
  Attempt attempt;
  table_->clear();
  for (SpeedClass& c : classes_) {
    c.intervals.reset();  // they hold intervals of the previous order's reservations
    c.remaining = 0;
  }
  for (int a = 0; a < n_; ++a) ++classes_[classOf_[a]].remaining;
  for (int agent : order) {
    if (deadline_.expired()) {
      attempt.timeout = true;
      return attempt;
    }
    const Agent& ag = problem_.agents[agent];
    ReservedIntervals& intervals = intervalsFor(agent);
    GoalDistances& dist = *distances_[graphOf_[agent]];
    dist.reset(ag.goal, ag.start);
    SippResult r = sipps_[graphOf_[agent]]->plan(ag.start, ag.goal, ag.speed, dist, intervals,
                                                 deadline_);
    ++stats_.lowLevelSearches;
    stats_.lowLevelExpanded += r.expanded;
    stats_.expanded += r.expanded;
    if (r.status == SippResult::Status::Timeout) {
      attempt.timeout = true;
      return attempt;
    }
    if (r.status != SippResult::Status::Found) {
      attempt.failed = agent;
      return attempt;
    }
    SpeedClass& c = classes_[classOf_[agent]];
    if (--c.remaining == 0) c.intervals.reset();  // no agent of this class is left
    table_->reserve(agent, r.path);
    paths_[agent] = std::move(r.path);
  }
  return attempt;
}

SolveResult SippPpSearch::run() {
  SolveResult res;
  auto finish = [&](SolveStatus status, std::string message) {
    res.status = status;
    res.message = std::move(message);
    res.stats = stats_;
    return res;
  };
  auto timeout = [&](const std::string& why) { return finish(SolveStatus::Timeout, why); };
  std::string why;
  if (!buildGeometry(why)) return finish(SolveStatus::Error, why);
  if (!buildGraphs(why)) return timeout("time limit reached");
  if (!why.empty()) return finish(SolveStatus::Infeasible, why);
  why = overlapsAtEnds();
  if (deadline_.expired()) return timeout("time limit reached");
  if (!why.empty()) return finish(SolveStatus::Infeasible, why);

  std::vector<double> reach(n_);
  for (int a = 0; a < n_; ++a) reach[a] = geometry_->reach(a);
  table_ = std::make_unique<ReservationTable>(problem_.g(), std::move(reach));
  paths_.assign(n_, {});
  std::vector<int> order = initialOrder();
  std::mt19937_64 rng(opt_.seed);
  // A few agents have few orders: each is tried once, then the run ends.
  std::set<std::vector<int>> triedOrders;
  long long orders = 1;
  for (int k = 2; k <= n_ && n_ <= kEnumerableAgents; ++k) orders *= k;
  for (long long tried = 1;; ++tried) {
    const Attempt attempt = plan(order);
    ++stats_.generated;  // orders tried
    if (attempt.timeout) {
      return timeout(tried == 1 ? "time limit reached"
                                : "time limit reached; " + std::to_string(tried - 1) +
                                      " priority orders failed");
    }
    if (attempt.failed < 0) break;
    if (!opt_.restarts)
      return finish(SolveStatus::Error,
                    "sipp-pp: agent " + std::to_string(attempt.failed) +
                        " found no path around the agents before it in this order (not a proof "
                        "that no plan exists; --param restarts=on tries other orders)");
    if (n_ <= kEnumerableAgents) {
      triedOrders.insert(order);
      if (static_cast<long long>(triedOrders.size()) == orders)
        return finish(SolveStatus::Error,
                      "sipp-pp: every one of the " + std::to_string(orders) +
                          " priority orders failed (prioritized planning cannot plan these "
                          "agents; not a proof that no plan exists)");
    }
    order = restartOrder(attempt.failed, rng);
    // (the next order not tried yet: the permutations form one cycle)
    while (n_ <= kEnumerableAgents && triedOrders.count(order))
      std::next_permutation(order.begin(), order.end());
  }
  res.status = SolveStatus::Solved;
  res.plan.paths = std::move(paths_);
  std::vector<VertexId> goals;
  for (const Agent& a : problem_.agents) goals.push_back(a.goal);
  res.costs = timedCosts(res.plan, problem_.g(), goals);
  res.stats = stats_;
  return res;
}

Order orderOf(const std::string& v) {
  if (v == "given") return Order::Given;
  if (v == "longest-first") return Order::LongestFirst;
  if (v == "random") return Order::Random;
  return Order::ShortestFirst;
}

class SippPpSolver : public Solver {
 public:
  SippPpSolver() {
    declareParam("order", "shortest-first",
                 ParamDomain::oneOf({"given", "shortest-first", "longest-first", "random"}),
                 "priority order: given (agent 0 first), shortest-first or longest-first (by "
                 "single-agent shortest time), random (from seed)");
    declareParam("seed", "0", ParamDomain::integer(0, 9007199254740992.0),  // 2^53: exact
                 "seed of the random order and of the restarts' orders");
    declareParam("restarts", "on", ParamDomain::onOff(),
                 "when an order fails, plan again in new random orders (the agents that failed "
                 "first) until the time limit");
  }
  std::string name() const override { return "sipp-pp"; }
  std::string description() const override {
    return "prioritized planning in continuous time: each agent by SIPP around the exact "
           "reservations of the earlier ones (discs of any radius and speed, point agents, "
           "shapes with the geometry module); fast, suboptimal, incomplete";
  }
  bool optimal() const override { return false; }

  SolveResult solve(const Problem& problem, const Deadline& deadline) override {
    SippPpOptions o;  // (the values were checked when they were set)
    o.order = orderOf(param("order"));
    o.restarts = boolParam("restarts");
    o.seed = static_cast<unsigned long long>(doubleParam("seed"));
    if (std::string why = refusal(problem); !why.empty()) return mapf::refusal(why);
    const auto t0 = std::chrono::steady_clock::now();
    SolveResult res = keep(std::make_unique<SippPpSearch>(problem, o, deadline)).run();
    res.stats.runtimeSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
  }

 private:
  // Why the problem's rules or agents cannot be planned ("" when they can).
  static std::string refusal(const Problem& problem) {
    if (problem.rules.atTarget != AtTarget::Stay)
      return "sipp-pp supports stay-at-target only, not disappear-at-target";
    if (!(problem.rules.forbidden == ConflictSet::standard()))
      return "sipp-pp forbids every overlap of the agents in continuous time (the default "
             "vertex,edge,swapping); it cannot plan with forbidden conflicts " +
             (problem.rules.forbidden.kinds().empty() ? std::string("none")
                                                      : problem.rules.forbidden.toString());
    if (problem.rules.objective != Objective::SumOfCosts &&
        problem.rules.objective != Objective::Makespan)
      return std::string("sipp-pp plans for soc or makespan, not ") +
             objectiveName(problem.rules.objective);
    if (!problem.graph) return "sipp-pp: the problem has no graph";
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
};

}  // namespace

void registerSippPp() {
  registerSolver("sipp-pp", [] { return std::make_unique<SippPpSolver>(); });
}

}  // namespace mapf
