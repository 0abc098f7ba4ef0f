// mapf.validate(): the independent validator's report on a plan (shares no conflict code with
// the solvers), as `mapf validate`. The GIL is released while it checks.
#include <cmath>

#include <mapf/api/validate.hpp>
#include <mapf/validate/report_format.hpp>

#include "bindings.hpp"

namespace mapf::python {

using namespace pybind11::literals;

ValidationReport validateReleased(const Problem& problem, const Plan& plan, bool continuous) {
  // Copies, so that no Python-owned object is read without the GIL.
  const Problem p = problem;
  const Plan copy = plan;
  checkAgents(p);
  ValidateOptions options;
  options.continuous = continuous;
  py::gil_scoped_release release;
  return mapf::validate(p, copy, options);
}

void bindValidate(py::module_& m) {
  py::class_<ConflictReport>(m, "Conflict", R"doc(
A forbidden conflict of a discrete plan: kind ("vertex", "edge", "following", "cycle",
"swapping"), the agents involved and the time step t (vertex/edge: the step they meet;
following/cycle/swapping: the step at which the moves end, t-1 -> t).
)doc")
      .def_property_readonly(
          "kind", [](const ConflictReport& c) { return std::string(conflictKindName(c.kind)); },
          "The conflict kind's name.")
      .def_readonly("agents", &ConflictReport::agents, "The agents' indices.")
      .def_readonly("t", &ConflictReport::t, "The time step.")
      .def("__repr__", [](const ConflictReport& c) {
        return "<mapf.Conflict " + std::string(conflictKindName(c.kind)) + " of agents " +
               py::repr(py::cast(c.agents)).cast<std::string>() + " at t=" + std::to_string(c.t) +
               ">";
      });

  py::class_<CollisionReport>(m, "Collision", R"doc(
A collision of a continuous plan between two agents over [t_enter, t_exit] (t_exit is inf
when the overlap lasts forever, both resting). kind: "vertex-vertex" (both waiting),
"edge-vertex" (one moving), "edge-edge" (both moving).
)doc")
      .def_readonly("kind", &CollisionReport::kind,
                    "\"vertex-vertex\", \"edge-vertex\" or \"edge-edge\".")
      .def_readonly("agents", &CollisionReport::agents, "The agents' indices.")
      .def_readonly("t_enter", &CollisionReport::tEnter, "When the overlap starts.")
      .def_readonly("t_exit", &CollisionReport::tExit, "When it ends (inf: never).")
      .def_property_readonly(
          "t", [](const CollisionReport& c) { return py::make_tuple(c.tEnter, c.tExit); },
          "(t_enter, t_exit), as in `mapf validate --json`.")
      .def("__repr__", [](const CollisionReport& c) {
        return "<mapf.Collision " + c.kind + " of agents " +
               py::repr(py::cast(c.agents)).cast<std::string>() + " over [" +
               py::repr(py::float_(c.tEnter)).cast<std::string>() + ", " +
               py::repr(py::float_(c.tExit)).cast<std::string>() + "]>";
      });

  py::class_<ValidationReport>(m, "Report", R"doc(
What mapf.validate finds: valid, errors (path errors as text, e.g. "agent 3: path does not
start at its source (2, 5)"), conflicts (mapf.Conflict, discrete plans), collisions
(mapf.Collision, continuous plans) and the plan's costs as the validator computes them:
soc, makespan, fuel.
)doc")
      .def_readonly("valid", &ValidationReport::valid, "Whether the plan is a solution.")
      .def_readonly("errors", &ValidationReport::errors, "Path errors, one line of text each.")
      .def_readonly("conflicts", &ValidationReport::conflicts,
                    "Forbidden conflicts (discrete plans).")
      .def_readonly("collisions", &ValidationReport::collisions, "Collisions (continuous plans).")
      .def_readonly("soc", &ValidationReport::soc, "Sum of costs.")
      .def_readonly("makespan", &ValidationReport::makespan, "Makespan.")
      .def_readonly("fuel", &ValidationReport::fuel, "Sum of fuel.")
      .def("to_json", &validationReportJson, "The report as `mapf validate --json` prints it.")
      .def(
          "to_text",
          [](const ValidationReport& r, const Problem& p) { return validationReportText(r, p); },
          "problem"_a, "The report as `mapf validate` prints it.")
      .def(
          "__bool__", [](const ValidationReport& r) { return r.valid; }, "True when valid.")
      .def("__repr__", [](const ValidationReport& r) {
        return std::string("<mapf.Report ") + (r.valid ? "valid" : "invalid") + ": " +
               std::to_string(r.errors.size()) + " errors, " + std::to_string(r.conflicts.size()) +
               " conflicts, " + std::to_string(r.collisions.size()) + " collisions>";
      });

  m.def("validate", &validateReleased, "problem"_a, "plan"_a, "continuous"_a = false, R"doc(
Checks `plan` against `problem` with mapf's independent validator, as `mapf validate`:
every agent starts at its source and ends at its target, moves only along edges, and no
forbidden conflict (problem.rules) or collision happens. Discrete plans of point agents are
checked with the paper's conflict kinds; plans with real times, discs and shapes in
continuous time (continuous=True forces that for discrete plans too), shapes exactly.
Returns a mapf.Report.
)doc");
}

}  // namespace mapf::python
