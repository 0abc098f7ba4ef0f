// mapf validate: checks a plan with the independent validators (discrete or continuous).
#include <iostream>
#include <optional>

#include <mapf/api/validate.hpp>
#include <mapf/io/plan_io.hpp>
#include <mapf/roadmaps/obstacle_check.hpp>
#include <mapf/util/input_error.hpp>
#include <mapf/validate/report_format.hpp>

#include "cli.hpp"
#include "commands.hpp"
#include "problem_options.hpp"

namespace mapf::cli {

namespace {

// --scene without --roadmap: the plan's own positions and moves are the graph (io/plan_io.hpp
// readFreeSpacePlan), and `problem` (its agents on their starts and goals) moves onto it.
Plan readPlanInFreeSpace(const std::string& path, Problem& problem) {
  FreeSpacePlan read = readFreeSpacePlan(path, problem);
  if (read.vertexIdLine > 0)
    throw InputError(path, 0,
                     "the plan names vertices (\"v\" without x, y; first on line " +
                         std::to_string(read.vertexIdLine) +
                         ") but no --roadmap was given; give the roadmap it was made on (--roadmap R.graphml) "
                         "or write each position as x, y");
  problem.graph = std::make_shared<const Graph>(std::move(read.graph));
  return std::move(read.plan);
}

std::string validateHelp() {
  return R"(usage: mapf validate PROBLEM --plan FILE [--json] [--continuous]

Checks a plan with mapf's independent validator: every path starts at the agent's
source, ends at its target and only waits or moves along graph edges; every
forbidden conflict (discrete plans) or collision (continuous plans) is reported
with its kind, the agents and the time; sum of costs, makespan and fuel are computed.
With --scene, every agent's shape (the scene's, or --shape / --radius) is also checked
against the scene's obstacles and bounds along its whole path (exact, continuous):
"agent 2: touches obstacle 3 (box) at t in [4.1, 4.6]". Agents among themselves are
checked with their exact shapes.

)" + problemOptionsHelp(SceneWithoutRoadmap::Endpoints) +
         R"(Plan:
  -p, --plan FILE          the plan, recognised by content: mapf JSON, LaCAM /
                           mapf-visualizer text, or a Continuous-CBS log (XML, as
                           mapf solve --ccbs-log and Continuous-CBS write it; (i, j)
                           is a cell's row and column on grids, a node's x, y on
                           roadmaps)
      --continuous         check as a continuous-time plan of discs even if its times
                           are 0, 1, 2, ... (chosen automatically when some agent has a
                           radius > 0 or a shape, or the plan's times are not whole
                           time steps)
      --json               print {"valid", "conflicts", "collisions", "errors", "soc",
                           "makespan", "fuel"} as one JSON object. "conflicts" lists
                           every conflict: discrete ones as {"kind": "vertex"|...,
                           "agents": [...], "t": step}, continuous ones (collisions) as
                           {"kind": "vertex-vertex"|"edge-vertex"|"edge-edge",
                            "agents": [i, j], "t": [t_enter, t_exit]}, with t_exit
                           null when the overlap lasts forever (both resting);
                           "collisions" lists the continuous ones again
A scene without --roadmap: no roadmap is built. The plan's own positions (x, y, and z
in 3D; every waypoint needs them) are the vertices, and each agent moves in a straight
line between consecutive ones at its speed; each path must start and end at its agent's
start and goal (each coordinate to within 1e-9 x max(1, |coordinate|)). A plan that
names vertices by "v" alone is bad input.
Large agents (a "shape" in the instance file, or --shape): the collisions are those
of the exact shapes (touching is not a collision), and on grids each shape, resting
or swept along its moves, must not overlap a blocked cell.
Exit status: 0 valid, 1 invalid, 2 bad input.
)";
}

}  // namespace

int runValidate(int argc, char** argv, int first) {
  Args args;
  declareProblemOptions(args);
  args.option("--plan", "-p");
  args.flag("--json");
  args.flag("--continuous");
  args.flag("--help", "-h");
  args.parse(argc, argv, first);
  if (args.has("--help")) {
    std::cout << validateHelp();
    return 0;
  }
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
  if (!args.has("--plan")) throw UsageError("--plan FILE is required");
  std::optional<roadmaps::Scene> scene;
  Problem problem = loadProblem(args, SceneWithoutRoadmap::Endpoints, &scene);
  std::vector<std::string> offGraph;
  const bool freeSpace = args.has("--scene") && !args.has("--roadmap");
  const Plan plan = freeSpace ? readPlanInFreeSpace(*args.get("--plan"), problem)
                              : readPlan(*args.get("--plan"), problem, &offGraph);

  ValidateOptions options;
  // In free space no graph makes a time step one move: every move takes its length / speed.
  options.continuous = args.has("--continuous") || freeSpace;
  // A plan through cells or vertices the graph does not have cannot be carried out; the
  // validators need positions on the graph, so it is reported with those reasons alone.
  ValidationReport report;
  if (offGraph.empty()) {
    report = validate(problem, plan, options);
  } else {
    report.valid = false;
    report.errors = offGraph;
  }
  if (scene) roadmaps::appendObstacleContacts(report, *scene, problem, plan);
  if (args.has("--json"))
    std::cout << validationReportJson(report) << std::endl;
  else
    std::cout << validationReportText(report, problem);
  return report.valid ? 0 : 1;
}

}  // namespace mapf::cli
