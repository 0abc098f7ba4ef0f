#pragma once
// Checks every discrete solver makes before searching: well-formed agents, and the cases in
// which no plan can exist whatever the search (a target unreachable from its source; under
// forbidden vertex conflicts, two agents sharing a source, or sharing a target while staying
// at it).
#include <string>

#include <mapf/model/problem.hpp>
#include <mapf/search/distance_table.hpp>

namespace mapf {

/// "(x, y)" on grids, "vertex v" on roadmaps.
std::string describeVertex(const Problem& problem, VertexId v);

/// An error message when some agent's source or target is not a vertex of the graph.
std::string malformedAgents(const Problem& problem);

/// Why a discrete solver cannot take these agents, or "": malformedAgents, or a speed other
/// than 1 (in the classical model every action takes one time step; speeds are a setting of
/// the continuous-time solvers, which plan each move to last its length / speed).
std::string discreteAgentsRefusal(const Problem& problem);

/// Why no plan exists, or "" when that is not evident without search.
std::string provablyInfeasible(const Problem& problem, const DistanceTable& distances);

}  // namespace mapf
