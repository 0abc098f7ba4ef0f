#include <mapf/solvers/solver.hpp>

#include <cstdio>
#include <optional>
#include <stdexcept>

#include <mapf/io/text_util.hpp>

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

void Solver::declareParam(std::string name, std::string defaultValue, ParamDomain accepts,
                          std::string description) {
  if (!accepts.accepts(defaultValue))
    throw std::logic_error("parameter " + name + ": its default '" + defaultValue +
                           "' is not " + accepts.describe());
  values_[name] = defaultValue;
  specs_.push_back({name, std::move(defaultValue), std::move(description), accepts.describe()});
  domains_.emplace(std::move(name), std::move(accepts));
}

void Solver::setParam(const std::string& name, const std::string& value) {
  auto it = values_.find(name);
  if (it == values_.end()) {
    std::string known;
    for (const ParamSpec& s : specs_) known += (known.empty() ? "" : ", ") + s.name;
    throw std::invalid_argument("solver " + this->name() + " has no parameter '" + oneLine(name) +
                                "'" + (known.empty() ? "" : " (it has: " + known + ")"));
  }
  const ParamDomain& domain = domains_.at(name);
  if (!domain.accepts(value))
    throw std::invalid_argument("parameter " + name + " of solver " + this->name() + " must be " +
                                domain.describe() + ", not '" + oneLine(value) + "'");
  it->second = value;
}

std::string Solver::param(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw std::invalid_argument("no parameter '" + oneLine(name) + "'");
  return it->second;
}

// The values were checked when they were set: what follows only reads them.
bool Solver::boolParam(const std::string& name) const {
  bool on = false;
  if (!parseOnOff(param(name), on))
    throw std::logic_error("parameter " + name + " is not a switch");
  return on;
}

double Solver::doubleParam(const std::string& name) const {
  const std::optional<double> d = parseFiniteNumber(param(name));
  if (!d) throw std::logic_error("parameter " + name + " is not a number");
  return *d;
}

SolveResult runSolver(Solver& solver, const Problem& problem, const Deadline& deadline) {
  const long long reports = solver.progressReports();
  SolveResult result = solver.solve(problem, deadline);
  if (result.stats.runtimeSeconds <= 0) result.stats.runtimeSeconds = deadline.elapsedSeconds();
  if (result.status == SolveStatus::Solved && solver.progressReports() == reports)
    solver.reportProgress({result.stats.runtimeSeconds, result.costs.soc});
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
