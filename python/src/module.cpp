// The extension module mapf._mapf; python/mapf/__init__.py re-exports it as `mapf`.
#include <mapf/geometry/register.hpp>
#include <mapf/solvers/builtin_solvers.hpp>

#include "bindings.hpp"

PYBIND11_MODULE(_mapf, m) {
  using namespace mapf::python;
  m.doc() = "mapf's C++ library (the extension module behind the package mapf).";
  m.attr("__version__") = MAPF_VERSION;
  // Registries are filled once here, with the GIL held, so that solves in several threads
  // (which run without the GIL) only ever read them.
  mapf::registerBuiltinSolvers();
  mapf::geometry::registerShapedAgents();

  // While binding, the module calls itself "mapf": the classes are then mapf.Problem, ...
  // in reprs, help() and the generated signatures, as users import them.
  const py::object name = m.attr("__name__");
  m.attr("__name__") = "mapf";
  bindErrors(m);
  bindGraph(m);
  bindProblem(m);
  bindPlan(m);
  bindIo(m);
  bindSolve(m);
  bindValidate(m);
  bindRoadmaps(m);
  m.attr("__name__") = name;
}
