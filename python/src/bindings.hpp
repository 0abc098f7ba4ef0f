#pragma once
// The pieces of the extension module mapf._mapf, one function per idea (module.cpp calls
// them in order), and the few types and conversions they share.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <mapf/model/graph.hpp>
#include <mapf/model/grid.hpp>
#include <mapf/model/plan.hpp>
#include <mapf/model/problem.hpp>
#include <mapf/validate/report.hpp>

namespace mapf::python {

namespace py = pybind11;

void bindErrors(py::module_& m);    // errors.cpp: mapf.InputError
void bindGraph(py::module_& m);     // model_graph.cpp: Graph, Grid
void bindProblem(py::module_& m);   // model_problem.cpp: Rules, Agent, Problem
void bindPlan(py::module_& m);      // model_plan.cpp: Plan
void bindIo(py::module_& m);        // io.cpp: loaders and plan files
void bindSolve(py::module_& m);     // solve.cpp: solvers(), solve(), Result
void bindValidate(py::module_& m);  // validate.cpp: validate(), Report
void bindRoadmaps(py::module_& m);  // roadmaps.cpp: scenes, OMPL roadmaps, validate_in_scene

/// An agent as Python sees it: either a value of its own (mapf.Agent(...)), or agent `index`
/// of a problem, so that `problem.agents[0].speed = 2` changes the problem. A handle on a
/// problem's agent fails with IndexError once the problem has fewer agents.
class AgentHandle {
 public:
  explicit AgentHandle(Agent agent) : own_(std::move(agent)) {}
  AgentHandle(std::shared_ptr<Problem> owner, int index)
      : owner_(std::move(owner)), index_(index) {}

  Agent& get();
  const Agent& get() const;
  /// The problem whose agent this is, or null for an agent of its own.
  const Problem* owner() const { return owner_.get(); }
  int index() const { return index_; }

 private:
  std::shared_ptr<Problem> owner_;
  int index_ = -1;
  Agent own_;
};

/// Throws std::invalid_argument unless `agent` fits `problem`'s graph: its source and target
/// are vertices, its shape has the graph's dimension. `what` names it ("agent 2").
void checkAgent(const Problem& problem, const Agent& agent, const std::string& what);
/// checkAgent for every agent of the problem.
void checkAgents(const Problem& problem);

/// A Grid from a 2D bool array (True = blocked) or MovingAI rows; a Graph from arrays
/// (mapf.Grid(...) and mapf.Graph(...)).
std::shared_ptr<Grid> makeGrid(const py::object& cells, int neighborhood);
std::shared_ptr<Graph> makeGraph(const py::object& points, const py::object& edges,
                                 const py::object& weights, bool directed);
/// The vertices' coordinates as a (V, dimension) array.
py::array_t<double> vertexPositions(const Graph& graph);

/// Coordinates of vertex v: (x, y) in 2D, (x, y, z) in 3D.
py::tuple vertexTuple(const Graph& graph, VertexId v);
/// A point from a sequence of 2 or 3 numbers (z = 0 when 2).
Point toPoint(const py::handle& seq, const std::string& what);

/// An (n, cols) C-contiguous float array from any array-like (lists, numpy arrays); an empty
/// input gives n = 0. Throws std::invalid_argument naming `what` for other shapes.
py::array_t<double> floatMatrix(const py::handle& obj, const std::vector<int>& allowedCols,
                                const std::string& what);
/// Finite numbers from any array-like (flattened).
std::vector<double> numbers(const py::handle& obj, const std::string& what);
/// Integers from any array-like of integral numbers (flattened); throws for fractions.
std::vector<long long> integers(const py::handle& obj, const std::string& what);

/// mapf::validate with the GIL released (on copies of the problem and the plan).
ValidationReport validateReleased(const Problem& problem, const Plan& plan, bool continuous);

/// `agents=None` of the loaders: -1 (all), else the count, which must be >= 1.
int agentCount(const std::optional<int>& agents);

}  // namespace mapf::python
