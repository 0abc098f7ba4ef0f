// io/ccbs_xml: Continuous-CBS's grid maps (made into a grid graph with 8 neighbours, as
// the movingai_map target does), task files (agents on a 4 x 3 grid with
// obstacles and on the example roadmap, all of them and the first two), config files, and
// logs of the example grid and roadmap problems.
#include <mapf/io/ccbs_xml.hpp>
#include <mapf/io/graphml.hpp>
#include <mapf/io/task_problem.hpp>

#include "../fuzz_support.hpp"
#include "../fuzz_targets.hpp"

namespace mapf::fuzz {

namespace {
const std::string kExamples = "data/benchmarks/ccbs/Examples/";
}

void ccbsMap(const std::string& data) {
  const std::string path = writeInput("input.xml", data);
  readCleanly([&] { isCcbsGridMap(path); });
  readCleanly([&] { Grid(readCcbsMap(path), 8); });
}

void ccbsTask(const std::string& data) {
  static const Grid grid(readCcbsMap(sourceFile("tests/data/ccbs/small_map.xml")), 8);
  static const Graph roadmap = readGraphMl(sourceFile(kExamples + "roadmap.xml"), EdgeWeights::Euclidean);
  const std::string path = writeInput("input.xml", data);
  readCleanly([&] { readCcbsTasks(path); });
  for (int numAgents : {-1, 2}) {
    readCleanly([&] { readCcbsAgents(path, grid, numAgents); });
    readCleanly([&] { readCcbsAgents(path, roadmap, numAgents); });
  }
}

void ccbsConfig(const std::string& data) {
  const std::string path = writeInput("input.xml", data);
  readCleanly([&] { readCcbsConfig(path); });
}

void ccbsLog(const std::string& data) {
  static const Problem onGrid =
      loadCcbsProblem(sourceFile(kExamples + "grid_map.xml"), sourceFile(kExamples + "grid_task.xml"));
  static const Problem onRoadmap =
      loadCcbsProblem(sourceFile(kExamples + "roadmap.xml"), sourceFile(kExamples + "roadmap_task.xml"));
  const std::string path = writeInput("input.xml", data);
  readCleanly([&] { readCcbsLog(path, onGrid); });
  readCleanly([&] { readCcbsLog(path, onRoadmap); });
}

}  // namespace mapf::fuzz
