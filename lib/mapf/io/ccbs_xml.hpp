#pragma once
// The XML files of Continuous-CBS (PathPlanning/Continuous-CBS; Andreychuk et al.):
// - grid map:  <root><map><width>W</width><height>H</height><grid><row>0 1 0 ...</row>...
//              (1 = obstacle; rows are also written without spaces, e.g. "0010");
//   roadmaps are GraphML files (read them with io/graphml.hpp);
// - task:      <root><agent start_i= start_j= goal_i= goal_j=/>...  on grids (i = row,
//              j = column), <agent start_id= goal_id=/> on roadmaps (and on grids, where
//              id = i * width + j); a log file (task + <log>) is also a task file;
// - config:    <root><algorithm><use_cardinal/>... (see CcbsConfig);
// - log:       the task's agents followed by <log><summary time= flowtime= makespan=/> and
//              per agent <agent number=><path duration=><section number= start_i= start_j=
//              goal_i= goal_j= duration=/>...; on roadmaps start_i/start_j are the node's x, y.
// Every reader throws InputError(file, line, ...) on malformed input.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <mapf/model/grid.hpp>
#include <mapf/model/grid_map.hpp>
#include <mapf/model/plan.hpp>
#include <mapf/model/problem.hpp>

namespace mapf {

/// Continuous-CBS's default agent radius (its CN_AGENT_SIZE).
inline double ccbsDefaultAgentSize() { return std::sqrt(2.0) / 4.0; }

/// Reads a grid map XML into a GridMap (cell (x = j, y = i)).
GridMap readCcbsMap(const std::string& path);

/// True when the file's root element is `<root>` (a grid map), false for anything else
/// (e.g. `<graphml>`, a roadmap). Throws InputError when the file is not well-formed XML.
bool isCcbsGridMap(const std::string& path);

/// One `<agent>` of a task file, as written: grid cells (i, j) and/or vertex ids.
struct CcbsTask {
  bool hasCells = false;  ///< start_i, start_j, goal_i, goal_j are given
  bool hasIds = false;    ///< start_id, goal_id are given
  int startI = 0;         ///< start row
  int startJ = 0;         ///< start column
  int goalI = 0;          ///< goal row
  int goalJ = 0;          ///< goal column
  int startId = -1;       ///< start vertex (GraphML node order; i * width + j on grids)
  int goalId = -1;        ///< goal vertex
  int line = 0;           ///< line of the element, for messages
};
/// The agents of a task file in document order; throws InputError, also when it has none.
std::vector<CcbsTask> readCcbsTasks(const std::string& path);

/// Agents of a task file on a grid: the first `numAgents` (all when < 0), with the given
/// radius and speed 1. Throws InputError naming the line of a start or goal that is outside
/// the map or blocked, or when the file has fewer agents than asked for.
std::vector<Agent> readCcbsAgents(const std::string& path, const Grid& grid, int numAgents = -1,
                                  double radius = ccbsDefaultAgentSize());
/// The same on a roadmap (start_id / goal_id are vertex ids, in the GraphML's node order).
std::vector<Agent> readCcbsAgents(const std::string& path, const Graph& graph, int numAgents = -1,
                                  double radius = ccbsDefaultAgentSize());

/// Continuous-CBS's `<algorithm>` settings. Missing elements keep these defaults (those of
/// Continuous-CBS's const.h); a value that does not parse is an InputError.
struct CcbsConfig {
  bool useCardinal = false;           ///< use_cardinal: prefer cardinal conflicts
  bool useDisjointSplitting = false;  ///< use_disjoint_splitting
  int hlhType = 0;        ///< 0: none, 1: LP (simplex), 2: greedy disjoint conflicts
  int connectedness = 2;  ///< k of the 2^k neighbourhood: 2, 3, 4 or 5
  double focalWeight = 1.0;  ///< focal_weight (1: optimal)
  /// The agents' radius; any value >= 0 (upstream accepts only up to 0.5).
  double agentSize = ccbsDefaultAgentSize();
  double timelimit = 30;    ///< seconds; <= 0 in the file: unlimited (+inf)
  double precision = 1e-6;  ///< Continuous-CBS's time precision

  int neighborhood() const { return 1 << connectedness; }  ///< 4, 8, 16 or 32
};
/// Reads a config file; throws InputError.
CcbsConfig readCcbsConfig(const std::string& path);

/// Grid problem from Continuous-CBS files: map + task (first numAgents) with the config's
/// connectedness and agent size.
Problem loadCcbsGridProblem(const std::string& mapPath, const std::string& taskPath,
                            int numAgents = -1, const CcbsConfig& config = {});

/// Continuous-CBS's log of a solved plan. Each agent's path ends at its final arrival at the
/// target (later waits are dropped); consecutive waits are one section. time = runtime in
/// seconds; flowtime = sum of the path durations; makespan = the largest.
/// Like Continuous-CBS, the log starts with a copy of the task file when `taskPath` is given
/// (an old `<log>` in it is replaced); otherwise the agents are written from the problem.
std::string ccbsLogText(const Problem& problem, const Plan& plan, double runtimeSeconds,
                        const std::string& taskPath = "");
/// Writes ccbsLogText() to `path`.
void writeCcbsLog(const std::string& path, const Problem& problem, const Plan& plan,
                  double runtimeSeconds, const std::string& taskPath = "");

/// What a Continuous-CBS log says: its summary and, per agent, the path as a Plan of the
/// problem (sections' positions resolved to vertices: cells on grids, the vertex at those
/// coordinates on roadmaps).
struct CcbsLog {
  double time = 0;      ///< the summary's runtime in seconds
  double flowtime = 0;  ///< the summary's sum of path durations
  double makespan = 0;  ///< the summary's largest path duration
  std::vector<double> durations;  ///< per agent, the path's duration attribute
  Plan plan;                      ///< the paths on the problem's vertices
};
/// Reads a log of `problem`; throws InputError on a malformed file. Path i starts at its
/// first section's start (the validator judges whether that is the agent's source); each
/// section must start where the previous one ends. A section's position that is not a
/// vertex (a blocked or outside cell, a point where no roadmap node is) is an InputError, or,
/// when `offGraph` is given, is appended to it as "FILE:LINE: agent i, section k: why" and
/// gets kNoVertex (an invalid plan, as readPlan's offGraph).
CcbsLog readCcbsLog(const std::string& path, const Problem& problem,
                    std::vector<std::string>* offGraph = nullptr);
/// The vertex at a log's coordinates (i, j), or kNoVertex.
using CcbsPositionLookup = std::function<VertexId(double i, double j)>;
/// The same with positions resolved by `lookup` (e.g. in free space, where every position is
/// a vertex).
CcbsLog readCcbsLog(const std::string& path, const Problem& problem, const CcbsPositionLookup& lookup,
                    std::vector<std::string>* offGraph);

}  // namespace mapf
