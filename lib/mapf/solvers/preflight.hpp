#pragma once
// Checks every discrete solver makes before searching: well-formed agents, and the cases in
// which no plan can exist whatever the search (a target unreachable from its source; under
// forbidden vertex conflicts, two agents sharing a source, or sharing a target while staying
// at it; two agents that would have to pass each other in a corridor; a joint state space
// so small that exhausting it proves there is no plan).
#include <string>

#include <mapf/model/problem.hpp>
#include <mapf/search/distance_table.hpp>
#include <mapf/search/step_graph.hpp>
#include <mapf/util/deadline.hpp>

namespace mapf {

/// "(x, y)" on grids, "vertex v" on roadmaps.
std::string describeVertex(const Problem& problem, VertexId v);

/// An error message when some agent's source or target is not a vertex of the graph.
std::string malformedAgents(const Problem& problem);

/// Why a discrete solver cannot take these agents, or "": malformedAgents, or a speed other
/// than 1 (in the classical model every action takes one time step; speeds are a setting of
/// the continuous-time solvers, which plan each move to last its length / speed).
std::string discreteAgentsRefusal(const Problem& problem);

/// Why no plan exists, or "" when that is not evident without search (or the deadline
/// expired first). `graph` is the problem's step graph, `distances` its agents' tables.
std::string provablyInfeasible(const Problem& problem, const StepGraph& graph,
                               const DistanceTable& distances, const Deadline& deadline);

/// Under forbidden vertex and swapping conflicts and stay-at-target: two agents that would
/// have to pass each other in a corridor, or "". A corridor is a connected component of the
/// graph (its edges taken both ways) whose vertices form one simple path (a 1 x N grid, a
/// chain of roadmap vertices). Agents there never pass each other: passing would put both
/// on one vertex or swap them along one edge. So agents met in one order at their sources
/// and in the other at their targets have no plan.
std::string corridorPassing(const Problem& problem, const StepGraph& graph);

/// Joint state spaces (a vertex per agent, and whether it has finished) up to this size are
/// searched whole by tinyJointSpaceInfeasible.
constexpr long long kTinyJointSpace = 4096;

/// When the problem's joint state space is tiny (kTinyJointSpace), why no plan exists when
/// exhausting it (joint-astar) finds none; else "".
std::string tinyJointSpaceInfeasible(const Problem& problem, const Deadline& deadline);

}  // namespace mapf
