#pragma once
// Plan files.
// (a) mapf's JSON plan: {"agents": [{"id": 0, "path": [{"t": 0, "x": 3, "y": 5}, ...]}, ...]}
//     x = column, y = row on grids; on roadmaps "v" (vertex id) and/or x, y (z in 3D).
//     Discrete plans have one entry per time step; continuous plans carry real t.
// (b) the LaCAM / mapf-visualizer text format: optional key=value header lines, a
//     "solution=" line, then "t:(x,y),(x,y),...," per time step (x = column).
// (c) a Continuous-CBS log (XML, io/ccbs_xml.hpp: the one `mapf solve --ccbs-log` writes,
//     or Continuous-CBS's own): each agent's <section>s, positions as (i, j) = (row, column)
//     on grids and a node's (x, y) on roadmaps.
// readPlan() recognises the format by content: '{' JSON, '<' XML, else text.
//
// Reading rules:
// - JSON: every agent of the problem appears exactly once, by "id", in any order. A path is
//   a non-empty list of waypoints {"t", "x", "y"[, "z"], "v"}: t starts at 0 and never
//   decreases (equal times are kept for the validator to judge, e.g. a zero-length edge);
//   a position is "v", or x, y (z on 3D roadmaps), or both, which must then agree. On grids
//   x, y is a passable cell; on roadmaps it must be a vertex's coordinates (give "v" where
//   vertices coincide). Unknown keys in agents and waypoints are errors; other top-level
//   keys are annotations and are ignored.
// - Text: header lines need '='; "agents=" must match the problem and "solved=0" is an
//   error. Files that start directly with "0:(x,y),..." (pypibt) are read too. Each step
//   line has exactly one position per agent; step numbers count 0, 1, 2, ... On roadmaps
//   positions are vertex coordinates. Under disappear-at-target (the problem's rules), a
//   path's trailing run at its target is padding: the agent is gone after the run's first
//   step.
#include <string>
#include <vector>

#include <mapf/model/plan.hpp>
#include <mapf/model/problem.hpp>

namespace mapf {

/// Reads a plan for `problem` (positions are resolved to its vertices). Throws InputError
/// (file:line) on malformed files or positions that are not vertices of the graph.
Plan readPlan(const std::string& path, const Problem& problem);

/// The same, except that positions which are well written but not on the graph (a blocked or
/// outside cell, a point where no roadmap vertex is, a vertex id the graph does not have) are
/// not errors: each is appended to `offGraph` as "FILE:LINE: agent i, step k: why" and its
/// waypoint gets kNoVertex. Such a plan cannot be carried out: `mapf validate` reports it
/// invalid (exit 1) with these reasons, where a malformed file is bad input (exit 2).
Plan readPlan(const std::string& path, const Problem& problem, std::vector<std::string>* offGraph);

/// A plan read in free space (a scene without a roadmap): its positions are the vertices of
/// a graph of its own, and its moves are the edges (io/free_space_vertices.hpp).
struct FreeSpacePlan {
  Graph graph;  ///< the problem's vertices, then every other position of the plan; its moves
  Plan plan;    ///< the plan on `graph`
  /// The line of the first waypoint that names a vertex by its id alone ("v" without x, y),
  /// which needs the roadmap the id is of; 0 when every waypoint has coordinates.
  int vertexIdLine = 0;
};

/// Reads a plan in any of the formats above without resolving its positions to a roadmap:
/// problem.g() holds only the agents' starts and goals (roadmaps::endpointGraph), and every
/// other position of the plan becomes a vertex. Vertex ids written next to coordinates are
/// ignored. Throws InputError (file:line) on malformed files.
FreeSpacePlan readFreeSpacePlan(const std::string& path, const Problem& problem);

/// Writes mapf's JSON plan, one agent per line: "t", "x", "y" on grids; "t", "x", "y"[, "z"],
/// "v" on roadmaps; integral times as integers, others at round-trip precision.
/// Throws std::invalid_argument when the plan does not fit the problem.
void writeJsonPlan(const std::string& path, const Problem& problem, const Plan& plan);
/// The text writeJsonPlan() writes.
std::string jsonPlanText(const Problem& problem, const Plan& plan);

/// Writes the LaCAM text format (grids and discrete plans only); header keys are
/// agents=, map_file=, solver=, solved=, soc=, makespan=, comp_time= (ms). Paths that end
/// early are padded with their last vertex (stay at target). Throws std::invalid_argument
/// on roadmaps or when the plan does not fit the problem.
void writeLacamPlan(const std::string& path, const Problem& problem, const DiscretePlan& plan,
                    const std::string& solverName, double compTimeMs);
std::string lacamPlanText(const Problem& problem, const DiscretePlan& plan,
                          const std::string& solverName, double compTimeMs);

}  // namespace mapf
