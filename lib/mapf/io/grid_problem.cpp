#include <mapf/io/grid_problem.hpp>

#include <mapf/io/text_util.hpp>
#include <mapf/util/input_error.hpp>

namespace mapf {

std::shared_ptr<const Grid> loadGrid(const std::string& mapPath, int neighborhood) {
  return std::make_shared<const Grid>(readMovingAiMap(mapPath), neighborhood);
}

namespace {
std::string cellText(int x, int y) {
  return "(" + std::to_string(x) + ", " + std::to_string(y) + ")";
}
}  // namespace

std::vector<Agent> agentsFromScenario(const Grid& grid, const std::vector<ScenarioTask>& tasks,
                                      const std::string& scenPath, int numAgents) {
  if (numAgents < 0) numAgents = static_cast<int>(tasks.size());
  if (numAgents > static_cast<int>(tasks.size()))
    throw InputError(scenPath, 0, "asked for " + std::to_string(numAgents) +
                                      " agents but the scenario has " +
                                      std::to_string(tasks.size()));
  std::vector<Agent> agents;
  for (int i = 0; i < numAgents; ++i) {
    const ScenarioTask& t = tasks[i];
    // A scenario names its map's size: a mismatch means the wrong map (or scenario) was given.
    if (t.width != grid.map().width() || t.height != grid.map().height())
      throw InputError(scenPath, t.line, "the scenario is for a " + std::to_string(t.width) + " x " +
                                             std::to_string(t.height) + " map (" + t.mapName +
                                             "), but the map is " + std::to_string(grid.map().width()) +
                                             " x " + std::to_string(grid.map().height()));
    Agent a;
    a.start = grid.vertexAt(t.startX, t.startY);
    a.goal = grid.vertexAt(t.goalX, t.goalY);
    if (a.start == kNoVertex)
      throw InputError(scenPath, t.line, "start " + cellText(t.startX, t.startY) +
                                             " is outside the map or blocked");
    if (a.goal == kNoVertex)
      throw InputError(scenPath, t.line, "goal " + cellText(t.goalX, t.goalY) +
                                             " is outside the map or blocked");
    agents.push_back(a);
  }
  return agents;
}

Problem loadGridProblem(const std::string& mapPath, const std::string& scenPath, int numAgents,
                        int neighborhood, Rules rules) {
  auto grid = loadGrid(mapPath, neighborhood);
  auto tasks = readMovingAiScenario(scenPath);
  Problem p = makeGridProblem(grid, agentsFromScenario(*grid, tasks, scenPath, numAgents), rules);
  p.scenName = fileBaseName(scenPath);
  return p;
}

}  // namespace mapf
