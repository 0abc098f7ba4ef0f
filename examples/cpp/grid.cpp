// Solves a MovingAI grid problem with mapf's core library alone and checks the plan with the
// independent validator.
//
//   grid [MAP SCEN [AGENTS [SOLVER]]]
//
// Defaults: the repository's data/maps/random-32-32-10.map, its random scenario 1, 20 agents,
// the solver "cbsh". Exit status: 0 solved and valid, 1 not, 2 bad input.
#include <iostream>
#include <string>

#include <mapf/mapf.hpp>

int main(int argc, char** argv) {
  const std::string map = argc > 2 ? argv[1] : MAPF_EXAMPLES_DATA "/maps/random-32-32-10.map";
  const std::string scen =
      argc > 2 ? argv[2] : MAPF_EXAMPLES_DATA "/scen/random-32-32-10-random-1.scen";
  const std::string solver = argc > 4 ? argv[4] : "cbsh";
  try {
    const int agents = argc > 3 ? std::stoi(argv[3]) : 20;
    // The first `agents` rows of the scenario on the map's 4-neighbour grid; the default
    // rules forbid vertex, edge and swapping conflicts and minimise the sum of costs.
    const mapf::Problem problem = mapf::loadGridProblem(map, scen, agents);

    const mapf::SolveResult result = mapf::solve(problem, solver, /*timeLimitSeconds=*/30);

    bool valid = false;
    double soc = 0, makespan = 0;
    if (result.status == mapf::SolveStatus::Solved) {
      // The independent validator: paths, edges, forbidden conflicts, and the plan's costs.
      const mapf::ValidationReport report = mapf::validate(problem, result.plan);
      if (!report.valid) std::cerr << mapf::validationReportText(report, problem);
      valid = report.valid;
      soc = report.soc;
      makespan = report.makespan;
    } else {
      std::cerr << result.message << "\n";  // why not: timeout, refused rules, ...
    }
    std::cout << "status " << mapf::statusName(result.status) << " agents " << problem.numAgents()
              << " soc " << soc << " makespan " << makespan << " valid " << (valid ? "yes" : "no")
              << "\n";
    return result.status == mapf::SolveStatus::Solved && valid ? 0 : 1;
  } catch (const mapf::InputError& e) {  // "FILE:LINE: what is wrong"
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {  // an unknown solver, AGENTS not a number
    std::cerr << e.what() << "\n";
    return 2;
  }
}
