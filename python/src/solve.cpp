// mapf.solvers() and mapf.solve(): a solver by name with parameters under a time limit, as
// `mapf solve --solver NAME --param KEY=VALUE -t SEC`. The Result has the field names of the
// tool's --stats-json object. The GIL is released while the solver runs.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <mapf/api/solve.hpp>

#include "bindings.hpp"

namespace mapf::python {

using namespace pybind11::literals;

namespace {

/// A solve's outcome with what --stats-json also reports about the problem.
struct Result {
  SolveResult r;
  std::string solver, map, scen;
  int agents = 0;

  bool solved() const { return r.status == SolveStatus::Solved; }
  std::optional<double> cost(double c) const {
    return solved() ? std::optional<double>(c) : std::nullopt;
  }
  std::optional<double> lowerBound() const {
    return solved() && std::isfinite(r.stats.lowerBound) ? std::optional<double>(r.stats.lowerBound)
                                                         : std::nullopt;
  }
};

// Python values as the tool's --param text: bools are on/off, numbers as Python prints them.
std::string paramText(const std::string& key, const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "on" : "off";
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (PyIndex_Check(v.ptr()) || PyFloat_Check(v.ptr()))  // ints, numpy ints, floats
    return py::str(v).cast<std::string>();
  const std::string type = py::str(py::type::handle_of(v).attr("__name__")).cast<std::string>();
  throw py::type_error("parameter '" + key + "' must be a str, int, float or bool, not " + type);
}

SolverParams paramsFrom(const std::optional<py::dict>& params) {
  SolverParams out;
  if (!params) return out;
  for (const auto& [k, v] : *params) {
    if (!py::isinstance<py::str>(k)) throw py::type_error("parameter names must be strings");
    const std::string key = k.cast<std::string>();
    out[key] = paramText(key, v);
  }
  return out;
}

Result solvePy(const Problem& problem, const std::string& solver,
               const std::optional<double>& timeLimit, const std::optional<py::dict>& params,
               const std::optional<double>& memoryLimit) {
  const double seconds = timeLimit.value_or(std::numeric_limits<double>::infinity());
  if (!(seconds > 0))
    throw std::invalid_argument("time_limit must be > 0 seconds (or None for no limit)");
  const double megabytes = memoryLimit.value_or(0);
  if (memoryLimit && !(megabytes > 0))
    throw std::invalid_argument("memory_limit_mb must be > 0 (or None for no limit)");
  // Everything the solver reads is copied first: no Python object is touched without the GIL,
  // and another thread may change `problem` meanwhile.
  const Problem copy = problem;
  checkAgents(copy);
  const SolverParams values = paramsFrom(params);
  Result out{{}, solver, copy.mapName, copy.scenName, copy.numAgents()};
  {
    py::gil_scoped_release release;
    out.r = mapf::solve(copy, solver, seconds, values, megabytes);
  }
  return out;
}

py::dict statsDict(const Result& res) {
  // The keys and order of `mapf solve --stats-json`.
  py::dict d;
  d["solved"] = res.solved();
  d["status"] = statusName(res.r.status);
  d["solver"] = res.solver;
  d["map"] = res.map;
  d["scen"] = res.scen;
  d["agents"] = res.agents;
  d["soc"] = res.cost(res.r.costs.soc);
  d["makespan"] = res.cost(res.r.costs.makespan);
  d["fuel"] = res.cost(res.r.costs.fuel);
  d["runtime_s"] = res.r.stats.runtimeSeconds;
  d["expanded"] = res.r.stats.expanded;
  d["generated"] = res.r.stats.generated;
  d["low_level_expanded"] = res.r.stats.lowLevelExpanded;
  d["low_level_searches"] = res.r.stats.lowLevelSearches;
  d["lower_bound"] = res.lowerBound();
  d["validated"] = res.r.validated;
  if (!res.r.message.empty()) d["message"] = res.r.message;
  return d;
}

std::string resultRepr(const Result& res) {
  std::string s = "<mapf.Result " + res.solver + ": " + statusName(res.r.status);
  if (res.solved())
    s += ", soc " + py::repr(py::float_(res.r.costs.soc)).cast<std::string>() + ", makespan " +
         py::repr(py::float_(res.r.costs.makespan)).cast<std::string>();
  if (!res.r.message.empty()) s += ": " + res.r.message;
  return s + ">";
}

}  // namespace

void bindSolve(py::module_& m) {
  py::class_<ParamSpec>(m, "SolverParam",
                        "A parameter a solver declares (set it in mapf.solve's params).")
      .def_readonly("name", &ParamSpec::name, "The parameter's name.")
      .def_readonly("default", &ParamSpec::defaultValue,
                    "Its default value, as text (\"on\", \"2\", ...).")
      .def_readonly("description", &ParamSpec::description, "What it does, in one line.")
      .def_readonly("accepts", &ParamSpec::accepts,
                    "The values it takes, in words (\"on or off\", \"cg, dg or wdg\", ...).")
      .def("__repr__", [](const ParamSpec& p) {
        return "<mapf.SolverParam " + p.name + "=" + p.defaultValue + ">";
      });

  py::class_<SolverInfo>(m, "SolverInfo",
                         "A registered solver: its name, what it is, its parameters.")
      .def_readonly("name", &SolverInfo::name, "The name to pass to mapf.solve.")
      .def_readonly("description", &SolverInfo::description, "What the solver is, in one line.")
      .def_readonly("optimal", &SolverInfo::optimal,
                    "Whether its plans are optimal for the problem's objective.")
      .def_readonly("params", &SolverInfo::params, "Its parameters, a list of mapf.SolverParam.")
      .def("__repr__", [](const SolverInfo& s) {
        return "<mapf.SolverInfo " + s.name + (s.optimal ? " (optimal)" : "") + ": " +
               s.description + ">";
      });

  m.def("solvers", &mapf::solvers, "Every registered solver, a list of mapf.SolverInfo.");

  py::class_<Result>(m, "Result", R"doc(
What mapf.solve returns. The fields are those of `mapf solve --stats-json`:
solved, status ("solved", "timeout", "infeasible", "error" or "out_of_memory"), solver, map,
scen, agents,
soc, makespan, fuel (None unless solved), runtime_s, expanded, generated,
low_level_expanded, low_level_searches, validated (the independent validator accepted the
plan), message (why, when not solved; "" otherwise),
and plan (a mapf.Plan, None unless solved).
)doc")
      .def_property_readonly("solved", &Result::solved, "Whether a plan was found.")
      .def_property_readonly(
          "status", [](const Result& r) { return std::string(statusName(r.r.status)); },
          "\"solved\", \"timeout\", \"infeasible\", \"error\" or \"out_of_memory\".")
      .def_readonly("solver", &Result::solver, "The solver's name.")
      .def_readonly("map", &Result::map, "The problem's map name.")
      .def_readonly("scen", &Result::scen, "The problem's scenario name.")
      .def_readonly("agents", &Result::agents, "The number of agents.")
      .def_property_readonly(
          "plan",
          [](const Result& r) -> std::optional<Plan> {
            if (!r.solved()) return std::nullopt;
            return r.r.plan;
          },
          "The plan (a mapf.Plan) when solved, else None.")
      .def_property_readonly(
          "soc", [](const Result& r) { return r.cost(r.r.costs.soc); },
          "Sum of costs of the plan (None unless solved).")
      .def_property_readonly(
          "makespan", [](const Result& r) { return r.cost(r.r.costs.makespan); },
          "Makespan of the plan (None unless solved).")
      .def_property_readonly(
          "fuel", [](const Result& r) { return r.cost(r.r.costs.fuel); },
          "Sum of fuel of the plan (None unless solved).")
      .def_property_readonly(
          "runtime_s", [](const Result& r) { return r.r.stats.runtimeSeconds; },
          "Wall-clock seconds the solver ran.")
      .def_property_readonly(
          "expanded", [](const Result& r) { return r.r.stats.expanded; },
          "High-level nodes expanded (low-level ones for single-level solvers).")
      .def_property_readonly(
          "generated", [](const Result& r) { return r.r.stats.generated; },
          "High-level nodes generated.")
      .def_property_readonly(
          "low_level_expanded", [](const Result& r) { return r.r.stats.lowLevelExpanded; },
          "Low-level nodes expanded.")
      .def_property_readonly(
          "low_level_searches", [](const Result& r) { return r.r.stats.lowLevelSearches; },
          "Low-level searches run.")
      .def_property_readonly(
          "lower_bound", [](const Result& r) { return r.lowerBound(); },
          "A proven lower bound on the optimal cost when solved, from solvers that report one "
          "(ccbs); None otherwise.")
      .def_property_readonly(
          "validated", [](const Result& r) { return r.r.validated; },
          "Whether the independent validator accepted the plan and its costs (every solved "
          "plan is checked; shaped agents need mapf's geometry module, which the Python "
          "package registers).")
      .def_property_readonly(
          "message", [](const Result& r) { return r.r.message; },
          "Why, when not solved (a refused rule, an unreachable target, ...); \"\" otherwise.")
      .def("to_dict", &statsDict,
           "The fields as a dict with the keys of `mapf solve --stats-json`.")
      .def("__bool__", &Result::solved, "True when solved.")
      .def("__repr__", &resultRepr);

  m.def("solve", &solvePy, "problem"_a, "solver"_a = "cbs", "time_limit"_a = 60.0,
        "params"_a = py::none(), "memory_limit_mb"_a = py::none(),
        R"doc(
Solves `problem` with the named solver (see mapf.solvers()) within `time_limit` seconds of
wall-clock time (None: no limit), as `mapf solve --solver NAME -t SEC --param KEY=VALUE`.
memory_limit_mb: a limit on the process's resident memory in MB (None: no limit), as
`--memory-limit MB`; a solver that exceeds it stops with status "out_of_memory".

params: a dict of solver parameters; values may be str, int, float or bool (True/False
become "on"/"off"), e.g. {"rectangle": False, "suboptimality": 1.5}.
Returns a mapf.Result; a timeout, an infeasible problem or a solver that refuses the
problem's rules or agents is a status, not an exception. Raises ValueError for an unknown
solver or parameter, a bad value, or a time or memory limit that is not > 0.

The GIL is released while the solver runs, so other Python threads keep running (solve
works on a copy of the problem).
)doc");
}

}  // namespace mapf::python
