// File formats: MovingAI maps and scenarios, mapf's JSON instances, GraphML roadmaps with
// Continuous-CBS tasks, Continuous-CBS's own files, and plan files (mapf JSON, LaCAM text).
// Every reader raises mapf.InputError ("FILE:LINE: what is wrong") on bad files.
#include <stdexcept>

#include <mapf/io/ccbs_xml.hpp>
#include <mapf/io/graphml.hpp>
#include <mapf/io/grid_problem.hpp>
#include <mapf/io/instance.hpp>
#include <mapf/io/plan_io.hpp>
#include <mapf/io/task_problem.hpp>

#include "bindings.hpp"

namespace mapf::python {

using namespace pybind11::literals;

namespace {

// Paths may be str or os.PathLike (pathlib.Path).
std::string pathText(const py::object& path) {
  return py::module_::import("os").attr("fspath")(path).cast<std::string>();
}

std::shared_ptr<Problem> shared(Problem p) { return std::make_shared<Problem>(std::move(p)); }

std::shared_ptr<Problem> loadGridProblemPy(const py::object& map, const py::object& scen,
                                           const std::optional<int>& agents, int neighborhood) {
  if (!validNeighborhood(neighborhood))
    throw std::invalid_argument("neighborhood must be 4, 8, 16 or 32");
  return shared(loadGridProblem(pathText(map), pathText(scen), agentCount(agents), neighborhood));
}

std::shared_ptr<Problem> readInstancePy(const py::object& path, const std::optional<int>& agents) {
  Problem p = readInstance(pathText(path));
  if (agents) {
    if (*agents < 1 || *agents > p.numAgents())
      throw std::invalid_argument("agents must be between 1 and the instance's " +
                                  std::to_string(p.numAgents()) + " agents");
    p.agents.resize(*agents);
  }
  return shared(std::move(p));
}

std::shared_ptr<Problem> loadCcbsProblemPy(const py::object& map, const py::object& task,
                                           const py::object& config,
                                           const std::optional<int>& agents) {
  const CcbsConfig c = config.is_none() ? CcbsConfig{} : readCcbsConfig(pathText(config));
  return shared(loadCcbsProblem(pathText(map), pathText(task), agentCount(agents), c));
}

bool lacamFormat(const std::string& path, const std::optional<std::string>& format) {
  if (format) {
    if (*format == "lacam") return true;
    if (*format == "json") return false;
    throw std::invalid_argument("format must be 'json' or 'lacam', not '" + *format + "'");
  }
  return path.size() > 4 && path.compare(path.size() - 4, 4, ".txt") == 0;
}

void writePlanPy(const py::object& pathObj, const Problem& problem, const Plan& plan,
                 const std::optional<std::string>& format, const std::string& solver,
                 double runtime) {
  const std::string path = pathText(pathObj);
  if (!lacamFormat(path, format)) return writeJsonPlan(path, problem, plan);
  const auto discrete = toDiscretePlan(plan);
  if (!discrete || !problem.onGrid())
    throw std::invalid_argument("the LaCAM text format holds discrete plans on grids only");
  writeLacamPlan(path, problem, *discrete, solver, runtime * 1000);
}

EdgeWeights edgeWeights(const std::string& w) {
  if (w == "file") return EdgeWeights::FromFile;
  if (w == "length") return EdgeWeights::Euclidean;
  throw std::invalid_argument("weights must be 'file' or 'length', not '" + w + "'");
}

}  // namespace

void bindIo(py::module_& m) {
  m.def(
      "load_grid",
      [](const py::object& map, int neighborhood) {
        if (!validNeighborhood(neighborhood))
          throw std::invalid_argument("neighborhood must be 4, 8, 16 or 32");
        return std::const_pointer_cast<Grid>(loadGrid(pathText(map), neighborhood));
      },
      "map"_a, "neighborhood"_a = 4, R"doc(
Reads a MovingAI .map file into a mapf.Grid with 4 (default), 8, 16 or 32 neighbours.
Raises mapf.InputError for a malformed file.
)doc");

  m.def("load_grid_problem", &loadGridProblemPy, "map"_a, "scen"_a, "agents"_a = py::none(),
        "neighborhood"_a = 4, R"doc(
A grid problem from a MovingAI .map and .scen: the scenario's first `agents` rows (all when
None), as `mapf solve --map MAP --scen SCEN --agents N`. Default rules.
Raises mapf.InputError naming the file and line of a bad row (a blocked start, the wrong
map size, too few rows, ...).
)doc");

  m.def("read_instance", &readInstancePy, "path"_a, "agents"_a = py::none(), R"doc(
Reads mapf's JSON instance file (a map or roadmap, agents with optional radius, speed and
shape, rules); `agents` keeps only the first ones. Raises mapf.InputError with the file and
the line of the offending value.
)doc");

  m.def(
      "load_roadmap_problem",
      [](const py::object& graphml, const py::object& tasks, const std::optional<int>& agents) {
        return shared(loadRoadmapProblem(pathText(graphml), pathText(tasks), agentCount(agents)));
      },
      "graphml"_a, "tasks"_a, "agents"_a = py::none(), R"doc(
Point agents from a Continuous-CBS task file (start_id / goal_id) on a GraphML roadmap whose
edges weigh their Euclidean length, as `mapf solve --roadmap G --tasks T`.
)doc");

  m.def("load_ccbs_problem", &loadCcbsProblemPy, "map"_a, "task"_a, "config"_a = py::none(),
        "agents"_a = py::none(), R"doc(
Continuous-CBS's own files, as Continuous-CBS reads them: a grid map.xml or a GraphML
roadmap, its task.xml, and optionally its config.xml (connectedness gives the
neighbourhood, agent_size the agents' radius; default radius sqrt(2)/4).
)doc");

  m.def(
      "read_graphml",
      [](const py::object& path, const std::string& weights) {
        return std::make_shared<Graph>(readGraphMl(pathText(path), edgeWeights(weights)));
      },
      "path"_a, "weights"_a = "file", R"doc(
Reads a GraphML roadmap (OMPL's or Continuous-CBS's layout) into a mapf.Graph. weights="file"
takes the file's edge weights, "length" the Euclidean lengths.
)doc");

  m.def(
      "write_graphml",
      [](const py::object& path, const Graph& graph) { writeGraphMl(pathText(path), graph); },
      "path"_a, "graph"_a,
      "Writes a graph as GraphML (readable by mapf, OMPL tools and Continuous-CBS).");

  m.def(
      "read_plan",
      [](const py::object& path, const Problem& problem) {
        return readPlan(pathText(path), problem);
      },
      "path"_a, "problem"_a, R"doc(
Reads a plan file for `problem`: mapf's JSON plan or the LaCAM / mapf-visualizer text format
(recognised by content). Positions are resolved to the problem's vertices. Raises
mapf.InputError for malformed files or positions that are not vertices.
)doc");

  m.def("write_plan", &writePlanPy, "path"_a, "problem"_a, "plan"_a, "format"_a = py::none(),
        "solver"_a = "", "runtime_s"_a = 0.0, R"doc(
Writes a plan: mapf's JSON plan ("t", "x", "y" per waypoint on grids; "v" and the coordinates
on roadmaps), or the LaCAM text format when format="lacam" or the path ends in ".txt"
(discrete plans on grids; `solver` and `runtime_s` fill its header). Raises ValueError when
the plan does not fit the problem.
)doc");

  m.def("plan_json", &jsonPlanText, "problem"_a, "plan"_a,
        "The plan as mapf's JSON plan text (what write_plan writes).");
}

}  // namespace mapf::python
