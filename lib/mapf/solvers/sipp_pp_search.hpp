#pragma once
// The search of sipp-pp (sipp_pp.hpp: prioritized planning in continuous time against the
// exact reservations of the earlier agents), in pieces that sipp-lns (sipp_lns.hpp) reuses:
// the preparation (geometry, usable subgraphs, single-agent shortest times, the proofs of
// infeasibility), the priority orders with restarts, and the planning of one agent against
// whatever the reservation table holds.
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <mapf/continuous/agent_graph.hpp>
#include <mapf/continuous/goal_distances.hpp>
#include <mapf/continuous/pair_geometry.hpp>
#include <mapf/continuous/reservation_table.hpp>
#include <mapf/continuous/reserved_intervals.hpp>
#include <mapf/continuous/sipp.hpp>
#include <mapf/continuous/soft_sipp.hpp>
#include <mapf/solvers/solver.hpp>

namespace mapf {

enum class SippPpOrder { Given, ShortestFirst, LongestFirst, Random };

struct SippPpOptions {
  SippPpOrder order = SippPpOrder::ShortestFirst;
  bool restarts = true;
  unsigned long long seed = 0;
  /// sipp-lns: at most this many orders are tried (0: no bound) ...
  long long maxOrders = 0;
  /// ... and no new order is started once this many seconds of the deadline have passed.
  double orderSeconds = kInf;
  /// sipp-lns, which plans the same agents again and again: each agent keeps its own
  /// distances to its goal (within a memory budget), instead of one table per footprint
  /// recomputed for every agent.
  bool agentDistances = false;
};

/// Why `solver` (sipp-pp, sipp-lns) cannot plan the problem's rules or agents ("" when it can).
std::string sippPpRefusal(const Problem& problem, const std::string& solver);

class SippPpSearch {
 public:
  SippPpSearch(const Problem& p, const SippPpOptions& o, const Deadline& d);

  /// sipp-pp's whole run.
  SolveResult run();

  // ---- The pieces (sipp-lns). ----
  enum class Prepared { Ready, Timeout, Infeasible, Error };
  /// Geometry, usable subgraphs, single-agent shortest times, overlapping sources or targets;
  /// `why` says why not Ready.
  Prepared prepare(std::string& why);
  /// How the priority orders ended.
  enum class Orders { Solved, Timeout, Failed, Bounded };
  /// Tries the initial order, then restarts (as sipp-pp) until one order succeeds (its paths
  /// in paths()), the time runs out, sipp-pp would give up (Failed, `why` says why) or the
  /// bound of the options on orders is reached (Bounded: the last order's paths are in
  /// paths() up to its failed agent, which failedAgent() names).
  Orders searchOrders(std::string& why);
  int failedAgent() const { return lastFailed_; }
  /// Orders tried so far.
  long long ordersTried() const { return stats_.generated; }

  /// Forgets every reservation; the agents in `next` are the ones that will be planned
  /// before the next forgetting (their interval caches are dropped once all are planned).
  void clearReservations(const std::vector<int>& next);
  /// Reserves `path` for `agent` (later agents plan around it).
  void reserve(int agent, const TimedPath& path) { table_->reserve(agent, path); }
  /// Takes the agent's reservations out (the interval caches forget what they touched) and
  /// returns them, for reinstate.
  std::vector<int> withdraw(int agent);
  /// Puts back what withdraw took out (the agent's current reservations must be out).
  void reinstate(int agent, const std::vector<int>& segments);
  /// Keeps the interval caches whatever is planned (withdraw and reinstate keep them exact)
  /// until the next clearReservations.
  void holdCaches();
  /// From now on each agent keeps its own distances to its goal (SippPpOptions::
  /// agentDistances), for a search that plans the same agents again and again.
  void keepAgentDistances() { opt_.agentDistances = true; }
  /// Plans `agent` by SIPP against the current reservations (not reserving it).
  SippResult planAgent(int agent);
  /// Plans `agent` by soft SIPP (soft_sipp.hpp) against the current reservations: the
  /// fewest collisions with them, then the earliest arrival (not reserving it).
  SoftSippResult planAgentSoft(int agent);
  /// The agent's shortest path ignoring every other agent (computed once).
  const TimedPath& alonePath(int agent);
  /// The first priority order (the options' order; shortest-first by default).
  std::vector<int> initialOrder();
  /// The agent's single-agent shortest time.
  double alone(int agent) const { return alone_[agent]; }
  const ReservationTable& table() const { return *table_; }
  const PairGeometry& geometry() const { return *geometry_; }
  std::vector<TimedPath>& paths() { return paths_; }
  SolveStats& stats() { return stats_; }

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
  // The next order after one failed at `failed`: a random one, with the agents that failed so
  // far first (the most recent first).
  std::vector<int> restartOrder(int failed, std::mt19937_64& rng);
  Attempt plan(const std::vector<int>& order);
  ReservedIntervals& intervalsFor(int agent);
  // The agent's distances to its goal, ready for its search.
  GoalDistances& distancesOf(int agent);

  const Problem& problem_;
  SippPpOptions opt_;
  const Deadline& deadline_;
  int n_;
  std::unique_ptr<PairGeometry> geometry_;
  std::vector<std::unique_ptr<AgentGraph>> graphs_;  // one per distinct footprint
  std::vector<std::unique_ptr<Sipp>> sipps_;
  std::vector<std::unique_ptr<SoftSipp>> softSipps_;  // one per footprint, made on first use
  std::vector<std::unique_ptr<GoalDistances>> distances_;  // one per footprint, reset per agent
  std::vector<std::unique_ptr<GoalDistances>> agentDistances_;  // (options.agentDistances)
  size_t distanceBytes_ = 0;
  std::vector<int> graphOf_;
  std::vector<double> alone_;  // each agent's single-agent shortest time
  std::vector<SpeedClass> classes_;
  std::vector<int> classOf_;
  unsigned long long uses_ = 0;
  std::unique_ptr<ReservationTable> table_;
  std::unique_ptr<ReservationTable> emptyTable_;  // for alonePath
  std::vector<TimedPath> alonePaths_;
  std::vector<TimedPath> paths_;
  std::vector<int> failed_;  // the agents whose orders failed, the most recent first
  int lastFailed_ = -1;
  SolveStats stats_;
};

}  // namespace mapf
