// io/plan_io: a plan read for each of several problems (grids under both at-target rules,
// 2D and 3D roadmaps, shaped agents), with and without the list of off-graph positions that
// `mapf validate` passes. plan_json takes the inputs that readPlan reads as JSON, plan_text
// the others (LaCAM and pypibt text), so each corpus keeps to one format.
#include <mapf/io/instance.hpp>
#include <mapf/io/plan_io.hpp>

#include "../fuzz_support.hpp"
#include "../fuzz_targets.hpp"

namespace mapf::fuzz {

namespace {

const std::vector<Problem>& problems() {
  static const std::vector<Problem> all = [] {
    std::vector<Problem> ps;
    for (const char* f : {"tests/data/io/instance_grid.json", "tests/data/shapes/grid_pair.json",
                          "tests/data/points/t_grid.json", "data/example.json",
                          "tests/data/io/instance_roadmap.json", "tests/data/shapes/boxes2d.json",
                          "tests/data/shapes/sphere3d.json"})
      ps.push_back(readInstance(sourceFile(f)));
    return ps;
  }();
  return all;
}

/// Whether readPlan reads the text as JSON (its first character after a byte order mark
/// and blanks is '{').
bool readAsJson(const std::string& text) {
  const size_t from = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  const size_t first = text.find_first_not_of(" \t\r\n", from);
  return first != std::string::npos && text[first] == '{';
}

void readForEveryProblem(const std::string& data) {
  const std::string path = writeInput("input.plan", data);
  for (const Problem& p : problems()) {
    readCleanly([&] { readPlan(path, p); });
    readCleanly([&] {
      std::vector<std::string> offGraph;
      readPlan(path, p, &offGraph);
      for (const std::string& why : offGraph)
        if (why.rfind(path + ":", 0) != 0 || why.find_first_of("\r\n") != std::string::npos)
          throw ContractBreach("off-graph reason is not one \"FILE:LINE: why\" line: " + why);
    });
  }
}

}  // namespace

void planJson(const std::string& data) {
  if (readAsJson(data)) readForEveryProblem(data);
}

void planText(const std::string& data) {
  if (!readAsJson(data)) readForEveryProblem(data);
}

}  // namespace mapf::fuzz
