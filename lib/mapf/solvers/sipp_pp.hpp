#pragma once
// sipp-pp: prioritized planning in continuous time (Silver 2005; for large agents in
// continuous time, AA-SIPP(m), Yakovlev & Andreychuk 2017). The agents are planned one after
// the other in a priority order, each by the continuous SIPP of lib/continuous/sipp.hpp
// (CCBS's low level) against the exact reservations of the agents before it:
//
// - The earlier agents' timed paths, their final rest at the target included (it lasts
//   forever), are filed by the vertices and edges they could touch
//   (lib/continuous/reservation_table.hpp).
// - For the agent being planned, each vertex gets its unsafe intervals (times at which the
//   agent resting there would overlap an earlier one) and each edge its unsafe start times
//   (at which the move would), both exact for the pair's geometry: discs of any radius and
//   speed in closed form, point agents under the headway rule of model/point_agents.hpp,
//   shapes through the geometry module (lib/continuous/reserved_intervals.hpp). SIPP finds
//   the earliest arrival through the safe intervals; it ends at the target only in an
//   unbounded safe interval, so the agent's own rest never meets a later move of an earlier
//   agent, and later agents plan around it.
// - Orders (parameter order): given (agent 0 first), shortest-first and longest-first (by the
//   single-agent shortest time, ties by index), random (parameter seed). The default is
//   shortest-first: on den520d (bench/fleet.sh) its sum of costs is within a few percent of
//   the lower bound, where longest-first makes the short agents wait for the long ones to
//   pass their targets (over 20 % above it at 1,000 agents) and takes several times longer.
// - When an agent finds no path the order fails; with restarts (the default) the agents are
//   planned again in new random orders (from seed) until one succeeds or the time runs out
//   (status timeout), each with the agents that have failed so far in front, the most recent
//   first (an agent that cannot get past the earlier ones often can when planned before
//   them: on Continuous-CBS's sparse roadmap this solved 100 agents where plain random
//   restarts did not find a plan in 10 s); without, the run ends with status error. With at
//   most 7 agents each order is tried once, and when all have failed the run ends with
//   status error. None of these is a proof that no plan exists: status infeasible is
//   returned only for a target unreachable from its source for the agent's footprint, or
//   two agents that overlap at their sources or at their targets.
//
// Rules as ccbs: stay-at-target, every overlap forbidden (the default conflict set), sum of
// costs or makespan (neither is minimised: the plan is only the one the order gives).
// The search itself is in sipp_pp_search.hpp, in pieces that sipp-lns reuses.
#include <mapf/solvers/solver.hpp>

namespace mapf {

/// Registers "sipp-pp".
void registerSippPp();

}  // namespace mapf
