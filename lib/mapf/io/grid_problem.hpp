#pragma once
// Building a Problem from a MovingAI map and scenario: the first N rows of the .scen.
#include <memory>
#include <string>
#include <vector>

#include <mapf/io/movingai.hpp>
#include <mapf/model/problem.hpp>

namespace mapf {

/// Loads a .map and builds its 2^k-neighbour grid.
std::shared_ptr<const Grid> loadGrid(const std::string& mapPath, int neighborhood = 4);

/// Agents from the first `numAgents` tasks of a scenario on `grid` (all when numAgents < 0).
/// Throws InputError naming the .scen line when a start or goal is outside the map or
/// blocked, when a row's map size differs from the grid's (the wrong map for the scenario),
/// or when the scenario has fewer rows than asked for.
std::vector<Agent> agentsFromScenario(const Grid& grid, const std::vector<ScenarioTask>& tasks,
                                      const std::string& scenPath, int numAgents);

/// Both at once: map + scen + first N agents.
Problem loadGridProblem(const std::string& mapPath, const std::string& scenPath, int numAgents,
                        int neighborhood = 4, Rules rules = {});

}  // namespace mapf
