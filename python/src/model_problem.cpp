// mapf.Rules, mapf.Agent and mapf.Problem: the MAPF problem of Stern et al. 2019 (a graph,
// agents each with a source and a target, the rules), and its constructors from arrays.
#include <cmath>
#include <stdexcept>

#include <mapf/io/shape_spec.hpp>
#include <mapf/model/grid.hpp>

#include "bindings.hpp"

namespace mapf::python {

using namespace pybind11::literals;

namespace {

// --- Rules ----------------------------------------------------------------------------------

ConflictSet forbidFrom(const py::handle& forbid) {
  if (py::isinstance<py::str>(forbid)) return ConflictSet::parse(forbid.cast<std::string>());
  std::string list;
  for (const py::handle item : forbid) {
    if (!py::isinstance<py::str>(item))
      throw std::invalid_argument(
          "forbid must be a list of conflict kind names or a comma-separated string");
    list += item.cast<std::string>() + ",";
  }
  return ConflictSet::parse(list);
}

std::vector<std::string> forbidNames(const Rules& r) {
  std::vector<std::string> out;
  for (ConflictKind k : r.forbidden.kinds()) out.push_back(conflictKindName(k));
  return out;
}

void setAtTarget(Rules& r, const std::string& s) {
  const auto v = parseAtTarget(s);
  if (!v) throw std::invalid_argument("at_target must be 'stay' or 'disappear', not '" + s + "'");
  r.atTarget = *v;
}

void setObjective(Rules& r, const std::string& s) {
  const auto v = parseObjective(s);
  if (!v)
    throw std::invalid_argument("objective must be 'soc', 'makespan' or 'fuel', not '" + s + "'");
  r.objective = *v;
}

std::string rulesRepr(const Rules& r) {
  return "mapf.Rules(forbid='" + r.forbidden.toString() + "', at_target='" +
         atTargetName(r.atTarget) + "', objective='" + objectiveName(r.objective) + "')";
}

// --- Agent ----------------------------------------------------------------------------------

void checkRadius(double r) {
  if (!(r >= 0) || !std::isfinite(r))
    throw std::invalid_argument("radius must be a finite number >= 0");
}

void checkSpeed(double s) {
  if (!(s > 0) || !std::isfinite(s))
    throw std::invalid_argument("speed must be a finite number > 0");
}

// Sets the shape as the tool's --shape does: the compact text, and the bounding radius.
void setShape(Agent& a, const std::optional<std::string>& shape) {
  if (!shape || shape->empty()) {
    a.shape.clear();
    a.radius = 0;
    return;
  }
  const ShapeSpec spec = parseShapeSpecText(*shape);
  a.shape = spec.text;
  a.radius = spec.boundingRadius;
}

Agent makeAgent(VertexId start, VertexId goal, double radius, double speed,
                const std::optional<std::string>& shape) {
  checkRadius(radius);
  checkSpeed(speed);
  if (shape && !shape->empty() && radius > 0)
    throw std::invalid_argument("give a radius or a shape, not both (a shape sets the radius)");
  Agent a;
  a.start = start;
  a.goal = goal;
  a.speed = speed;
  if (shape && !shape->empty())
    setShape(a, shape);
  else
    a.radius = radius;
  return a;
}

// Changes one agent: on a problem's agent the change is checked against the problem first.
template <typename Change>
void modify(AgentHandle& h, Change change) {
  Agent a = h.get();
  change(a);
  if (h.owner()) checkAgent(*h.owner(), a, "agent " + std::to_string(h.index()));
  h.get() = a;
}

std::string agentRepr(const Agent& a) {
  std::string s =
      "mapf.Agent(start=" + std::to_string(a.start) + ", goal=" + std::to_string(a.goal);
  if (!a.shape.empty())
    s += ", shape='" + a.shape + "'";
  else if (a.radius > 0)
    s += ", radius=" + py::repr(py::float_(a.radius)).cast<std::string>();
  if (a.speed != 1) s += ", speed=" + py::repr(py::float_(a.speed)).cast<std::string>();
  return s + ")";
}

bool sameAgent(const Agent& a, const Agent& b) {
  return a.start == b.start && a.goal == b.goal && a.radius == b.radius && a.speed == b.speed &&
         a.shape == b.shape;
}

// --- Problem --------------------------------------------------------------------------------

std::vector<Agent> agentValues(const py::handle& agents) {
  std::vector<Agent> out;
  for (const py::handle item : agents) {
    if (!py::isinstance<AgentHandle>(item))
      throw py::type_error("agents must be mapf.Agent objects");
    out.push_back(item.cast<const AgentHandle&>().get());
  }
  return out;
}

void setAgents(Problem& p, const py::object& agents) {
  Problem candidate = p;  // cheap: the graph is shared
  candidate.agents = agentValues(agents);
  checkAgents(candidate);
  p.agents = std::move(candidate.agents);
}

std::vector<AgentHandle> agentHandles(const std::shared_ptr<Problem>& p) {
  std::vector<AgentHandle> out;
  for (int i = 0; i < p->numAgents(); ++i) out.emplace_back(p, i);
  return out;
}

std::shared_ptr<Problem> problemOn(const py::object& graph, const py::object& agents,
                                   const std::optional<Rules>& rules) {
  Problem p;
  if (py::isinstance<Grid>(graph))
    p = makeGridProblem(graph.cast<std::shared_ptr<Grid>>(), {}, rules.value_or(Rules{}));
  else if (py::isinstance<Graph>(graph))
    p = makeGraphProblem(graph.cast<std::shared_ptr<Graph>>(), {}, rules.value_or(Rules{}));
  else
    throw py::type_error("graph must be a mapf.Grid or a mapf.Graph");
  setAgents(p, agents);
  return std::make_shared<Problem>(std::move(p));
}

// One agent per row of starts / goals (vertex ids), all with the same radius, shape, speed.
std::vector<Agent> agentsAt(const std::vector<VertexId>& starts, const std::vector<VertexId>& goals,
                            double radius, double speed, const std::optional<std::string>& shape) {
  if (starts.size() != goals.size())
    throw std::invalid_argument("starts and goals must have the same length (" +
                                std::to_string(starts.size()) + " starts, " +
                                std::to_string(goals.size()) + " goals)");
  std::vector<Agent> out;
  for (size_t i = 0; i < starts.size(); ++i)
    out.push_back(makeAgent(starts[i], goals[i], radius, speed, shape));
  return out;
}

// `what` names the argument ("starts"), `one` an entry of it ("start").
std::vector<VertexId> cellVertices(const Grid& grid, const py::object& cells,
                                   const std::string& what, const std::string& one) {
  const py::array_t<double> c = floatMatrix(cells, {2}, what);
  const std::vector<long long> xy = integers(c, what);
  std::vector<VertexId> out;
  for (size_t i = 0; i * 2 < xy.size(); ++i) {
    const long long x = xy[2 * i], y = xy[2 * i + 1];
    const std::string cell = "(" + std::to_string(x) + ", " + std::to_string(y) + ")";
    const std::string agent = "agent " + std::to_string(i) + ": " + one + " " + cell;
    if (!grid.map().inside(int(x), int(y)))
      throw std::invalid_argument(agent + " is outside the " + std::to_string(grid.map().width()) +
                                  "x" + std::to_string(grid.map().height()) + " grid");
    const VertexId v = grid.vertexAt(int(x), int(y));
    if (v == kNoVertex) throw std::invalid_argument(agent + " is a blocked cell");
    out.push_back(v);
  }
  return out;
}

std::vector<VertexId> vertexIds(const py::object& ids, const std::string& what) {
  std::vector<VertexId> out;
  for (long long v : integers(ids, what)) out.push_back(static_cast<VertexId>(v));
  return out;
}

std::shared_ptr<Problem> fromGrid(const py::object& cells, const py::object& starts,
                                  const py::object& goals, std::optional<int> neighborhood,
                                  double radius, const std::optional<std::string>& shape,
                                  double speed, const std::optional<Rules>& rules) {
  std::shared_ptr<Grid> grid;
  if (py::isinstance<Grid>(cells)) {
    grid = cells.cast<std::shared_ptr<Grid>>();
    if (neighborhood && *neighborhood != grid->neighborhood())
      throw std::invalid_argument("the grid is " + std::to_string(grid->neighborhood()) +
                                  "-neighbour; neighborhood=" + std::to_string(*neighborhood) +
                                  " does not apply");
  } else {
    grid = makeGrid(cells, neighborhood.value_or(4));
  }
  auto agents = agentsAt(cellVertices(*grid, starts, "starts", "start"),
                         cellVertices(*grid, goals, "goals", "goal"), radius, speed, shape);
  Problem p = makeGridProblem(grid, std::move(agents), rules.value_or(Rules{}));
  checkAgents(p);
  return std::make_shared<Problem>(std::move(p));
}

std::shared_ptr<Problem> fromRoadmap(const py::object& points, const py::object& edges,
                                     const py::object& starts, const py::object& goals,
                                     const py::object& weights, bool directed, double radius,
                                     const std::optional<std::string>& shape, double speed,
                                     const std::optional<Rules>& rules) {
  const auto graph = makeGraph(points, edges, weights, directed);
  auto agents =
      agentsAt(vertexIds(starts, "starts"), vertexIds(goals, "goals"), radius, speed, shape);
  Problem p = makeGraphProblem(graph, std::move(agents), rules.value_or(Rules{}));
  checkAgents(p);
  return std::make_shared<Problem>(std::move(p));
}

std::string problemRepr(const Problem& p) {
  std::string s = "<mapf.Problem " + std::to_string(p.numAgents()) + " agents on ";
  if (p.onGrid())
    s += "a " + std::to_string(p.grid->map().width()) + "x" +
         std::to_string(p.grid->map().height()) + " " + std::to_string(p.grid->neighborhood()) +
         "-neighbour grid";
  else
    s += "a " + std::to_string(p.g().dimension()) + "D roadmap of " +
         std::to_string(p.g().numVertices()) + " vertices";
  if (!p.mapName.empty()) s += " (" + p.mapName + ")";
  return s + ">";
}

}  // namespace

Agent& AgentHandle::get() {
  if (!owner_) return own_;
  if (index_ >= owner_->numAgents())
    throw py::index_error("agent " + std::to_string(index_) +
                          " is no longer in the problem (it has " +
                          std::to_string(owner_->numAgents()) + " agents)");
  return owner_->agents[index_];
}

const Agent& AgentHandle::get() const { return const_cast<AgentHandle*>(this)->get(); }

void checkAgent(const Problem& problem, const Agent& a, const std::string& what) {
  const Graph& g = problem.g();
  for (const auto& [v, name] : {std::pair{a.start, "start"}, std::pair{a.goal, "goal"}})
    if (!g.valid(v))
      throw std::invalid_argument(what + ": " + name + " " + std::to_string(v) +
                                  " is not a vertex of the graph (0.." +
                                  std::to_string(g.numVertices() - 1) + ")");
  checkRadius(a.radius);
  checkSpeed(a.speed);
  if (a.shape.empty()) return;
  const ShapeSpec spec = parseShapeSpecText(a.shape);
  if (spec.dimension != g.dimension())
    throw std::invalid_argument(what + ": a " + std::to_string(spec.dimension) + "D " + spec.type +
                                " does not fit this " + std::to_string(g.dimension()) + "D " +
                                (problem.onGrid() ? "grid map" : "roadmap"));
}

void checkAgents(const Problem& problem) {
  for (int i = 0; i < problem.numAgents(); ++i)
    checkAgent(problem, problem.agents[i], "agent " + std::to_string(i));
}

void bindProblem(py::module_& m) {
  py::class_<Rules>(m, "Rules", R"doc(
The assumptions of Stern et al. 2019 as settings.

forbid
    The forbidden conflict kinds, a list of names from "vertex", "edge", "following",
    "cycle", "swapping" (set it from a list or a comma-separated string). The set is closed
    under the paper's dominance: forbidding following forbids cycle and swapping, cycle
    forbids swapping, vertex forbids edge. Default: vertex, edge, swapping.
at_target
    "stay" (default: an agent at its target conflicts with any later visitor) or
    "disappear".
objective
    "soc" (sum of costs, default), "makespan" or "fuel" (non-wait moves; distance on
    weighted graphs).
)doc")
      .def(py::init([](const py::object& forbid, const std::string& atTarget,
                       const std::string& objective) {
             Rules r;
             if (!forbid.is_none()) r.forbidden = forbidFrom(forbid);
             setAtTarget(r, atTarget);
             setObjective(r, objective);
             return r;
           }),
           "forbid"_a = py::none(), "at_target"_a = "stay", "objective"_a = "soc",
           "Rules; forbid=None keeps the default (vertex, edge, swapping); forbid=[] forbids "
           "nothing.")
      .def_property(
          "forbid", &forbidNames,
          [](Rules& r, const py::object& f) { r.forbidden = forbidFrom(f); },
          "The forbidden conflict kinds (list of names; set from a list or \"vertex,swapping\").")
      .def_property(
          "at_target", [](const Rules& r) { return std::string(atTargetName(r.atTarget)); },
          &setAtTarget, "\"stay\" or \"disappear\".")
      .def_property(
          "objective", [](const Rules& r) { return std::string(objectiveName(r.objective)); },
          &setObjective, "\"soc\", \"makespan\" or \"fuel\".")
      .def(
          "forbids",
          [](const Rules& r, const std::string& kind) {
            const auto k = parseConflictKind(kind);
            if (!k)
              throw std::invalid_argument("unknown conflict kind '" + kind +
                                          "' (expected vertex, edge, following, cycle, swapping)");
            return r.forbidden.forbids(*k);
          },
          "kind"_a, "Whether the conflict kind (a name) is forbidden.")
      .def(
          "copy", [](const Rules& r) { return r; }, "A copy.")
      .def("__copy__", [](const Rules& r) { return r; })
      .def(
          "__deepcopy__", [](const Rules& r, const py::object&) { return r; }, "memo"_a)
      .def(
          "__eq__",
          [](const Rules& a, const Rules& b) {
            return a.forbidden == b.forbidden && a.atTarget == b.atTarget &&
                   a.objective == b.objective;
          },
          py::is_operator())
      .def("__repr__", &rulesRepr);

  py::class_<AgentHandle>(m, "Agent", R"doc(
An agent: its source (start) and target (goal) vertex, and its body and speed.

radius
    A disc (sphere in 3D) of this radius; 0 is a point agent (in continuous time two
    points keep a headway of one time unit, docs/model.md). Setting it makes the agent a
    disc (and clears any shape).
shape
    A large agent's shape in compact form, or None: "disc:R", "box:WxH[@YAW]",
    "polygon:X1,Y1;X2,Y2;..." in 2D; "sphere:R", "box:WxHxD[@YAW]", "capsule:RxL",
    "mesh:X1,Y1,Z1;..." in 3D (docs/shapes.md). Setting it also sets radius to the shape's
    bounding radius; setting None makes the agent a point.
speed
    Distance per unit time (continuous solvers); default 1.

The agents of problem.agents are the problem's own: changing one changes the problem (and is
checked against its graph). agent.copy() gives a detached value.
)doc")
      .def(py::init([](VertexId start, VertexId goal, double radius, double speed,
                       const std::optional<std::string>& shape) {
             return AgentHandle(makeAgent(start, goal, radius, speed, shape));
           }),
           "start"_a, "goal"_a, "radius"_a = 0.0, "speed"_a = 1.0, "shape"_a = py::none(),
           "An agent from its start and goal vertex ids (give a radius or a shape, not both).")
      .def_property(
          "start", [](const AgentHandle& h) { return h.get().start; },
          [](AgentHandle& h, VertexId v) { modify(h, [v](Agent& a) { a.start = v; }); },
          "The source vertex (the paper's s_i).")
      .def_property(
          "goal", [](const AgentHandle& h) { return h.get().goal; },
          [](AgentHandle& h, VertexId v) { modify(h, [v](Agent& a) { a.goal = v; }); },
          "The target vertex (the paper's t_i).")
      .def_property(
          "radius", [](const AgentHandle& h) { return h.get().radius; },
          [](AgentHandle& h, double r) {
            checkRadius(r);
            modify(h, [r](Agent& a) {
              a.radius = r;
              a.shape.clear();
            });
          },
          "The radius (the bounding radius when the agent has a shape); setting it clears the "
          "shape.")
      .def_property(
          "speed", [](const AgentHandle& h) { return h.get().speed; },
          [](AgentHandle& h, double s) {
            checkSpeed(s);
            modify(h, [s](Agent& a) { a.speed = s; });
          },
          "Distance per unit time.")
      .def_property(
          "shape",
          [](const AgentHandle& h) -> std::optional<std::string> {
            if (h.get().shape.empty()) return std::nullopt;
            return h.get().shape;
          },
          [](AgentHandle& h, const std::optional<std::string>& s) {
            modify(h, [&s](Agent& a) { setShape(a, s); });
          },
          "The shape in compact form (e.g. \"box:0.6x0.6\"), or None for a disc or a point.")
      .def_property_readonly(
          "is_large",
          [](const AgentHandle& h) { return h.get().radius > 0 || !h.get().shape.empty(); },
          "Whether the agent has a body (a radius > 0 or a shape).")
      .def(
          "copy", [](const AgentHandle& h) { return AgentHandle(h.get()); },
          "A detached copy (changing it changes no problem).")
      .def("__copy__", [](const AgentHandle& h) { return AgentHandle(h.get()); })
      .def(
          "__deepcopy__",
          [](const AgentHandle& h, const py::object&) { return AgentHandle(h.get()); }, "memo"_a)
      .def(
          "__eq__",
          [](const AgentHandle& a, const AgentHandle& b) { return sameAgent(a.get(), b.get()); },
          py::is_operator())
      .def("__repr__", [](const AgentHandle& h) { return agentRepr(h.get()); });

