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
  int bucket = 0;            ///< the row's bucket (first column)
  std::string mapName;       ///< the map file named in the row
  int width = 0;             ///< the map's width named in the row
  int height = 0;            ///< the map's height named in the row
  int startX = 0;            ///< start column
  int startY = 0;            ///< start row
  int goalX = 0;             ///< goal column
  int goalY = 0;             ///< goal row
  double optimalLength = 0;  ///< the single-agent optimal path length given in the file
  int line = 0;              ///< line in the .scen file, for messages
};

/// Reads a "version 1" .scen file (tab- or space-separated). Throws InputError, also for a
/// file without agents.
std::vector<ScenarioTask> readMovingAiScenario(const std::string& path);

}  // namespace mapf
