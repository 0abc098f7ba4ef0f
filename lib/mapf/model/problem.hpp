#pragma once
// A MAPF problem: a graph, agents each with a source and a target, and the rules.
// On grids the graph belongs to a Grid (cells <-> vertices); on roadmaps it stands alone.
#include <memory>
#include <string>
#include <vector>

#include <mapf/model/graph.hpp>
#include <mapf/model/grid.hpp>
#include <mapf/model/rules.hpp>

namespace mapf {

/// An agent: its source and target vertices and, for large agents, its size.
struct Agent {
  VertexId start = kNoVertex;  ///< the paper's source s_i
  VertexId goal = kNoVertex;   ///< the paper's target t_i
  double radius = 0;           ///< 0: a point agent
  double speed = 1;            ///< distance per unit time (continuous solvers)
  /// Large agents: the shape in the compact form of geometry/shape.hpp (parseShapeSpec /
  /// Shape::describe), e.g. "box:0.8x0.5@0.3"; empty means a disc of `radius` (a point when
  /// 0). When set, `radius` is the shape's bounding radius, so radius-only code is conservative.
  std::string shape;
};

/// A MAPF problem: the graph, the agents (agent i is index i everywhere) and the rules.
struct Problem {
  std::shared_ptr<const Grid> grid;    ///< set on grid maps, null on roadmaps
  std::shared_ptr<const Graph> graph;  ///< always set (the grid's graph on grids)
  std::vector<Agent> agents;           ///< each with a source and a target
  Rules rules;                         ///< forbidden conflicts, behaviour at target, objective
  std::string mapName;   ///< for tables and messages: map file name (or roadmap)
  std::string scenName;  ///< scenario / task file name, if any

  int numAgents() const { return static_cast<int>(agents.size()); }  ///< agents.size()
  const Graph& g() const { return *graph; }                          ///< *graph
  bool onGrid() const { return grid != nullptr; }                    ///< grid is set
};

/// A problem on a grid, sharing the grid (cheap to copy for many agent counts).
Problem makeGridProblem(std::shared_ptr<const Grid> grid, std::vector<Agent> agents,
                        Rules rules = {});
/// Whether some agent is a large agent: it has a shape or a radius > 0.
bool anyLargeAgent(const Problem& problem);
/// Whether some agent has a shape (Agent::shape); then only the geometry module's validator
/// and solvers know its exact extent.
bool anyShapedAgent(const Problem& problem);

/// A problem on a roadmap.
Problem makeGraphProblem(std::shared_ptr<const Graph> graph, std::vector<Agent> agents,
                         Rules rules = {});

}  // namespace mapf
