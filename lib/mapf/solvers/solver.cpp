#include <mapf/solvers/solver.hpp>

#include <cstdio>
#include <stdexcept>

namespace mapf {

const char* statusName(SolveStatus s) {
  switch (s) {
    case SolveStatus::Solved: return "solved";
    case SolveStatus::Timeout: return "timeout";
    case SolveStatus::Infeasible: return "infeasible";
    case SolveStatus::Error: return "error";
    case SolveStatus::OutOfMemory: return "out_of_memory";
  }
  return "error";
}

void Solver::declareParam(std::string name, std::string defaultValue, std::string description) {
  values_[name] = defaultValue;
  specs_.push_back({std::move(name), std::move(defaultValue), std::move(description)});
}

void Solver::setParam(const std::string& name, const std::string& value) {
  auto it = values_.find(name);
  if (it == values_.end()) {
    std::string known;
    for (const ParamSpec& s : specs_) known += (known.empty() ? "" : ", ") + s.name;
    throw std::invalid_argument("solver " + this->name() + " has no parameter '" + name + "'" +
                                (known.empty() ? "" : " (it has: " + known + ")"));
  }
  it->second = value;
}

std::string Solver::param(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw std::invalid_argument("no parameter '" + name + "'");
  return it->second;
}

bool Solver::boolParam(const std::string& name) const {
  const std::string v = param(name);
  if (v == "on" || v == "true" || v == "1" || v == "yes") return true;
  if (v == "off" || v == "false" || v == "0" || v == "no") return false;
  throw std::invalid_argument("parameter " + name + " must be on or off, not '" + v + "'");
}

double Solver::doubleParam(const std::string& name) const {
  const std::string v = param(name);
  try {
    size_t used = 0;
    double d = std::stod(v, &used);
    if (used == v.size()) return d;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument("parameter " + name + " must be a number, not '" + v + "'");
}

SolveResult runSolver(Solver& solver, const Problem& problem, const Deadline& deadline) {
  SolveResult result = solver.solve(problem, deadline);
  if (result.stats.runtimeSeconds <= 0) result.stats.runtimeSeconds = deadline.elapsedSeconds();
  if (result.status == SolveStatus::Timeout && deadline.outOfMemory()) {
    char limit[64];
    std::snprintf(limit, sizeof limit, "%g", deadline.memoryLimitMegabytes());
    result.status = SolveStatus::OutOfMemory;
    result.message = std::string("memory limit of ") + limit + " MB reached";
  }
  return result;
}

namespace {
std::map<std::string, SolverFactory>& registry() {
  static std::map<std::string, SolverFactory> r;
  return r;
}
}  // namespace

void registerSolver(const std::string& name, SolverFactory factory) {
  registry()[name] = std::move(factory);
}

std::unique_ptr<Solver> makeSolver(const std::string& name) {
  auto it = registry().find(name);
  return it == registry().end() ? nullptr : it->second();
}

std::vector<std::string> solverNames() {
  std::vector<std::string> names;
  for (const auto& [n, f] : registry()) names.push_back(n);
  return names;
}

}  // namespace mapf
