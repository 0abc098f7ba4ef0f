#pragma once
// MovingAI benchmark files: grid maps (.map) and scenarios (.scen).
#include <string>
#include <vector>

#include <mapf/model/grid_map.hpp>

namespace mapf {

/// Reads a MovingAI .map: "type octile", "height H", "width W", "map", then H rows of W
/// characters. '.', 'G', 'S' are passable; '@', 'O', 'T', 'W' and any other character blocked.
/// Throws InputError (file:line) on malformed files.
GridMap readMovingAiMap(const std::string& path);

/// One row of a .scen file; x = column, y = row, 0-based.
struct ScenarioTask {
  int bucket = 0;
  std::string mapName;
  int width = 0, height = 0;
  int startX = 0, startY = 0, goalX = 0, goalY = 0;
  double optimalLength = 0;
  int line = 0;  // line in the .scen file, for messages
};

/// Reads a "version 1" .scen file (tab- or space-separated). Throws InputError.
std::vector<ScenarioTask> readMovingAiScenario(const std::string& path);

}  // namespace mapf