  py::class_<Problem, std::shared_ptr<Problem>>(m, "Problem", R"doc(
A MAPF problem (Stern et al. 2019): a graph (a Grid's or a roadmap's), agents each with a
source and a target, and the Rules.

Make one with the loaders (mapf.load_grid_problem, mapf.read_instance, ...), from arrays
(Problem.from_grid, Problem.from_roadmap), or from a Grid or Graph and a list of Agents.
Problems share their graph, so copy() is cheap.
)doc")
      .def(py::init(&problemOn), "graph"_a, "agents"_a = py::list(), "rules"_a = py::none(), R"doc(
A problem on a mapf.Grid or a mapf.Graph with a list of mapf.Agent (vertex ids) and Rules
(None: the defaults). Raises ValueError when an agent does not fit the graph.
)doc")
      .def_static("from_grid", &fromGrid, "grid"_a, "starts"_a, "goals"_a,
                  "neighborhood"_a = py::none(), "radius"_a = 0.0, "shape"_a = py::none(),
                  "speed"_a = 1.0, "rules"_a = py::none(), R"doc(
A grid problem from arrays.

grid: a 2D bool array indexed [y, x] (True = blocked), a list of MovingAI rows
    (".", "G", "S" passable, e.g. ["...", ".@.", "..."]), or a mapf.Grid.
starts, goals: (N, 2) arrays of cells (x, y) (x = column, y = row), one row per agent.
neighborhood: 4 (default), 8, 16 or 32 moves.
radius, shape, speed: every agent's body and speed (see mapf.Agent).
rules: mapf.Rules, or None for the defaults.
Raises ValueError for a start or goal outside the grid or on a blocked cell.
)doc")
      .def_static("from_roadmap", &fromRoadmap, "points"_a, "edges"_a, "starts"_a, "goals"_a,
                  "weights"_a = py::none(), "directed"_a = false, "radius"_a = 0.0,
                  "shape"_a = py::none(), "speed"_a = 1.0, "rules"_a = py::none(), R"doc(
A roadmap problem from arrays.

points: (V, 2) or (V, 3) vertex coordinates; edges: (E, 2) vertex ids, each edge added both
ways unless directed=True; weights: E numbers, or None for the Euclidean lengths.
starts, goals: N vertex ids each. radius, shape, speed, rules: as in from_grid.
)doc")
      .def_property("agents", &agentHandles, &setAgents, R"doc(
The agents, a list of mapf.Agent that belong to this problem (changing one changes the
problem). Assign a list of agents to replace them, e.g. problem.agents = problem.agents[:3].
)doc")
      .def_property_readonly("num_agents", &Problem::numAgents, "Number of agents.")
      .def_readwrite(
          "rules", &Problem::rules,
          "The problem's Rules (changing them changes the problem; assign a Rules to replace).")
      .def_property_readonly("on_grid", &Problem::onGrid, "Whether the graph is a grid's.")
      .def_property_readonly(
          "dimension", [](const Problem& p) { return p.g().dimension(); }, "2 or 3.")
      .def_property_readonly(
          "graph", [](const Problem& p) { return std::const_pointer_cast<Graph>(p.graph); },
          "The mapf.Graph.")
      .def_property_readonly(
          "grid", [](const Problem& p) { return std::const_pointer_cast<Grid>(p.grid); },
          "The mapf.Grid on grid problems, None on roadmaps.")
      .def_property_readonly(
          "vertices", [](const Problem& p) { return vertexPositions(p.g()); },
          "The vertices' coordinates, a (V, dimension) float array (cells' (x, y) on grids).")
      .def_readwrite("map_name", &Problem::mapName,
                     "The map's file name (for tables and messages).")
      .def_readwrite("scen_name", &Problem::scenName, "The scenario's or instance's name.")
      .def(
          "copy", [](const Problem& p) { return std::make_shared<Problem>(p); },
          "A copy with its own agents and rules (sharing the immutable graph).")
      .def("__copy__", [](const Problem& p) { return std::make_shared<Problem>(p); })
      .def(
          "__deepcopy__",
          [](const Problem& p, const py::object&) { return std::make_shared<Problem>(p); },
          "memo"_a)
      .def("__repr__", &problemRepr);
}

}  // namespace mapf::python
