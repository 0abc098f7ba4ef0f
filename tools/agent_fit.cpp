#include "agent_fit.hpp"

#include <fstream>
#include <stdexcept>
#include <string>

#include <mapf/search/footprint_geometry.hpp>
#include <mapf/solvers/preflight.hpp>
#include <mapf/util/input_error.hpp>

namespace mapf::cli {
namespace {

/// The file that lists the agents, as the user named it.
std::string agentsFile(const Args& args) {
  for (const char* o : {"--scen", "--ccbs-task", "--instance"})
    if (auto f = args.get(o)) return *f;
  return "";
}

/// The 1-based line of agent `index` in its file, or 0 when the format has no line per agent:
/// a MovingAI scenario's rows follow its "version" line; a Continuous-CBS task file has one
/// <agent .../> element per agent.
int agentLine(const Args& args, int index) {
  const bool scen = args.has("--scen");
  if (!scen && !args.has("--ccbs-task")) return 0;
  std::ifstream in(agentsFile(args));
  std::string line;
  int lineNo = 0, seen = -1;
  while (std::getline(in, line)) {
    ++lineNo;
    const bool row = scen ? line.find_first_not_of(" \t\r") != std::string::npos &&
                                line.rfind("version", 0) != 0
                          : line.find("<agent") != std::string::npos;
    if (row && ++seen == index) return lineNo;
  }
  return 0;
}

}  // namespace

void checkAgentsFitTheGrid(const Args& args, const Problem& problem) {
  if (!problem.onGrid() || !anyLargeAgent(problem)) return;
  std::unique_ptr<FootprintGeometry> geometry;
  try {
    geometry = makeFootprintGeometry(problem);
  } catch (const std::invalid_argument&) {
    return;  // shapes without the geometry module: the solvers refuse them with a message
  }
  const GridMap& map = problem.grid->map();
  for (int i = 0; i < problem.numAgents(); ++i) {
    const Agent& a = problem.agents[i];
    const int f = geometry->footprintOf(i);
    for (auto [v, what] : {std::pair{a.start, "source"}, std::pair{a.goal, "target"}}) {
      const Cell c = problem.grid->cellOf(v);
      if (geometry->clear(f, map, c, c)) continue;
      throw InputError(agentsFile(args), agentLine(args, i),
                       "agent " + std::to_string(i) + " (" + geometry->describe(f) +
                           "): its " + what + " " + describeVertex(problem, v) +
                           " is not free for its footprint: it overlaps a blocked cell or "
                           "leaves the map");
    }
  }
}

}  // namespace mapf::cli
