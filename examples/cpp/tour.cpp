// The API tour of docs/library.md as one program: each part of the tour is a function here,
// between the lines "// [name]" and "// [/name]"; the document shows exactly that code
// (tests/install/check_doc_code.sh compares them).
//
//   tour [DATA_DIR [OUT_DIR]]
//
// Defaults: the repository's data/ and the current directory (for plan.json and plan.txt).
// Exit status: 0 when every problem is solved and every plan valid, 1 if not, 2 bad input.
#include <iostream>
#include <string>
#include <vector>

#include <mapf/geometry/register.hpp>
#include <mapf/io/shape_spec.hpp>
#include <mapf/mapf.hpp>

namespace {

// [solvers]
void listSolvers() {
  for (const mapf::SolverInfo& solver : mapf::solvers()) {
    std::cout << solver.name << (solver.optimal ? " (optimal): " : ": ") << solver.description
              << "\n";
    for (const mapf::ParamSpec& param : solver.params)
      std::cout << "    " << param.name << "=" << param.defaultValue << "  " << param.description
                << "\n";
  }
}
// [/solvers]

// [load]
// Every loader throws mapf::InputError ("FILE:LINE: what is wrong") on bad input.
std::vector<mapf::Problem> loadProblems(const std::string& data) {
  std::vector<mapf::Problem> problems;
  // A MovingAI map and scenario: the first 10 rows, on the 4-neighbour grid.
  problems.push_back(mapf::loadGridProblem(data + "/maps/random-32-32-10.map",
                                           data + "/scen/random-32-32-10-random-1.scen", 10));
  // The same with 8 neighbours (16 and 32 too) and other rules.
  mapf::Rules rules;
  rules.objective = mapf::Objective::Makespan;
  problems.push_back(mapf::loadGridProblem(data + "/maps/random-32-32-10.map",
                                           data + "/scen/random-32-32-10-random-1.scen", 10,
                                           /*neighborhood=*/8, rules));
  // mapf's JSON instance: a map or a roadmap, agents (radii, shapes), rules.
  problems.push_back(mapf::readInstance(data + "/example.json"));
  // A GraphML roadmap (OMPL's, Continuous-CBS's) and a Continuous-CBS task file
  // (start_id / goal_id): point agents, edges weighing their Euclidean length.
  problems.push_back(mapf::loadRoadmapProblem(data + "/roadmaps/lattice.graphml",
                                              data + "/roadmaps/lattice_tasks.xml"));
  // Continuous-CBS's files as Continuous-CBS reads them (a grid map.xml or a GraphML
  // roadmap): agents are discs of the config's agent_size.
  const mapf::CcbsConfig config;  // or mapf::readCcbsConfig("config.xml")
  problems.push_back(mapf::loadCcbsProblem(data + "/roadmaps/lattice.graphml",
                                           data + "/roadmaps/lattice_tasks.xml",
                                           /*numAgents=*/-1, config));
  return problems;
}
// [/load]

// [rules]
void forbidFollowing(mapf::Problem& problem) {
  // Closed under the paper's dominance: forbidding following forbids cycles and swaps too.
  problem.rules.forbidden = mapf::ConflictSet::parse("vertex,edge,following");
  problem.rules.atTarget = mapf::AtTarget::Stay;  // or Disappear
  problem.rules.objective = mapf::Objective::SumOfCosts;  // or Makespan, SumOfFuel
}
// [/rules]

// [solve]
// Unknown solvers or parameters and a time limit <= 0 throw std::invalid_argument.
bool solveByName(const mapf::Problem& problem, const std::string& solver,
                 const mapf::SolverParams& params, mapf::Plan& plan) {
  const mapf::SolveResult result = mapf::solve(problem, solver, /*timeLimitSeconds=*/10, params);
  switch (result.status) {
    case mapf::SolveStatus::Solved:
      std::cout << solver << " on " << problem.mapName << ": soc " << result.costs.soc
                << ", makespan " << result.costs.makespan << ", " << result.stats.expanded
                << " nodes in " << result.stats.runtimeSeconds << " s\n";
      plan = result.plan;
      return true;
    case mapf::SolveStatus::Timeout:     // the time limit ran out
    case mapf::SolveStatus::Infeasible:  // the solver proved that no plan exists
    case mapf::SolveStatus::Error:       // it refused the problem (a rule, an agent kind)
    case mapf::SolveStatus::OutOfMemory: // the memory limit ran out (mapf::solve's last argument)
      std::cout << solver << " on " << problem.mapName << ": "
                << mapf::statusName(result.status) << ": " << result.message << "\n";
      return false;
  }
  return false;
}
// [/solve]

// [validate]
bool valid(const mapf::Problem& problem, const mapf::Plan& plan) {
  const mapf::ValidationReport report = mapf::validate(problem, plan);
  for (const mapf::ConflictReport& c : report.conflicts)  // discrete plans
    std::cout << mapf::conflictKindName(c.kind) << " conflict of agents " << c.agents[0]
              << " and " << c.agents[1] << " at t = " << c.t << "\n";
  for (const mapf::CollisionReport& c : report.collisions)  // continuous plans
    std::cout << c.kind << " collision of agents " << c.agents[0] << " and " << c.agents[1]
              << " in [" << c.tEnter << ", " << c.tExit << "]\n";
  for (const std::string& error : report.errors) std::cout << error << "\n";
  return report.valid;  // also report.soc, report.makespan, report.fuel
}
// [/validate]

// [plans]
bool writeAndReadBack(const mapf::Problem& problem, const mapf::Plan& plan,
                      const std::string& out) {
  mapf::writeJsonPlan(out + "/plan.json", problem, plan);
  // A discrete plan on a grid also in the LaCAM text format (mapf-visualizer).
  if (const auto discrete = mapf::toDiscretePlan(plan); discrete && problem.onGrid())
    mapf::writeLacamPlan(out + "/plan.txt", problem, *discrete, "cbsh", /*compTimeMs=*/0);
  // readPlan reads either format.
  return valid(problem, mapf::readPlan(out + "/plan.json", problem)) &&
         (!problem.onGrid() || valid(problem, mapf::readPlan(out + "/plan.txt", problem)));
}
// [/plans]

// [shapes]
bool solveShapedAgents(const std::string& data) {
  // Once per program: CCBS and mapf::validate handle shapes with the geometry module.
  mapf::geometry::registerShapedAgents();
  mapf::Problem problem = mapf::loadGridProblem(data + "/maps/empty-8-8.map",
                                                data + "/scen/empty-8-8-random-1.scen", 4);
  const mapf::ShapeSpec box = mapf::parseShapeSpecText("box:0.6x0.4@0.3");  // yaw 0.3 rad
  for (mapf::Agent& agent : problem.agents) {
    agent.shape = box.text;
    agent.radius = box.boundingRadius;  // radius-only code stays conservative
  }
  mapf::Plan plan;
  return solveByName(problem, "ccbs", {}, plan) && valid(problem, plan);
}
// [/shapes]

}  // namespace

