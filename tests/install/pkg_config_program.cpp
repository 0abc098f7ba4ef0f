// Built by test_install.sh with nothing but `pkg-config --cflags --libs mapf-core`: solves a
// grid problem with the installed core library and validates the plan.
// Usage: pkg_config_program MAP SCEN AGENTS; prints "solved N valid" and exits 0 when it is.
#include <iostream>
#include <string>

#include <mapf/mapf.hpp>

int main(int argc, char** argv) {
  if (argc != 4) return 2;
  const mapf::Problem problem = mapf::loadGridProblem(argv[1], argv[2], std::stoi(argv[3]));
  const mapf::SolveResult result = mapf::solve(problem, "cbs", 10);
  if (result.status != mapf::SolveStatus::Solved) return 1;
  if (!mapf::validate(problem, result.plan).valid) return 1;
  std::cout << "solved " << problem.numAgents() << " valid\n";
  return 0;
}
