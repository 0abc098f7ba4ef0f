// mapf validate: checks a plan with the independent validators (discrete or continuous).
#include <iostream>

#include <mapf/api/validate.hpp>
#include <mapf/io/plan_io.hpp>
#include <mapf/roadmaps/obstacle_check.hpp>
#include <mapf/validate/report_format.hpp>

#include "cli.hpp"
#include "commands.hpp"
#include "problem_options.hpp"

namespace mapf::cli {

namespace {

std::string validateHelp() {
  return R"(usage: mapf validate PROBLEM --plan FILE [--json] [--continuous]

Checks a plan with mapf's independent validator: every path starts at the agent's
source, ends at its target and only waits or moves along graph edges; every
forbidden conflict (discrete plans) or collision (continuous plans) is reported
with its kind, the agents and the time; sum of costs, makespan and fuel are computed.
With --scene, every agent's own shape is also checked against the scene's obstacles and
bounds along its whole path (exact, continuous): "agent 2: touches obstacle 3 (box) at
t in [4.1, 4.6]". Agents among themselves are checked with their exact shapes.

)" + problemOptionsHelp() +
         R"(Plan:
  -p, --plan FILE          mapf JSON plan or LaCAM / mapf-visualizer text (recognised
                           by content)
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
  const Problem problem = loadProblem(args);
  std::vector<std::string> offGraph;
  const Plan plan = readPlan(*args.get("--plan"), problem, &offGraph);

  ValidateOptions options;
  options.continuous = args.has("--continuous");
  // A plan through cells or vertices the graph does not have cannot be carried out; the
  // validators need positions on the graph, so it is reported with those reasons alone.
  ValidationReport report;
  if (offGraph.empty()) {
    report = validate(problem, plan, options);
  } else {
    report.valid = false;
    report.errors = offGraph;
  }
  if (const auto scene = sceneOption(args)) roadmaps::appendObstacleContacts(report, *scene, problem, plan);
  if (args.has("--json"))
    std::cout << validationReportJson(report) << std::endl;
  else
    std::cout << validationReportText(report, problem);
  return report.valid ? 0 : 1;
}

}  // namespace mapf::cli
