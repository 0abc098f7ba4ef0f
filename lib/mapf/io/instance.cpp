#include <mapf/io/instance.hpp>

#include <cmath>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include <mapf/io/graphml.hpp>
#include <mapf/io/grid_problem.hpp>
#include <mapf/io/json.hpp>
#include <mapf/io/shape_spec.hpp>
#include <mapf/io/vertex_lookup.hpp>
#include <mapf/util/input_error.hpp>

namespace mapf {

namespace {

namespace fs = std::filesystem;
using json::Value;

std::string baseName(const std::string& path) { return fs::path(path).filename().string(); }

/// `ref` as written in the instance, resolved against the instance file's directory.
std::string resolvePath(const std::string& instancePath, const std::string& ref) {
  const fs::path p(ref);
  if (p.is_absolute()) return ref;
  return (fs::path(instancePath).parent_path() / p).lexically_normal().string();
}

/// "[40, 3]" for messages, as the position was written.
std::string positionText(const Value& v) {
  if (!v.isArray()) return json::write(v);
  std::string s = "[";
  for (size_t i = 0; i < v.items().size(); ++i)
    s += (i ? ", " : "") + json::write(v.items()[i]);
  return s + "]";
}

/// What an agent's fields are read against.
struct Context {
  json::Source src;
  const Grid* grid = nullptr;  // null on roadmaps
  const Graph* graph = nullptr;
  std::optional<VertexLookup> lookup;  // roadmaps only
};

VertexId gridPosition(const Context& ctx, const Value& v, const std::string& what) {
  if (v.isNumber())
    ctx.src.fail(v, what + " " + positionText(v) + ": on a grid map give the cell as [x, y]");
  if (!v.isArray() || v.items().size() != 2)
    ctx.src.fail(v, what + " must be a cell [x, y], not " + positionText(v));
  const int x = ctx.src.integer(v.items()[0], what + " x");
  const int y = ctx.src.integer(v.items()[1], what + " y");
  const GridMap& map = ctx.grid->map();
  if (!map.inside(x, y))
    ctx.src.fail(v, what + " " + positionText(v) + " is outside the map (" +
                        std::to_string(map.width()) + " x " + std::to_string(map.height()) + ")");
  if (map.blocked(x, y)) ctx.src.fail(v, what + " " + positionText(v) + " is a blocked cell");
  return ctx.grid->vertexAt(x, y);
}

VertexId roadmapPosition(const Context& ctx, const Value& v, const std::string& what) {
  const Graph& g = *ctx.graph;
  if (v.isNumber()) {
    const int id = ctx.src.integer(v, what + " vertex id");
    if (!g.valid(id))
      ctx.src.fail(v, what + " vertex " + std::to_string(id) + " is not in the roadmap (it has " +
                          std::to_string(g.numVertices()) + " vertices)");
    return id;
  }
  const size_t dim = static_cast<size_t>(g.dimension());
  if (!v.isArray() || v.items().size() != dim)
    ctx.src.fail(v, what + " must be a vertex id or its coordinates " +
                        (dim == 3 ? std::string("[x, y, z]") : std::string("[x, y]")) + ", not " +
                        positionText(v));
  Point p;
  p.x = ctx.src.number(v.items()[0], what + " x");
  p.y = ctx.src.number(v.items()[1], what + " y");
  if (dim == 3) p.z = ctx.src.number(v.items()[2], what + " z");
  bool ambiguous = false;
  const VertexId id = ctx.lookup->find(p, &ambiguous);
  if (id == kNoVertex)
    ctx.src.fail(v, what + " " + positionText(v) + " is not the position of any roadmap vertex");
  if (ambiguous)
    ctx.src.fail(v, what + " " + positionText(v) + ": several vertices are there; give the vertex id");
  return id;
}

VertexId position(const Context& ctx, const Value& v, const std::string& what) {
  return ctx.grid ? gridPosition(ctx, v, what) : roadmapPosition(ctx, v, what);
}

// One entry per agent key: adding a key to the format is one line here (and its reader).
using FieldReader = void (*)(const Context&, const Value&, const std::string& who, Agent&);
struct AgentField {
  const char* key;
  bool required;
  FieldReader read;
};

void readStart(const Context& c, const Value& v, const std::string& who, Agent& a) {
  a.start = position(c, v, who + ": start");
}
void readGoal(const Context& c, const Value& v, const std::string& who, Agent& a) {
  a.goal = position(c, v, who + ": goal");
}
void readRadius(const Context& c, const Value& v, const std::string& who, Agent& a) {
  a.radius = c.src.number(v, who + ": radius");
  if (a.radius < 0) c.src.fail(v, who + ": radius must not be negative");
}
void readSpeed(const Context& c, const Value& v, const std::string& who, Agent& a) {
  a.speed = c.src.number(v, who + ": speed");
  if (!(a.speed > 0)) c.src.fail(v, who + ": speed must be positive");
}

// A large agent: the shape's compact text, and its bounding radius as the agent's radius.
void readShape(const Context& c, const Value& v, const std::string& who, Agent& a) {
  const ShapeSpec spec = readShapeSpecJson(v, c.src, who + ": shape");
  const int dim = c.graph->dimension();
  if (spec.dimension != dim)
    c.src.fail(v, who + ": shape: a " + std::to_string(spec.dimension) + "D " + spec.type +
                      " on a " + std::to_string(dim) + "D " + (c.grid ? "grid map" : "roadmap") +
                      (dim == 3 ? " (use sphere, box [w, h, d], capsule or mesh)"
                                : " (use disc, box [w, h] or polygon)"));
  a.shape = spec.text;
  a.radius = spec.boundingRadius;
}

const AgentField kAgentFields[] = {
    {"start", true, readStart},
    {"goal", true, readGoal},
    {"radius", false, readRadius},
    {"speed", false, readSpeed},
    {"shape", false, readShape},
};

std::vector<Agent> readAgents(const Context& ctx, const Value& list) {
  ctx.src.expect(list, json::Type::Array, "\"agents\"");
  if (list.items().empty()) ctx.src.fail(list, "\"agents\" is empty");
  std::vector<Agent> agents;
  for (const Value& entry : list.items()) {
    const std::string who = "agent " + std::to_string(agents.size());
    json::ObjectReader r(ctx.src, entry, who);
    Agent a;
    for (const AgentField& f : kAgentFields) {
      const Value* v = f.required ? &r.required(f.key) : r.optional(f.key);
      if (v) f.read(ctx, *v, who, a);
    }
    r.finish();
    if (!a.shape.empty() && entry.find("radius"))
      ctx.src.fail(*entry.find("radius"), who + ": give \"radius\" (a disc) or \"shape\", not both"
                                          " (a shaped agent's radius is its bounding radius)");
    agents.push_back(a);
  }
  return agents;
}

ConflictSet readForbidden(const json::Source& src, const Value& v) {
  if (v.isString()) {
    try {
      return ConflictSet::parse(v.asString());
    } catch (const std::invalid_argument& e) {
      src.fail(v, std::string("rules.forbid: ") + e.what());
    }
  }
  src.expect(v, json::Type::Array, "rules.forbid");
  std::vector<ConflictKind> kinds;
  for (const Value& item : v.items()) {
    const std::string& name = src.string(item, "rules.forbid item");
    const auto k = parseConflictKind(name);
    if (!k)
      src.fail(item, "rules.forbid: unknown conflict kind \"" + name +
                         "\" (expected vertex, edge, following, cycle, swapping)");
    kinds.push_back(*k);
  }
  return ConflictSet::of(kinds);
}

Rules readRules(const json::Source& src, const Value& v) {
  Rules rules;
  json::ObjectReader r(src, v, "\"rules\"");
  if (const Value* f = r.optional("forbid")) rules.forbidden = readForbidden(src, *f);
  if (const Value* a = r.optional("at_target")) {
    const auto at = parseAtTarget(src.string(*a, "rules.at_target"));
    if (!at) src.fail(*a, "rules.at_target must be \"stay\" or \"disappear\", not " + json::write(*a));
    rules.atTarget = *at;
  }
  if (const Value* o = r.optional("objective")) {
    const auto obj = parseObjective(src.string(*o, "rules.objective"));
    if (!obj)
      src.fail(*o, "rules.objective must be \"soc\", \"makespan\" or \"fuel\", not " + json::write(*o));
    rules.objective = *obj;
  }
  r.finish();
  return rules;
}

/// "edge_weights": "file" (the GraphML's weights; the default) or "length" (Euclidean).
EdgeWeights readEdgeWeights(const json::Source& src, const Value* v) {
  if (!v) return EdgeWeights::FromFile;
  const std::string& s = src.string(*v, "\"edge_weights\"");
  if (s == "file") return EdgeWeights::FromFile;
  if (s == "length") return EdgeWeights::Euclidean;
  src.fail(*v, "\"edge_weights\" must be \"file\" or \"length\", not " + json::write(*v));
}

/// The file a "map"/"roadmap" value names, which must exist.
std::string referencedFile(const json::Source& src, const std::string& instancePath, const Value& v,
                           const std::string& key) {
  const std::string path = resolvePath(instancePath, src.string(v, "\"" + key + "\""));
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) src.fail(v, "cannot open " + key + " file '" + path + "'");
  return path;
}

}  // namespace

