#pragma once
// One entry point for every solver (OMPL's idea): solve(problem, deadline) returns a status,
// a plan and statistics. Solvers are registered by name and declare their parameters by
// name, so the tool and the benchmark set them from strings (--param key=value).
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <mapf/model/plan.hpp>
#include <mapf/model/problem.hpp>
#include <mapf/solvers/param_domain.hpp>
#include <mapf/util/deadline.hpp>

namespace mapf {

/// How a solver's run ended.
enum class SolveStatus {
  Solved,      ///< a plan was found
  Timeout,     ///< the time limit (or a cancellation) stopped the search
  Infeasible,  ///< the solver proved that no plan exists
  Error,       ///< the solver refused the problem or failed; SolveResult::message says why
  OutOfMemory, ///< the memory limit (Deadline::withMemoryLimit) stopped the search
};
/// "solved", "timeout", "infeasible", "error", "out_of_memory".
const char* statusName(SolveStatus s);

/// Search effort of one run.
struct SolveStats {
  long long expanded = 0;   ///< high-level nodes expanded (low-level for single-level solvers)
  long long generated = 0;  ///< high-level nodes generated
  long long lowLevelExpanded = 0;  ///< low-level (single-agent) search nodes expanded
  long long lowLevelSearches = 0;  ///< low-level searches run
  double runtimeSeconds = 0;       ///< wall-clock time of the run
  /// A proven lower bound on the optimal cost (the objective's) when the plan was found, from
  /// solvers that report one (ccbs: the least lower bound of its OPEN list, the cost itself
  /// when optimal); NaN when not reported.
  double lowerBound = std::numeric_limits<double>::quiet_NaN();
  /// Anytime solvers (sipp-lns, and ccbs's focal search when it keeps an incumbent; -1 for
  /// the others): the sum of costs of the first plan found, the seconds it took, the
  /// improvement iterations run after it and the repair iterations run before it (0 when the
  /// first plan needed no repair).
  double initialSoc = -1;
  double initialRuntimeSeconds = -1;
  long long iterations = -1;
  long long repairIterations = -1;
};

/// A plan's cost as an anytime solver improves it (Solver::setProgressCallback): seconds
/// since the run began and the plan's sum of costs.
struct SolveProgress {
  double elapsedSeconds = 0;
  double soc = 0;
};
/// Called once per improvement, from the solver's thread, while it runs.
using SolveProgressCallback = std::function<void(const SolveProgress&)>;

/// What a solver returns.
struct SolveResult {
  SolveStatus status = SolveStatus::Error;  ///< how the run ended
  Plan plan;            ///< set when status == Solved
  PlanCosts costs;      ///< of `plan`, as the solver computed them
  SolveStats stats;     ///< search effort
  std::string message;  ///< why, when not solved (refused rules, unreachable target, ...)
  /// The independent validator accepted `plan` and its costs (mapf::solve and `mapf solve`
  /// check every plan they return; a solver called directly leaves it false).
  bool validated = false;
};

/// The result of a solver that refuses the problem (status Error) with this message.
inline SolveResult refusal(std::string message) {
  SolveResult r;
  r.message = std::move(message);
  return r;
}

/// A named parameter a solver declares: name, default, a one-line description and the values
/// it accepts.
struct ParamSpec {
  std::string name;          ///< as in --param NAME=VALUE
  std::string defaultValue;  ///< as text ("on", "2")
  std::string description;   ///< one line
  std::string accepts;       ///< the values it takes, in words ("on or off", "cg, dg or wdg")
};

/// A MAPF solver. Make one by name (mapf::makeSolver) or call mapf::solve.
class Solver {
 public:
  virtual ~Solver() = default;
  /// The name it is registered under ("cbs", "ccbs", ...).
  virtual std::string name() const = 0;
  /// One line for listings.
  virtual std::string description() const = 0;
  /// Whether this solver returns optimal plans for the problem's objective.
  virtual bool optimal() const = 0;
  /// Solves `problem`, stopping when `deadline` expires (status Timeout).
  virtual SolveResult solve(const Problem& problem, const Deadline& deadline) = 0;

  /// The parameters it declares, with their defaults.
  const std::vector<ParamSpec>& params() const { return specs_; }
  /// Sets a declared parameter; throws std::invalid_argument for an unknown name or a value
  /// the parameter does not accept (the message names both and what it accepts).
  void setParam(const std::string& name, const std::string& value);
  /// A parameter's current value as text; throws std::invalid_argument for unknown names.
  std::string param(const std::string& name) const;
  /// Calls `callback` with the sum of costs each time the plan improves (anytime solvers,
  /// during solve); runSolver reports a solved run's final cost once when the solver
  /// reported nothing. An empty callback: no reports.
  void setProgressCallback(SolveProgressCallback callback) { progress_ = std::move(callback); }
  /// How many reports this solver has made (to the callback or not).
  long long progressReports() const { return progressReports_; }
  /// Reports a plan's cost (what anytime solvers call; runSolver for the others).
  void reportProgress(const SolveProgress& p) {
    ++progressReports_;
    if (progress_) progress_(p);
  }

 protected:
  /// Declares a parameter (in the constructor of a solver) with the values it accepts; its
  /// default must be one of them.
  void declareParam(std::string name, std::string defaultValue, ParamDomain accepts,
                    std::string description);
  /// A parameter read as on/off (declared with ParamDomain::onOff, or oneOf with orOnOff).
  bool boolParam(const std::string& name) const;
  /// A parameter read as a number (declared with ParamDomain::integer or real).
  double doubleParam(const std::string& name) const;

  /// Keeps a run's search state (`search`, returned) until the solver solves again or is
  /// destroyed, freeing the previous one first. Freeing a large search (one allocation per
  /// node) takes a noticeable time, which would push a solve call that timed out past its
  /// deadline; this way it is paid outside the call (and the mapf tool skips it at exit).
  template <class Search>
  Search& keep(std::unique_ptr<Search> search) {
    kept_.reset();
    Search& s = *search;
    kept_ = std::shared_ptr<Search>(std::move(search));
    return s;
  }

 private:
  std::vector<ParamSpec> specs_;
  std::map<std::string, ParamDomain> domains_;
  std::map<std::string, std::string> values_;
  std::shared_ptr<void> kept_;  // the last run's search state (keep)
  SolveProgressCallback progress_;
  long long progressReports_ = 0;
};

/// Runs `solver` on `problem` until `deadline`, naming the limit that stopped it: a run that
/// timed out because the deadline's memory budget was exceeded has status OutOfMemory (the
/// solvers themselves only see an expired deadline). Sets the runtime when the solver did not.
/// A solved run whose solver reported no progress reports its final sum of costs once.
SolveResult runSolver(Solver& solver, const Problem& problem, const Deadline& deadline);

/// Makes a new solver with default parameters.
using SolverFactory = std::function<std::unique_ptr<Solver>()>;

/// The registry: every solver registers itself once (see registerBuiltinSolvers).
void registerSolver(const std::string& name, SolverFactory factory);
/// A new solver with default parameters, null when `name` is not registered (mapf::solve and
/// mapf::makeSolver(name, params) register the built-in solvers first).
std::unique_ptr<Solver> makeSolver(const std::string& name);
/// The registered names.
std::vector<std::string> solverNames();

}  // namespace mapf
