#include <mapf/model/problem.hpp>

#include <algorithm>

namespace mapf {

Problem makeGridProblem(std::shared_ptr<const Grid> grid, std::vector<Agent> agents, Rules rules) {
  Problem p;
  p.graph = std::shared_ptr<const Graph>(grid, &grid->graph());  // aliasing: shares ownership
  p.grid = std::move(grid);
  p.agents = std::move(agents);
  p.rules = rules;
  p.mapName = p.grid->map().name();
  return p;
}

Problem makeGraphProblem(std::shared_ptr<const Graph> graph, std::vector<Agent> agents,
                         Rules rules) {
  Problem p;
  p.graph = std::move(graph);
  p.agents = std::move(agents);
  p.rules = rules;
  return p;
}

bool anyLargeAgent(const Problem& problem) {
  return std::any_of(problem.agents.begin(), problem.agents.end(),
                     [](const Agent& a) { return a.radius > 0 || !a.shape.empty(); });
}

bool anyShapedAgent(const Problem& problem) {
  return std::any_of(problem.agents.begin(), problem.agents.end(),
                     [](const Agent& a) { return !a.shape.empty(); });
}

}  // namespace mapf
