#pragma once
// Validation of continuous-time plans (the paper's "MAPF on weighted graphs" / "MAPF in
// Euclidean space"): agents are discs of their own radius moving at their own speed.
//
// A plan is per agent a list of waypoints (t, v). Between consecutive waypoints the agent
// moves at constant velocity along the straight segment between the two vertices, or waits
// when the vertex is the same. Under stay-at-target (the default) an agent stays at its last
// waypoint forever; under disappear-at-target it is gone after its last waypoint.
//
// This validator is written independently of the continuous solvers (it shares no conflict
// code with lib/continuous or lib/solvers), so that the two can check each other.
//
// Conventions:
// - Two discs collide when the distance of their centres is LESS than the sum of their radii
//   by more than `overlapTolerance`: discs that touch exactly do not collide. The reported
//   interval is then the exact one in which the distance is less than the sum of radii.
// - Two point agents (both radius 0) follow the headway rule of model/point_agents.hpp: they
//   collide when they are at the same position (within overlapTolerance) at two times less
//   than kPointHeadway - headwayTolerance apart (point_headway.hpp); exactly kPointHeadway
//   apart is valid. Such a collision is reported with t = [the two times] at the shared point
//   where they come closest in time (an instant when they coincide), merged over the
//   collisions of one pair whose times meet; its kind is that of the two segments there.
// - A collision is one maximal time interval of overlap of one pair of agents; intervals of
//   consecutive segments that touch are merged. Its kind is the kind at the moment of entry:
//   "vertex-vertex" (both waiting), "edge-vertex" (one moving, one waiting), "edge-edge" (both
//   moving). An overlap that lasts forever (both resting at their targets) has tExit = +inf.
// - A move u -> v must be an edge of the graph and last weight / speed, to within
//   `durationTolerance` relative (absolute for durations below 1).
// - On grids, an agent of radius r > 0 must never overlap a blocked cell (the closed square
//   [x-0.5, x+0.5] x [y-0.5, y+0.5]) by more than `overlapTolerance`, while waiting or moving;
//   cells outside the map count as blocked (the map's border is a wall). Point agents are
//   checked through the graph's edges only (the grid graph already forbids cutting corners).
// - A path too broken to simulate (empty, an unknown vertex, times not finite or decreasing,
//   not starting at t = 0, a bad radius or speed) is reported as an error and left out of the
//   collision check. Other path errors (wrong source or target, a move that is not an edge or
//   has the wrong duration) do not stop the collision check: the motion is taken as written.
// - Broad phase: each trajectory is cut into runs of consecutive segments with a bounding
//   box; two agents' runs, then segments, are compared only where their time windows overlap
//   and their boxes meet (two points: their segments up to kPointHeadway apart in time).
#include <mapf/model/plan.hpp>
#include <mapf/model/problem.hpp>
#include <mapf/validate/disc_collision.hpp>
#include <mapf/validate/report.hpp>

namespace mapf {

struct ContinuousValidationOptions {
  double durationTolerance = 1e-6;  // relative tolerance on a move's duration
  double overlapTolerance = 1e-9;   // depth of overlap (distance units) that is ignored
  double headwayTolerance = 1e-9;   // point agents: shortfall of the headway (time) ignored
};

/// Checks every path and every pair of agents; fills errors, collisions and costs
/// (soc = sum of the agents' final arrival times at their targets, makespan = the latest,
/// fuel = distance travelled). valid = no errors and no collisions.
ValidationReport validateTimedPlan(const Problem& problem, const Plan& plan);
ValidationReport validateTimedPlan(const Problem& problem, const Plan& plan,
                                   const ContinuousValidationOptions& options);

}  // namespace mapf
