#pragma once
// Validation of continuous-time plans of large agents (agents with a shape, Agent::shape):
// the continuous validator (lib/validate/continuous_validator.hpp) checks the paths, the
// durations and the costs, and the collisions of agents that are plain discs or points; this
// pass replaces the collisions of every pair with a shaped agent by exact shape collisions
// (timed_pair.hpp), and on grids checks each shape, resting and swept along its moves,
// against the blocked cells.
//
// Conventions (those of both the continuous validator and timed_pair.hpp):
// - An agent without a shape is a disc of its radius (a sphere on 3D roadmaps), or a point
//   when the radius is 0. A point collides with a shape it enters; two unshaped agents are
//   checked by the continuous validator.
// - Touching is not a collision: a collision needs penetration depth > overlapTolerance.
//   A collision is one maximal interval of overlap of one pair of agents (overlaps of
//   consecutive segments that touch in time are merged); its kind is that at the moment of
//   entry: vertex-vertex (both waiting), edge-vertex (one moving), edge-edge (both moving).
//   tExit = +infinity when the overlap lasts forever (both resting at their targets under
//   stay-at-target); `mapf validate --json` prints it as null.
// - On grids a blocked cell is the closed unit square around its centre, cells outside the
//   map count as blocked; a shape overlapping one by more than overlapTolerance, while
//   resting at a waypoint or moving, is a path error.
// - A shape whose dimension differs from the graph's (a box [w, h] on a 3D roadmap), or a
//   shape text that does not parse, is an error of that agent, which is then left out of the
//   collision check.
// - Broad phase: each trajectory is cut into runs of consecutive segments with the bounding
//   box of the swept shape; two agents' runs, then segments, are compared only where their
//   time windows overlap and their boxes meet.
#include <mapf/model/plan.hpp>
#include <mapf/model/problem.hpp>
#include <mapf/geometry/shape.hpp>
#include <mapf/validate/continuous_validator.hpp>
#include <mapf/validate/report.hpp>

namespace mapf::geometry {

/// The shape of an agent on a graph of this dimension: its Agent::shape, else a disc (2D) or
/// sphere (3D) of its radius, else a point. Throws ShapeError for a bad shape text.
Shape agentShape(const Agent& agent, int dimension);

/// Checks every path and every pair of agents as validateTimedPlan does, with shapes.
ValidationReport validateShapedPlan(const Problem& problem, const Plan& plan,
                                    const ContinuousValidationOptions& options = {});

}  // namespace mapf::geometry