Problem readInstance(const std::string& path) {
  const Value doc = json::parseFile(path);
  Context ctx;
  ctx.src.file = path;
  json::ObjectReader top(ctx.src, doc, "the instance");
  const Value* name = top.optional("name");
  if (name) ctx.src.string(*name, "\"name\"");
  const Value* map = top.optional("map");
  const Value* roadmap = top.optional("roadmap");
  const Value* neighborhood = top.optional("neighborhood");
  const Value* edgeWeights = top.optional("edge_weights");
  const Value& agentList = top.required("agents");
  const Value* rulesValue = top.optional("rules");
  top.finish();

  if (map && roadmap) ctx.src.fail(*roadmap, "give either \"map\" or \"roadmap\", not both");
  if (!map && !roadmap) ctx.src.fail(doc, "the instance needs a \"map\" or a \"roadmap\"");

  std::shared_ptr<const Grid> grid;
  std::shared_ptr<const Graph> graph;
  if (map) {
    int k = 4;
    if (neighborhood) {
      k = ctx.src.integer(*neighborhood, "\"neighborhood\"");
      if (!validNeighborhood(k))
        ctx.src.fail(*neighborhood, "\"neighborhood\" must be 4, 8, 16 or 32, not " + std::to_string(k));
    }
    if (edgeWeights) ctx.src.fail(*edgeWeights, "\"edge_weights\" applies to roadmaps only");
    grid = loadGrid(referencedFile(ctx.src, path, *map, "map"), k);
    ctx.grid = grid.get();
    ctx.graph = &grid->graph();
  } else {
    if (neighborhood) ctx.src.fail(*neighborhood, "\"neighborhood\" applies to grid maps only");
    const std::string file = referencedFile(ctx.src, path, *roadmap, "roadmap");
    graph = std::make_shared<const Graph>(readGraphMl(file, readEdgeWeights(ctx.src, edgeWeights)));
    ctx.graph = graph.get();
    ctx.lookup.emplace(*graph);
  }

  std::vector<Agent> agents = readAgents(ctx, agentList);
  const Rules rules = rulesValue ? readRules(ctx.src, *rulesValue) : Rules{};
  Problem p = grid ? makeGridProblem(grid, std::move(agents), rules)
                   : makeGraphProblem(graph, std::move(agents), rules);
  if (!grid) p.mapName = baseName(roadmap->asString());
  p.scenName = name ? name->asString() : baseName(path);
  return p;
}

}  // namespace mapf
