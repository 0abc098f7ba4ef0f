// io/movingai: a .map becomes a grid graph as loadGrid builds it (8 neighbours: diagonal
// moves check the cells beside them; 32 made a run ten times slower for the same reader
// code); a .scen becomes agents on a fixed 8 x 8 map with obstacles.
#include <mapf/io/grid_problem.hpp>
#include <mapf/io/movingai.hpp>

#include "../fuzz_support.hpp"
#include "../fuzz_targets.hpp"

namespace mapf::fuzz {

void movingAiMap(const std::string& data) {
  const std::string path = writeInput("input.map", data);
  readCleanly([&] { loadGrid(path, 8); });
}

void movingAiScen(const std::string& data) {
  static const Grid grid(readMovingAiMap(sourceFile("tests/data/bench/tiny-8-8.map")), 4);
  const std::string path = writeInput("input.scen", data);
  readCleanly([&] { agentsFromScenario(grid, readMovingAiScenario(path), path, -1); });
}

}  // namespace mapf::fuzz
