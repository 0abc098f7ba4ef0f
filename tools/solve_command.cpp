// mapf solve: load a problem, run a solver under a time limit, print a summary or a JSON
// stats object, write the plan.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>

#include "agent_fit.hpp"
#include "cli.hpp"
#include "commands.hpp"
#include <mapf/api/confirm.hpp>
#include <mapf/api/validate.hpp>
#include <mapf/io/ccbs_xml.hpp>
#include <mapf/io/output_file.hpp>
#include <mapf/io/plan_io.hpp>
#include "json_out.hpp"
#include "problem_options.hpp"
#include "process_exit.hpp"
#include <mapf/solvers/builtin_solvers.hpp>
#include <mapf/roadmaps/obstacle_check.hpp>
#include <mapf/solvers/solver.hpp>
#include <mapf/util/input_error.hpp>

namespace mapf::cli {

namespace {

std::string solveHelp() {
  std::string h = R"(usage: mapf solve PROBLEM [--solver NAME] [--time-limit SEC] [--memory-limit MB] [--plan OUT] [--stats-json]

Solves a MAPF problem and writes its plan.

)" + problemOptionsHelp() +
                  R"(Solving:
  -s, --solver NAME        solver (default cbs; ccbs with --ccbs-map); see the list below
  -t, --time-limit SEC     wall-clock limit (default 60), preprocessing included; the
                           solver stops and reports status "timeout"
      --memory-limit MB    limit on the process's resident memory, in MB of 2^20
                           bytes (default unlimited); a solver that exceeds it stops
                           and reports status "out_of_memory"
      --param KEY=VALUE    a solver parameter (repeatable); see the list below
  -o, --plan OUT           write the plan to OUT: JSON (default), or the LaCAM /
                           mapf-visualizer text format when OUT ends in .txt or
                           with --plan-format lacam
      --plan-format F      json or lacam
      --ccbs-log OUT.xml   also write the plan as a Continuous-CBS log (continuous plans)
      --stats-json         print one JSON object on stdout: solved, status, soc,
                           makespan, fuel, runtime_s, expanded, generated, ...
                           (anytime solvers, sipp-lns: also initial_soc,
                           initial_runtime_s, iterations, repair_iterations;
                           ccbs w > 1 too when it keeps an incumbent)
      --progress           print the sum of costs on stderr as it falls, one line
                           "progress SECONDS SOC" per improvement of an anytime
                           solver (sipp-lns); other solvers print their final one
Status: solved, timeout, infeasible (the solver proved that no plan exists), error (the
solver refused the problem or failed; the message says why), out_of_memory (it exceeded
--memory-limit). Every solved plan is checked by the independent validator (as mapf
validate, with a scene's obstacles) before it is written; a plan it rejects is not written
and the status is error, with the validator's finding.
Exit status: 0 solved, 1 not solved (timeout, infeasible, solver error, out of memory),
2 bad input.

Solvers:
)";
  registerBuiltinSolvers();
  for (const std::string& name : solverNames()) {
    auto s = makeSolver(name);
    h += "  " + name + std::string(name.size() < 12 ? 12 - name.size() : 1, ' ') +
         s->description() + (s->optimal() ? " (optimal)" : "") + "\n";
    for (const ParamSpec& p : s->params())
      h += "      --param " + p.name + "=... (default " + p.defaultValue + "; " + p.accepts +
           "): " + p.description + "\n";
  }
  return h;
}

// Continuous-CBS's config switches become ccbs parameters (before --param, which wins); its
// focal_weight is ccbs's w. Its precision is not taken: mapf's CCBS computes interval ends
// exactly.
void applyCcbsConfig(Solver& solver, const Args& args) {
  if (!args.has("--ccbs-config")) return;
  const std::string file = *args.get("--ccbs-config");
  const CcbsConfig c = readCcbsConfig(file);
  char w[32];
  std::snprintf(w, sizeof w, "%.17g", c.focalWeight);
  // An optimal solver's plan is within any bound; a suboptimal one other than ccbs gives none.
  if (c.focalWeight != 1 && solver.name() != "ccbs" && !solver.optimal())
    throw InputError(file, 0, std::string("focal_weight ") + w + " asks for a sum of costs within " +
                                  w + " times the optimum, which " + solver.name() +
                                  " does not bound (use ccbs)");
  if (solver.name() != "ccbs") return;
  solver.setParam("cardinal", c.useCardinal ? "on" : "off");
  solver.setParam("disjoint_splitting", c.useDisjointSplitting ? "on" : "off");
  solver.setParam("heuristic", c.hlhType > 0 ? "on" : "off");
  solver.setParam("w", w);
}

void applyParams(Solver& solver, const Args& args) {
  for (const std::string& kv : args.all("--param")) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError("--param needs KEY=VALUE, got '" + kv + "'");
    try {
      solver.setParam(kv.substr(0, eq), kv.substr(eq + 1));
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
}

bool lacamFormat(const Args& args, const std::string& out) {
  const std::string f = args.getOr("--plan-format", "");
  if (f == "lacam") return true;
  if (f == "json") return false;
  if (!f.empty()) throw UsageError("--plan-format must be json or lacam");
  return out.size() > 4 && out.compare(out.size() - 4, 4, ".txt") == 0;
}

// The plan in the format --plan asks for.
std::string planText(const Args& args, const Problem& problem, const SolveResult& result,
                     const std::string& solverName) {
  if (lacamFormat(args, *args.get("--plan"))) {
    auto discrete = toDiscretePlan(result.plan);
    if (!discrete || !problem.onGrid())
      throw UsageError("the LaCAM text format holds discrete plans on grids only");
    return lacamPlanText(problem, *discrete, solverName, result.stats.runtimeSeconds * 1000);
  }
  return jsonPlanText(problem, result.plan);
}

// Every output is rendered before any is written, so that a bad second output never leaves
// the first one written (writeOutputFile replaces each file atomically).
void writeOutputs(const Args& args, const Problem& problem, const SolveResult& result,
                  const std::string& solverName) {
  std::vector<std::pair<std::string, std::string>> outputs;
  if (args.has("--plan")) outputs.emplace_back(*args.get("--plan"), planText(args, problem, result, solverName));
  if (args.has("--ccbs-log"))
    outputs.emplace_back(*args.get("--ccbs-log"),
                         ccbsLogText(problem, result.plan, result.stats.runtimeSeconds));
  for (const auto& [path, text] : outputs) writeOutputFile(path, text);
}

// Every solved plan is checked by the independent validator, with the scene's obstacles
// when there is a scene, before it is written or reported as solved.
void confirmPlan(const std::optional<roadmaps::Scene>& scene, const Problem& problem,
                 SolveResult& result) {
  if (result.status != SolveStatus::Solved) return;
  ValidationReport report = validate(problem, result.plan);
  if (scene) roadmaps::appendObstacleContacts(report, *scene, problem, result.plan);
  confirmWithValidator(result, report);
}

std::string statsJson(const Problem& problem, const std::string& solverName,
                      const SolveResult& r) {
  JsonObject o;
  const bool solved = r.status == SolveStatus::Solved;
  o.add("solved", solved).add("status", statusName(r.status)).add("solver", solverName);
  o.add("map", problem.mapName).add("scen", problem.scenName).add("agents", problem.numAgents());
  if (solved) {
    o.add("soc", r.costs.soc).add("makespan", r.costs.makespan).add("fuel", r.costs.fuel);
  } else {
    o.null("soc").null("makespan").null("fuel");
  }
  o.add("runtime_s", r.stats.runtimeSeconds).add("expanded", r.stats.expanded);
  o.add("generated", r.stats.generated).add("low_level_expanded", r.stats.lowLevelExpanded);
  o.add("low_level_searches", r.stats.lowLevelSearches);
  if (solved && std::isfinite(r.stats.lowerBound))
    o.add("lower_bound", r.stats.lowerBound);
  else
    o.null("lower_bound");
  if (r.stats.iterations >= 0) {  // an anytime solver
    if (r.stats.initialSoc >= 0)
      o.add("initial_soc", r.stats.initialSoc).add("initial_runtime_s", r.stats.initialRuntimeSeconds);
    else
      o.null("initial_soc").null("initial_runtime_s");
    o.add("iterations", r.stats.iterations).add("repair_iterations", r.stats.repairIterations);
  }
  o.add("validated", r.validated);
  if (!r.message.empty()) o.add("message", r.message);
  return o.str();
}

std::string summary(const Problem& problem, const std::string& solverName, const SolveResult& r) {
  char buf[512];
  if (r.status == SolveStatus::Solved)
    std::snprintf(buf, sizeof buf,
                  "%s: solved %d agents on %s: soc %.6g, makespan %.6g, fuel %.6g, "
                  "%.3f s, %lld nodes expanded",
                  solverName.c_str(), problem.numAgents(), problem.mapName.c_str(), r.costs.soc,
                  r.costs.makespan, r.costs.fuel, r.stats.runtimeSeconds, r.stats.expanded);
  else
    std::snprintf(buf, sizeof buf, "%s: %s after %.3f s (%d agents on %s)%s%s", solverName.c_str(),
                  statusName(r.status), r.stats.runtimeSeconds, problem.numAgents(),
                  problem.mapName.c_str(), r.message.empty() ? "" : ": ", r.message.c_str());
  return buf;
}

}  // namespace

int runSolve(int argc, char** argv, int first) {
  Args args;
  declareProblemOptions(args);
  args.option("--solver", "-s");
  args.option("--time-limit", "-t");
  args.option("--memory-limit");
  args.option("--param");
  args.option("--plan", "-o");
  args.option("--plan-format");
  args.option("--ccbs-log");
  args.flag("--stats-json");
  args.flag("--progress");
  args.flag("--help", "-h");
  args.parse(argc, argv, first);
  if (args.has("--help")) {
    std::cout << solveHelp();
    return 0;
  }
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
  // A scene's roadmap is built (its edges checked against the obstacles) for the scene's own
  // agent shapes: planning other shapes on it could pass through obstacles.
  if (args.has("--scene") && (args.has("--shape") || args.has("--radius")))
    throw UsageError("--shape and --radius do not apply to --scene: the scene gives each agent's "
                     "shape and its roadmap is built for them (change the scene, then rebuild the roadmap)");
  double timeLimit = args.doubleOr("--time-limit", 60);
  if (!args.has("--time-limit"))
    if (auto t = ccbsConfigTimeLimit(args)) timeLimit = *t;
  if (!(timeLimit > 0)) throw UsageError("--time-limit must be > 0 seconds");
  const double memoryLimit = args.doubleOr("--memory-limit", 0);
  if (args.has("--memory-limit") && !(memoryLimit > 0 && std::isfinite(memoryLimit)))
    throw UsageError("--memory-limit must be > 0 MB");
  registerBuiltinSolvers();
  // Continuous-CBS's files ask for continuous time: ccbs is their default solver.
  const std::string solverName = args.getOr("--solver", args.has("--ccbs-map") ? "ccbs" : "cbs");
  std::shared_ptr<Solver> solver = makeSolver(solverName);
  if (!solver) throw UsageError("unknown solver '" + solverName + "' (see mapf solve --help)");
  applyCcbsConfig(*solver, args);
  applyParams(*solver, args);
  if (args.has("--progress"))
    solver->setProgressCallback([](const SolveProgress& p) {
      std::fprintf(stderr, "progress %.3f %.17g\n", p.elapsedSeconds, p.soc);
    });
  // Bad outputs are refused before the solver runs.
  if (args.has("--plan")) {
    lacamFormat(args, *args.get("--plan"));
    checkOutputPath(*args.get("--plan"));
  }
  if (args.has("--ccbs-log")) checkOutputPath(*args.get("--ccbs-log"));

  std::optional<roadmaps::Scene> scene;  // read once: it may come through a pipe
  const Problem problem = loadProblem(args, SceneWithoutRoadmap::BuildOne, &scene);
  checkAgentsFitTheGrid(args, problem);
  const Deadline deadline = Deadline::in(timeLimit).withMemoryLimit(memoryLimit);
  SolveResult result = runSolver(*solver, problem, deadline);
  keepUntilExit(solver);  // its search is freed by the operating system, after the output
  confirmPlan(scene, problem, result);

  if (result.status == SolveStatus::Solved) writeOutputs(args, problem, result, solverName);
  if (args.has("--stats-json")) {
    std::cout << statsJson(problem, solverName, result) << std::endl;
  } else {
    std::cout << summary(problem, solverName, result) << std::endl;
    if (result.status == SolveStatus::Solved && args.has("--plan"))
      std::cout << "plan written to " << *args.get("--plan") << std::endl;
  }
  return result.status == SolveStatus::Solved ? 0 : 1;
}

}  // namespace mapf::cli
