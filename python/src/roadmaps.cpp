// Geometric scenes (the paper's MAPF in Euclidean space): mapf.read_scene, OMPL roadmaps for
// them (mapf.build_roadmap, as `mapf roadmap build`), the MAPF problem of a scene on a roadmap
// (mapf.scene_problem) and a plan's check against the scene's obstacles
// (mapf.validate_in_scene, as `mapf validate --scene`).
#include <mutex>
#include <stdexcept>

#include <mapf/io/graphml.hpp>
#include <mapf/io/task_problem.hpp>
#include <mapf/roadmaps/obstacle_check.hpp>
#include <mapf/roadmaps/ompl_roadmap.hpp>
#include <mapf/roadmaps/scene.hpp>
#include <mapf/roadmaps/scene_problem.hpp>

#include "bindings.hpp"

namespace mapf::python {

using namespace pybind11::literals;
using roadmaps::Scene;

namespace {

/// A built roadmap: the graph (shared with the problems made on it) and the build's facts.
struct Roadmap {
  std::shared_ptr<Graph> graph;
  std::vector<VertexId> starts, goals;
  std::vector<int> unreachable;
  std::string planner;
  int plannerVertices = 0, droppedEdges = 0;
  double seconds = 0, radius = 0;
  bool stoppedByTime = false;
};

std::string pathText(const py::object& path) {
  return py::module_::import("os").attr("fspath")(path).cast<std::string>();
}

py::tuple pointTuple(const Point& p, int dim) {
  return dim == 3 ? py::make_tuple(p.x, p.y, p.z) : py::make_tuple(p.x, p.y);
}

// The options as `mapf roadmap build` checks them.
roadmaps::RoadmapOptions roadmapOptions(const std::string& planner, int vertices,
                                        const std::optional<double>& time, int seed, int neighbors,
                                        double maxSeconds) {
  roadmaps::RoadmapOptions o = roadmaps::defaultRoadmapOptions();
  if (!roadmaps::parseRoadmapPlanner(planner, o.planner))
    throw std::invalid_argument("planner must be 'prm', 'prmstar', 'lazyprm' or 'spars2', not '" +
                                planner + "'");
  if (vertices < 1) throw std::invalid_argument("vertices must be at least 1");
  o.vertices = vertices;
  if (time) {
    if (!(*time > 0)) throw std::invalid_argument("time must be > 0 seconds");
    o.timeSeconds = *time;
  }
  if (seed < 1) throw std::invalid_argument("seed must be a positive integer");
  o.seed = static_cast<unsigned>(seed);
  if (neighbors < 1) throw std::invalid_argument("neighbors must be at least 1");
  o.terminalNeighbors = neighbors;
  if (!(maxSeconds > 0)) throw std::invalid_argument("max_seconds must be > 0");
  o.maxSeconds = maxSeconds;
  return o;
}

Roadmap buildRoadmapPy(const Scene& scene, const std::string& planner, int vertices,
                       const std::optional<double>& time, int seed, int neighbors,
                       double maxSeconds) {
  const roadmaps::RoadmapOptions options =
      roadmapOptions(planner, vertices, time, seed, neighbors, maxSeconds);
  roadmaps::RoadmapBuild b;
  {
    // OMPL's seed is process-wide: builds run one at a time (the lock is taken without the
    // GIL, so a waiting build never blocks other Python threads).
    static std::mutex ompl;
    py::gil_scoped_release release;
    const std::lock_guard<std::mutex> lock(ompl);
    b = roadmaps::buildRoadmap(scene, options);
  }
  Roadmap r;
  r.graph = std::make_shared<Graph>(std::move(b.graph));
  r.starts = std::move(b.starts);
  r.goals = std::move(b.goals);
  r.unreachable = std::move(b.unreachable);
  r.planner = roadmaps::plannerName(options.planner);
  r.plannerVertices = b.plannerVertices;
  r.droppedEdges = b.droppedEdges;
  r.seconds = b.seconds;
  r.radius = b.radius;
  r.stoppedByTime = b.stoppedByTime;
  return r;
}

// scene_problem's roadmap: a Roadmap, a Graph, or a GraphML file (Euclidean edge lengths, as
// `mapf solve --scene S --roadmap G`).
std::shared_ptr<Problem> sceneProblem(const Scene& scene, const py::object& roadmap,
                                      const std::optional<int>& agents) {
  std::shared_ptr<const Graph> graph;
  std::string mapName = fileBaseName(scene.file);
  if (py::isinstance<Roadmap>(roadmap)) {
    graph = roadmap.cast<const Roadmap&>().graph;
  } else if (py::isinstance<Graph>(roadmap)) {
    graph = roadmap.cast<std::shared_ptr<Graph>>();
  } else {
    const std::string path = pathText(roadmap);
    graph = std::make_shared<const Graph>(readGraphMl(path, EdgeWeights::Euclidean));
    mapName = fileBaseName(path);
  }
  Problem p = roadmaps::makeSceneProblem(scene, graph);
  if (agents) {
    if (*agents < 1 || *agents > p.numAgents())
      throw std::invalid_argument("agents must be between 1 and the scene's " +
                                  std::to_string(p.numAgents()) + " agents");
    p.agents.resize(*agents);
  }
  p.mapName = mapName;
  p.scenName = fileBaseName(scene.file);
  return std::make_shared<Problem>(std::move(p));
}

ValidationReport validateInScene(const Scene& scene, const Problem& problem, const Plan& plan,
                                 bool continuous) {
  // Copies, so that no Python-owned object is read without the GIL.
  const Scene s = scene;
  const Problem p = problem;
  const Plan copy = plan;
  checkAgents(p);
  ValidateOptions options;
  options.continuous = continuous;
  py::gil_scoped_release release;
  return roadmaps::validateInScene(s, p, copy, options);
}

}  // namespace

void bindRoadmaps(py::module_& m) {
  py::class_<roadmaps::SceneAgent>(m, "SceneAgent",
                                   "An agent of a scene: start, goal, shape, speed.")
      .def_property_readonly(
          "start", [](const roadmaps::SceneAgent& a) { return pointTuple(a.start, 3); },
          "The start point (x, y, z; z = 0 in 2D).")
      .def_property_readonly(
          "goal", [](const roadmaps::SceneAgent& a) { return pointTuple(a.goal, 3); },
          "The goal point (x, y, z; z = 0 in 2D).")
      .def_property_readonly(
          "shape", [](const roadmaps::SceneAgent& a) { return a.shape.describe(); },
          "The shape in compact form (e.g. \"disc:0.3\").")
      .def_readonly("speed", &roadmaps::SceneAgent::speed, "Distance per unit time.")
      .def_readonly("line", &roadmaps::SceneAgent::line, "Its line in the scene file.")
      .def("__repr__", [](const roadmaps::SceneAgent& a) {
        return "<mapf.SceneAgent " + a.shape.describe() + ">";
      });

  py::class_<roadmaps::SceneObstacle>(m, "SceneObstacle", "A static convex obstacle of a scene.")
      .def_readonly("type", &roadmaps::SceneObstacle::type,
                    "\"box\", \"circle\", \"polygon\", \"sphere\" or \"mesh\".")
      .def_property_readonly(
          "at", [](const roadmaps::SceneObstacle& o) { return pointTuple(o.at, 3); },
          "Its reference point (box/circle/sphere centre, polygon centroid).")
      .def_property_readonly(
          "shape", [](const roadmaps::SceneObstacle& o) { return o.shape.describe(); },
          "Its shape relative to `at`, in compact form.")
      .def_readonly("line", &roadmaps::SceneObstacle::line, "Its line in the scene file.")
      .def("__repr__", [](const roadmaps::SceneObstacle& o) {
        return "<mapf.SceneObstacle " + o.shape.describe() + ">";
      });

  py::class_<Scene>(m, "Scene", R"doc(
A geometric scene (docs/roadmaps.md): a bounded workspace in 2D or 3D, static convex
obstacles and agents with a start, a goal, a shape and a speed. Read one with
mapf.read_scene; build a roadmap for it with mapf.build_roadmap.
)doc")
      .def_readonly("file", &Scene::file, "The file it was read from.")
      .def_readonly("dimension", &Scene::dimension, "2 or 3.")
      .def_property_readonly(
          "bounds",
          [](const Scene& s) {
            std::vector<std::pair<double, double>> out;
            for (int axis = 0; axis < s.dimension; ++axis)
              out.emplace_back(s.bounds[axis][0], s.bounds[axis][1]);
            return out;
          },
          "[(xmin, xmax), (ymin, ymax)] (and (zmin, zmax) in 3D).")
      .def_readonly("obstacles", &Scene::obstacles, "The obstacles, a list of mapf.SceneObstacle.")
      .def_readonly("agents", &Scene::agents, "The agents, a list of mapf.SceneAgent.")
      .def_property_readonly("num_agents", &Scene::numAgents, "Number of agents.")
      .def_property_readonly(
          "max_bounding_radius", &Scene::maxBoundingRadius,
          "The largest bounding radius of the agents' shapes (the roadmap's disc).")
      .def("__repr__", [](const Scene& s) {
        return "<mapf.Scene " + std::to_string(s.dimension) + "D, " +
               std::to_string(s.obstacles.size()) + " obstacles, " + std::to_string(s.numAgents()) +
               " agents: " + s.file + ">";
      });

  m.def(
      "read_scene", [](const py::object& path) { return roadmaps::readScene(pathText(path)); },
      "path"_a, R"doc(
Reads a scene file (YAML, or JSON with the same keys). Raises mapf.InputError with the file
and line of every malformed or inconsistent entry.
)doc");

  py::class_<Roadmap>(m, "Roadmap", R"doc(
A probabilistic roadmap built by mapf.build_roadmap: the graph, valid for a disc (sphere in
3D) of `radius`, the largest bounding radius of the scene's agents, and the build's facts.
)doc")
      .def_readonly("graph", &Roadmap::graph,
                    "The roadmap, a mapf.Graph (edge weight = Euclidean length).")
      .def_readonly("starts", &Roadmap::starts, "Per agent, its start vertex.")
      .def_readonly("goals", &Roadmap::goals, "Per agent, its goal vertex.")
      .def_readonly(
          "unreachable", &Roadmap::unreachable,
          "Agents whose goal is not reachable from their start on the roadmap (try more vertices).")
      .def_readonly("planner", &Roadmap::planner, "The OMPL planner that built it.")
      .def_readonly("planner_vertices", &Roadmap::plannerVertices,
                    "Vertices the planner made (before terminals).")
      .def_readonly("dropped_edges", &Roadmap::droppedEdges,
                    "LazyPRM edges found invalid and dropped.")
      .def_readonly("seconds", &Roadmap::seconds, "Construction time, terminals included.")
      .def_readonly("stopped_by_time", &Roadmap::stoppedByTime,
                    "Whether max_seconds stopped a build before the vertex count was reached.")
      .def_readonly("radius", &Roadmap::radius,
                    "The disc (sphere) radius the roadmap is valid for.")
      .def(
          "write_graphml",
          [](const Roadmap& r, const py::object& path) { writeGraphMl(pathText(path), *r.graph); },
          "path"_a, "Writes the roadmap as GraphML (as `mapf roadmap build -o`).")
      .def("__repr__", [](const Roadmap& r) {
        return "<mapf.Roadmap " + r.planner + ": " + std::to_string(r.graph->numVertices()) +
               " vertices, " + std::to_string(r.graph->numEdges() / 2) + " edges>";
      });

  m.def("build_roadmap", &buildRoadmapPy, "scene"_a, "planner"_a = "prm", "vertices"_a = 200,
        "time"_a = py::none(), "seed"_a = 1, "neighbors"_a = 10, "max_seconds"_a = 60.0, R"doc(
Builds one probabilistic roadmap (OMPL) for the scene, as `mapf roadmap build`:

planner: "prm" (default), "prmstar", "lazyprm" or "spars2".
vertices: planner vertices to build (default 200); deterministic for a seed (SPARS2 may
    stop earlier, once its sparse roadmap covers the space).
time: build for this many seconds instead of to `vertices` (not reproducible).
seed: OMPL's random seed (>= 1).
neighbors: each start and goal is joined to its `neighbors` nearest visible vertices.
max_seconds: safety stop of a build to a vertex count.

The roadmap is valid for a disc (sphere) of the agents' largest bounding radius; state
validity by FCL, motions by an exact swept-disc test. Raises mapf.InputError when an agent's
start or goal is not free for that disc. The GIL is released while it builds.
)doc");

  m.def("scene_problem", &sceneProblem, "scene"_a, "roadmap"_a, "agents"_a = py::none(), R"doc(
The MAPF problem of a scene on a roadmap (a mapf.Roadmap, a mapf.Graph, or a GraphML file's
path), as `mapf solve --scene S --roadmap G`: each agent's start and goal are the roadmap's
vertices at those points, its shape the scene's (discs and spheres as a radius), its speed
the scene's. `agents` keeps only the first ones. Raises mapf.InputError when the roadmap has
no vertex at a start or goal (build it from this scene).
)doc");

  m.def("validate_in_scene", &validateInScene, "scene"_a, "problem"_a, "plan"_a,
        "continuous"_a = false, R"doc(
mapf.validate, plus the check of every agent's own shape against the scene's obstacles and
bounds along its whole path (exact, continuous), as `mapf validate --scene`. Obstacle
contacts are added to the report's errors, e.g. "agent 2: touches obstacle 3 (box) at t in
[4.1, 4.6]".
)doc");
}

}  // namespace mapf::python
