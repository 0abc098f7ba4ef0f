// mapf.Plan: one timed path per agent, waypoints (t, v); between two waypoints the agent
// moves along the edge at constant speed, or waits when the vertex is the same. Discrete
// plans have t = 0, 1, 2, ...
#include <cmath>
#include <stdexcept>

#include "bindings.hpp"

namespace mapf::python {

using namespace pybind11::literals;

namespace {

VertexId vertexFrom(const py::handle& h, const std::string& what) {
  if (!PyIndex_Check(h.ptr())) throw py::type_error(what + ": a vertex must be an integer id");
  const long long v = py::reinterpret_steal<py::int_>(PyNumber_Index(h.ptr())).cast<long long>();
  if (v < -1 || v > 2000000000)
    throw std::invalid_argument(what + ": vertex " + std::to_string(v) + " is out of range");
  return static_cast<VertexId>(v);
}

bool isPair(const py::handle& h) {
  return py::isinstance<py::sequence>(h) && !py::isinstance<py::str>(h) && py::len(h) == 2;
}

// A path of (t, v) pairs, or of vertex ids at t = 0, 1, 2, ...
TimedPath pathFrom(const py::handle& items, const std::string& what) {
  if (py::isinstance<py::str>(items) || !py::isinstance<py::iterable>(items))
    throw py::type_error(what + " must be a list of (t, v) pairs or of vertex ids");
  TimedPath path;
  int pairs = 0;
  for (const py::handle item : items) {
    const std::string at = what + ", waypoint " + std::to_string(path.size());
    if (isPair(item)) {
      const py::sequence tv = py::reinterpret_borrow<py::sequence>(item);
      const double t = py::cast<double>(tv[0]);
      if (!std::isfinite(t)) throw std::invalid_argument(at + ": t must be finite");
      path.push_back({t, vertexFrom(tv[1], at)});
      ++pairs;
    } else {
      path.push_back({double(path.size()), vertexFrom(item, at)});
    }
  }
  if (pairs != 0 && pairs != int(path.size()))
    throw std::invalid_argument(what + " mixes (t, v) pairs and plain vertex ids");
  return path;
}

Plan planFrom(const py::object& paths) {
  Plan plan;
  if (py::isinstance<py::str>(paths) || !py::isinstance<py::iterable>(paths))
    throw py::type_error("paths must be a list with one path per agent");
  for (const py::handle p : paths)
    plan.paths.push_back(pathFrom(p, "path " + std::to_string(plan.paths.size())));
  return plan;
}

py::list pathsOf(const Plan& plan) {
  py::list out;
  for (const TimedPath& path : plan.paths) {
    py::list p;
    for (const Waypoint& w : path) p.append(py::make_tuple(w.t, w.v));
    out.append(p);
  }
  return out;
}

std::vector<py::array_t<double>> positions(const Plan& plan, const Problem& problem) {
  const Graph& g = problem.g();
  const int dim = g.dimension();
  std::vector<py::array_t<double>> out;
  for (size_t i = 0; i < plan.paths.size(); ++i) {
    const TimedPath& path = plan.paths[i];
    py::array_t<double> a(std::vector<py::ssize_t>{py::ssize_t(path.size()), py::ssize_t(1 + dim)});
    auto o = a.mutable_unchecked<2>();
    for (size_t k = 0; k < path.size(); ++k) {
      if (!g.valid(path[k].v))
        throw std::invalid_argument("agent " + std::to_string(i) + ", waypoint " +
                                    std::to_string(k) + ": vertex " + std::to_string(path[k].v) +
                                    " is not in the graph");
      const Point& p = g.position(path[k].v);
      o(k, 0) = path[k].t;
      o(k, 1) = p.x;
      o(k, 2) = p.y;
      if (dim == 3) o(k, 3) = p.z;
    }
    out.push_back(std::move(a));
  }
  return out;
}

bool samePlan(const Plan& a, const Plan& b) {
  if (a.paths.size() != b.paths.size()) return false;
  for (size_t i = 0; i < a.paths.size(); ++i) {
    if (a.paths[i].size() != b.paths[i].size()) return false;
    for (size_t k = 0; k < a.paths[i].size(); ++k)
      if (a.paths[i][k].t != b.paths[i][k].t || a.paths[i][k].v != b.paths[i][k].v) return false;
  }
  return true;
}

}  // namespace

void bindPlan(py::module_& m) {
  py::class_<Plan>(m, "Plan", R"doc(
A plan: one timed path per agent, a list of waypoints (t, v) with t from 0 and never
decreasing. Between two waypoints the agent moves along the edge at constant speed (or
waits when the vertex is the same); after its last waypoint it stays at its vertex (or
disappears, under at_target="disappear"). Discrete plans have t = 0, 1, 2, ...
)doc")
      .def(py::init(&planFrom), "paths"_a = py::list(), "The same as Plan.from_paths(paths).")
      .def_static("from_paths", &planFrom, "paths"_a, R"doc(
A plan from one path per agent; a path is a list of (t, v) pairs, or of vertex ids for a
discrete path (vertex i at time step i): Plan.from_paths([[0, 1, 2], [(0, 5), (1.5, 4)]]).
)doc")
      .def_property(
          "paths", &pathsOf, [](Plan& p, const py::object& paths) { p = planFrom(paths); }, R"doc(
The paths as lists of (t, v) tuples (a copy: assign a new list of paths to change the plan).
)doc")
      .def_property_readonly(
          "num_agents", [](const Plan& p) { return p.paths.size(); }, "Number of paths.")
      .def_property_readonly(
          "is_discrete", [](const Plan& p) { return toDiscretePlan(p).has_value(); },
          "Whether every path has its waypoints at t = 0, 1, 2, ... exactly.")
      .def("positions", &positions, "problem"_a, R"doc(
Per agent, an (n, 1 + dimension) float array of its waypoints: columns t, x, y (and z in
3D), the vertices' coordinates in `problem`'s graph (cells' x, y on grids).
)doc")
      .def(
          "copy", [](const Plan& p) { return p; }, "A copy.")
      .def("__copy__", [](const Plan& p) { return p; })
      .def(
          "__deepcopy__", [](const Plan& p, const py::object&) { return p; }, "memo"_a)
      .def("__len__", [](const Plan& p) { return p.paths.size(); })
      .def("__eq__", &samePlan, py::is_operator())
      .def("__repr__", [](const Plan& p) {
        return "<mapf.Plan " + std::to_string(p.paths.size()) + " paths" +
               (toDiscretePlan(p) ? ", discrete" : "") + ">";
      });
}

}  // namespace mapf::python