int main(int argc, char** argv) {
  const std::string data = argc > 1 ? argv[1] : MAPF_EXAMPLES_DATA;
  const std::string out = argc > 2 ? argv[2] : ".";
  try {
    listSolvers();
    std::vector<mapf::Problem> problems = loadProblems(data);
    const mapf::Problem& grid = problems[0];
    mapf::Plan plan;
    bool ok = solveByName(grid, "cbsh", {{"rectangle", "off"}}, plan) && valid(grid, plan) &&
              writeAndReadBack(grid, plan, out);
    ok = solveByName(problems[1], "cbs", {}, plan) && valid(problems[1], plan) && ok;
    ok = solveByName(problems[2], "pp", {}, plan) && valid(problems[2], plan) && ok;
    ok = solveByName(problems[3], "cbs", {}, plan) && valid(problems[3], plan) && ok;
    ok = solveByName(problems[4], "ccbs", {}, plan) && valid(problems[4], plan) &&
         writeAndReadBack(problems[4], plan, out) && ok;
    forbidFollowing(problems[0]);
    ok = solveByName(problems[0], "cbs", {}, plan) && valid(problems[0], plan) && ok;
    ok = solveShapedAgents(data) && ok;
    std::cout << (ok ? "tour: every plan is valid\n" : "tour: FAILED\n");
    return ok ? 0 : 1;
  } catch (const mapf::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
