#include <mapf/io/plan_io.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <mapf/io/ccbs_xml.hpp>
#include <mapf/io/free_space_vertices.hpp>
#include <mapf/io/json.hpp>
#include <mapf/io/output_file.hpp>
#include <mapf/io/text_util.hpp>
#include <mapf/io/vertex_lookup.hpp>
#include <mapf/util/input_error.hpp>

namespace mapf {

namespace {

using json::Value;

/// Turns positions written in a plan file into vertices of the problem's graph; returns an
/// error message (empty when fine) so each format can attach its own file:line.
///
/// A position that is well written but not on the graph (a blocked or outside cell, a point
/// where no roadmap vertex is, a vertex id the graph does not have) makes the plan invalid,
/// not the file malformed: when the reader is given a list for them (`offGraph`), each is
/// recorded there as "FILE:LINE: agent i, step k: why" and its waypoint gets kNoVertex.
/// Why a position is not a vertex: malformed, or well written but off the graph.
struct PositionError {
  std::string text;       // empty when the position is fine
  bool offGraph = false;  // a blocked or outside cell, a point where no vertex is
  void set(std::string why, bool off) {
    text = std::move(why);
    offGraph = off;
  }
};

class PositionResolver {
 public:
  PositionResolver(const Problem& p, std::vector<std::string>* offGraph) : problem_(p), offGraph_(offGraph) {
    if (!p.onGrid()) lookup_.emplace(p.g());
  }
  /// In free space: every position written is a vertex of `freeSpace` (it has no "off the
  /// graph"), and a waypoint that names only a vertex id is recorded, not resolved.
  PositionResolver(const Problem& p, FreeSpaceVertices& freeSpace, int& vertexIdLine)
      : problem_(p), offGraph_(nullptr), freeSpace_(&freeSpace), vertexIdLine_(&vertexIdLine) {}

  bool inFreeSpace() const { return freeSpace_ != nullptr; }
  /// Free space: notes that `line` names a vertex by its id alone (the first such line).
  void recordVertexId(int line) const {
    if (*vertexIdLine_ == 0) *vertexIdLine_ = line;
  }

  /// Records an off-graph position when a list was given; false when it must be an error.
  bool recordOffGraph(const std::string& file, int line, const std::string& what) const {
    if (!offGraph_) return false;
    offGraph_->push_back(InputError(file, line, what).what());
    return true;
  }

  VertexId cell(double x, double y, PositionError& error) const {
    const GridMap& map = problem_.grid->map();
    if (std::floor(x) != x || std::floor(y) != y) {
      error.set("(" + json::formatNumber(x) + ", " + json::formatNumber(y) + ") is not a cell (x and y must be integers)",
                false);
      return kNoVertex;
    }
    if (x < 0 || y < 0 || x >= map.width() || y >= map.height()) {
      error.set("cell (" + json::formatNumber(x) + ", " + json::formatNumber(y) + ") is outside the map (" +
                    std::to_string(map.width()) + " x " + std::to_string(map.height()) + ")",
                true);
      return kNoVertex;
    }
    const VertexId v = problem_.grid->vertexAt(static_cast<int>(x), static_cast<int>(y));
    if (v == kNoVertex)
      error.set("cell (" + json::formatNumber(x) + ", " + json::formatNumber(y) + ") is blocked", true);
    return v;
  }

  VertexId point(const Point& p, PositionError& error) const {
    bool ambiguous = false;
    const VertexId v = lookup_->find(p, &ambiguous);
    if (v == kNoVertex)
      error.set(pointText(p, problem_.g().dimension()) + " is not the position of any roadmap vertex", true);
    else if (ambiguous)
      error.set(pointText(p, problem_.g().dimension()) + " is the position of several vertices; give \"v\"", false);
    return v;
  }

  /// Whether vertex v is at x, y (and z).
  bool isAt(VertexId v, double x, double y, double z) const {
    if (problem_.onGrid()) {
      const Cell c = problem_.grid->cellOf(v);
      return c.x == x && c.y == y;
    }
    const Point& p = problem_.g().position(v);
    return VertexLookup::sameCoordinate(p.x, x) && VertexLookup::sameCoordinate(p.y, y) &&
           VertexLookup::sameCoordinate(p.z, z);
  }

  std::string positionText(VertexId v) const {
    if (problem_.onGrid()) {
      const Cell c = problem_.grid->cellOf(v);
      return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
    }
    return pointText(problem_.g().position(v), problem_.g().dimension());
  }

  /// A position given as x, y (and z on 3D roadmaps).
  VertexId position(double x, double y, double z, PositionError& error) const {
    if (freeSpace_) return freeSpace_->at(Point{x, y, z});
    return problem_.onGrid() ? cell(x, y, error) : point(Point{x, y, z}, error);
  }

 private:
  const Problem& problem_;
  std::vector<std::string>* offGraph_;
  std::optional<VertexLookup> lookup_;
  FreeSpaceVertices* freeSpace_ = nullptr;
  int* vertexIdLine_ = nullptr;
};

// ---------------------------------------------------------------------------------------
// JSON plan

/// One waypoint {"t", "x", "y"[, "z"], "v"}. Plans hold very many of them, so the members
/// are scanned directly and messages are only built on failure.
Waypoint readWaypoint(const json::Source& src, const Problem& problem,
                      const PositionResolver& resolver, const Value& entry, int agent, size_t step) {
  const auto what = [&] { return "agent " + std::to_string(agent) + ", step " + std::to_string(step); };
  if (!entry.isObject()) src.expect(entry, json::Type::Object, what());
  const bool hasZ = !problem.onGrid() && problem.g().dimension() == 3;
  const Value *t = nullptr, *x = nullptr, *y = nullptr, *z = nullptr, *v = nullptr;
  for (const json::Member& m : entry.members()) {
    const std::string& k = m.first;
    if (k == "t") t = &m.second;
    else if (k == "x") x = &m.second;
    else if (k == "y") y = &m.second;
    else if (k == "v") v = &m.second;
    else if (k == "z" && hasZ) z = &m.second;
    else
      src.fail(m.second, "unknown key \"" + k + "\" in " + what() + " (known keys: \"t\", \"x\", \"y\", " +
                             (hasZ ? "\"z\", " : "") + "\"v\")");
  }
  const auto number = [&](const Value* val, const char* name) {
    return val->isNumber() ? val->asNumber() : src.number(*val, what() + ": " + name);
  };
  if (!t) src.fail(entry, what() + " has no \"t\"");
  Waypoint w;
  w.t = number(t, "t");
  VertexId fromId = kNoVertex;
  if (v) {
    fromId = v->isInteger() && std::fabs(v->asNumber()) < 2e9 ? static_cast<VertexId>(v->asNumber())
                                                             : src.integer(*v, what() + ": v");
    if (!resolver.inFreeSpace() && !problem.g().valid(fromId)) {
      const std::string why = what() + ": vertex " + std::to_string(fromId) + " is not in the graph (it has " +
                              std::to_string(problem.g().numVertices()) + " vertices)";
      if (!resolver.recordOffGraph(src.file, v->line(), why)) src.fail(*v, why);
      w.v = kNoVertex;
      return w;
    }
  }
  if (!x && !y) {
    if (!v) src.fail(entry, what() + " needs a position: \"x\", \"y\" or \"v\"");
    if (resolver.inFreeSpace()) resolver.recordVertexId(v->line());  // no graph to find it in
    w.v = resolver.inFreeSpace() ? kNoVertex : fromId;
    return w;
  }
  if (!x || !y) src.fail(entry, what() + " has only one of \"x\" and \"y\"");
  const double px = number(x, "x");
  const double py = number(y, "y");
  const double pz = z ? number(z, "z") : 0.0;
  // Both given: they must agree (and v settles coincident roadmap vertices). In free space
  // the ids are those of a roadmap not given, and the coordinates are the position.
  if (v && !resolver.inFreeSpace()) {
    if (!resolver.isAt(fromId, px, py, pz))
      src.fail(*v, what() + ": vertex " + std::to_string(fromId) + " is at " +
                       resolver.positionText(fromId) + ", not at x, y");
    w.v = fromId;
    return w;
  }
  PositionError error;
  w.v = resolver.position(px, py, pz, error);
  if (w.v == kNoVertex || !error.text.empty()) {
    const std::string why = what() + ": " + error.text;
    if (!(error.offGraph && resolver.recordOffGraph(src.file, x->line(), why))) src.fail(*x, why);
    w.v = kNoVertex;
  }
  return w;
}

TimedPath readJsonPath(const json::Source& src, const Problem& problem,
                       const PositionResolver& resolver, const Value& list, int agent) {
  const std::string who = "agent " + std::to_string(agent);
  src.expect(list, json::Type::Array, who + ": \"path\"");
  if (list.items().empty()) src.fail(list, who + ": the path is empty");
  TimedPath path;
  path.reserve(list.items().size());
  for (const Value& entry : list.items()) {
    const Waypoint w = readWaypoint(src, problem, resolver, entry, agent, path.size());
    const Value& tv = *entry.find("t");
    if (path.empty() && w.t != 0)
      src.fail(tv, who + ", step 0: the path must start at t = 0, not " + json::formatNumber(w.t));
    // Equal times are allowed: a move along a zero-length edge (coincident roadmap vertices
    // exist in Continuous-CBS's data) takes no time; the validator judges the motion.
    if (!path.empty() && w.t < path.back().t)
      src.fail(tv, who + ", step " + std::to_string(path.size()) + ": t = " + json::formatNumber(w.t) +
                       " comes before t = " + json::formatNumber(path.back().t));
    path.push_back(w);
  }
  return path;
}

Plan readJsonPlan(const std::string& text, const std::string& file, const Problem& problem,
                  const PositionResolver& resolver) {
  const json::Source src{file};
  const Value doc = json::parse(text, file);
  src.expect(doc, json::Type::Object, "the plan");
  // Other top-level keys (costs, solver name, ...) are annotations and are not read.
  const Value* agents = doc.find("agents");
  if (!agents) src.fail(doc, "the plan has no \"agents\"");
  src.expect(*agents, json::Type::Array, "\"agents\"");
  const int n = problem.numAgents();
  std::vector<std::optional<TimedPath>> paths(n);
  std::vector<int> firstLine(n, 0);
  for (const Value& entry : agents->items()) {
    json::ObjectReader r(src, entry, "agent entry");
    const Value& idValue = r.required("id");
    const int id = src.integer(idValue, "agent id");
    if (id < 0 || id >= n)
      src.fail(idValue, "agent " + std::to_string(id) + " is not an agent of the problem (it has " +
                            std::to_string(n) + ")");
    if (paths[id])
      src.fail(idValue, "agent " + std::to_string(id) + " appears twice (first on line " +
                            std::to_string(firstLine[id]) + ")");
    firstLine[id] = idValue.line();
    paths[id] = readJsonPath(src, problem, resolver, r.required("path"), id);
    r.finish();
  }
  Plan plan;
  for (int i = 0; i < n; ++i) {
    if (!paths[i]) src.fail(*agents, "agent " + std::to_string(i) + " has no path in the plan");
    plan.paths.push_back(std::move(*paths[i]));
  }
  return plan;
}

// ---------------------------------------------------------------------------------------
// LaCAM text plan

/// Reads "(x,y),(x,y),...," after the "t:" of one step line.
std::vector<VertexId> readLacamStep(const std::string& file, int lineNo, const std::string& body,
                                    const PositionResolver& resolver, int numAgents, size_t stepIndex) {
  std::vector<VertexId> step;
  size_t pos = 0;
  auto fail = [&](const std::string& msg) -> void { throw InputError(file, lineNo, msg); };
  auto skipBlanks = [&] {
    while (pos < body.size() && (body[pos] == ' ' || body[pos] == '\t')) ++pos;
  };
  auto number = [&](char end) {
    const size_t stop = body.find(end, pos);
    if (stop == std::string::npos) fail("expected '" + std::string(1, end) + "' in a position");
    const std::string text = trimBlanks(body.substr(pos, stop - pos));
    pos = stop + 1;
    const auto d = parseFiniteNumber(text);
    if (!d) fail("'" + text + "' is not a number");
    return *d;
  };
  while (true) {
    skipBlanks();
    if (pos >= body.size()) break;
    if (body[pos] != '(') fail("expected '(' to start a position, got '" + body.substr(pos, 1) + "'");
    ++pos;
    const double x = number(',');
    const double y = number(')');
    if (static_cast<int>(step.size()) >= numAgents)
      fail("more positions than the problem's " + std::to_string(numAgents) + " agents");
    PositionError error;
    VertexId v = resolver.position(x, y, 0, error);
    if (v == kNoVertex || !error.text.empty()) {
      const std::string agent = "agent " + std::to_string(step.size());
      if (!(error.offGraph &&
            resolver.recordOffGraph(file, lineNo, agent + ", step " + std::to_string(stepIndex) + ": " + error.text)))
        fail(agent + ": " + error.text);
      v = kNoVertex;
    }
    step.push_back(v);
    skipBlanks();
    if (pos < body.size()) {
      if (body[pos] != ',') fail("expected ',' between positions");
      ++pos;
    }
  }
  if (static_cast<int>(step.size()) != numAgents)
    fail(std::to_string(step.size()) + " positions for the problem's " + std::to_string(numAgents) +
         " agents");
  return step;
}

/// "12:(..." : a step line (pypibt writes them without any header or "solution=").
bool looksLikeStepLine(const std::string& line) {
  size_t i = 0;
  while (i < line.size() && line[i] >= '0' && line[i] <= '9') ++i;
  return i > 0 && i < line.size() && line[i] == ':';
}

// The text format has one position per agent at every step, so a writer pads a path that
// ended early with its last position. Under disappear-at-target that padding is not presence:
// an agent whose path ends with a run at its target is gone after the run's first step.
void dropPaddingAtTargets(const Problem& problem, DiscretePlan& plan) {
  for (size_t i = 0; i < plan.paths.size(); ++i) {
    DiscretePath& p = plan.paths[i];
    const VertexId goal = problem.agents[i].goal;
    while (p.size() >= 2 && p.back() == goal && p[p.size() - 2] == goal) p.pop_back();
  }
}

Plan readLacamPlan(const std::string& text, const std::string& file, const Problem& problem,
                   const PositionResolver& resolver) {
  const int n = problem.numAgents();
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  bool inSolution = false;
  std::vector<std::vector<VertexId>> steps;
  while (std::getline(in, line)) {
    ++lineNo;
    line = trimBlanks(line);
    if (line.empty()) continue;
    if (!inSolution && looksLikeStepLine(line)) inSolution = true;  // pypibt: no header at all
    if (!inSolution) {
      const auto eq = line.find('=');
      if (eq == std::string::npos)
        throw InputError(file, lineNo, "expected a key=value header line or 'solution=', got '" + line + "'");
      const std::string key = trimBlanks(line.substr(0, eq));
      const std::string value = trimBlanks(line.substr(eq + 1));
      if (key == "solution") {
        inSolution = true;
      } else if (key == "agents" && value != std::to_string(n)) {
        throw InputError(file, lineNo, "the plan is for agents=" + value + " but the problem has " +
                                           std::to_string(n));
      } else if (key == "solved" && value == "0") {
        throw InputError(file, lineNo, "the plan says solved=0: it holds no solution");
      }
      continue;
    }
    const auto colon = line.find(':');
    const std::string stepText = colon == std::string::npos ? "" : trimBlanks(line.substr(0, colon));
    const std::string expected = std::to_string(steps.size());
    if (colon == std::string::npos || stepText != expected)
      throw InputError(file, lineNo, "expected step line '" + expected + ":(x,y),...', got '" + line + "'");
    steps.push_back(readLacamStep(file, lineNo, line.substr(colon + 1), resolver, n, steps.size()));
  }
  if (!inSolution) throw InputError(file, lineNo, "no 'solution=' line");
  if (steps.empty()) throw InputError(file, lineNo, "no time steps after 'solution='");
  DiscretePlan plan;
  plan.paths.assign(n, {});
  for (const auto& step : steps)
    for (int i = 0; i < n; ++i) plan.paths[i].push_back(step[i]);
  if (problem.rules.atTarget == AtTarget::Disappear) dropPaddingAtTargets(problem, plan);
  return toTimedPlan(plan);
}

// ---------------------------------------------------------------------------------------
// Writers

std::string waypointText(const Problem& problem, const Waypoint& w) {
  const Graph& g = problem.g();
  if (!g.valid(w.v)) throw std::invalid_argument("plan holds a waypoint without a valid vertex");
  std::string s = "{\"t\": " + json::formatNumber(w.t);
  if (problem.onGrid()) {
    const Cell c = problem.grid->cellOf(w.v);
    return s + ", \"x\": " + std::to_string(c.x) + ", \"y\": " + std::to_string(c.y) + "}";
  }
  const Point& p = g.position(w.v);
  s += ", \"x\": " + json::formatNumber(p.x) + ", \"y\": " + json::formatNumber(p.y);
  if (g.dimension() == 3) s += ", \"z\": " + json::formatNumber(p.z);
  return s + ", \"v\": " + std::to_string(w.v) + "}";
}

}  // namespace

Plan readPlan(const std::string& path, const Problem& problem) { return readPlan(path, problem, nullptr); }

namespace {

enum class PlanFormat { Json, Lacam, CcbsLog };

// The format by the file's first character: '{' JSON, '<' XML (a Continuous-CBS log), else text.
PlanFormat planFormat(const std::string& path, const std::string& text) {
  size_t first = 0;
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) first = 3;  // byte order mark
  first = text.find_first_not_of(" \t\r\n", first);
  if (first == std::string::npos) throw InputError(path, 0, "the plan file is empty");
  return text[first] == '{' ? PlanFormat::Json : text[first] == '<' ? PlanFormat::CcbsLog : PlanFormat::Lacam;
}

}  // namespace

Plan readPlan(const std::string& path, const Problem& problem, std::vector<std::string>* offGraph) {
  const std::string text = json::readTextFile(path);
  const PositionResolver resolver(problem, offGraph);
  switch (planFormat(path, text)) {
    case PlanFormat::Json: return readJsonPlan(text, path, problem, resolver);
    case PlanFormat::Lacam: return readLacamPlan(text, path, problem, resolver);
    case PlanFormat::CcbsLog: break;
  }
  return readCcbsLog(path, problem, offGraph).plan;
}

FreeSpacePlan readFreeSpacePlan(const std::string& path, const Problem& problem) {
  const std::string text = json::readTextFile(path);
  FreeSpaceVertices vertices(problem.g());
  FreeSpacePlan out;
  const PositionResolver resolver(problem, vertices, out.vertexIdLine);
  switch (planFormat(path, text)) {
    case PlanFormat::Json: out.plan = readJsonPlan(text, path, problem, resolver); break;
    case PlanFormat::Lacam: out.plan = readLacamPlan(text, path, problem, resolver); break;
    case PlanFormat::CcbsLog:  // Continuous-CBS's (i, j) are a roadmap node's x, y
      out.plan = readCcbsLog(path, problem, [&](double i, double j) { return vertices.at(Point{i, j, 0}); },
                             nullptr)
                     .plan;
      break;
  }
  out.graph = vertices.motionGraph(out.plan);
  return out;
}

std::string jsonPlanText(const Problem& problem, const Plan& plan) {
  if (static_cast<int>(plan.paths.size()) != problem.numAgents())
    throw std::invalid_argument("plan has " + std::to_string(plan.paths.size()) + " paths for " +
                                std::to_string(problem.numAgents()) + " agents");
  // One agent per line: readable, and far smaller than one waypoint per line.
  std::string out = "{\"agents\": [";
  for (size_t i = 0; i < plan.paths.size(); ++i) {
    out += i ? ",\n  " : "\n  ";
    out += "{\"id\": " + std::to_string(i) + ", \"path\": [";
    for (size_t k = 0; k < plan.paths[i].size(); ++k) {
      if (k) out += ", ";
      out += waypointText(problem, plan.paths[i][k]);
    }
    out += "]}";
  }
  out += "\n]}\n";
  return out;
}

void writeJsonPlan(const std::string& path, const Problem& problem, const Plan& plan) {
  writeOutputFile(path, jsonPlanText(problem, plan));
}

std::string lacamPlanText(const Problem& problem, const DiscretePlan& plan,
                    const std::string& solverName, double compTimeMs) {
  if (!problem.onGrid()) throw std::invalid_argument("the LaCAM plan format is for grid maps only");
  if (static_cast<int>(plan.paths.size()) != problem.numAgents())
    throw std::invalid_argument("plan has " + std::to_string(plan.paths.size()) + " paths for " +
                                std::to_string(problem.numAgents()) + " agents");
  size_t steps = 0;
  for (const DiscretePath& p : plan.paths) {
    if (p.empty()) throw std::invalid_argument("plan holds an empty path");
    steps = std::max(steps, p.size());
  }
  std::vector<VertexId> goals;
  for (const Agent& a : problem.agents) goals.push_back(a.goal);
  const PlanCosts costs = discreteCosts(plan, goals);
  std::ostringstream out;
  out << "agents=" << problem.numAgents() << "\n"
      << "map_file=" << problem.mapName << "\n"
      << "solver=" << solverName << "\n"
      << "solved=1\n"
      << "soc=" << json::formatNumber(costs.soc) << "\n"
      << "makespan=" << json::formatNumber(costs.makespan) << "\n"
      << "comp_time=" << json::formatNumber(compTimeMs) << "\n"
      << "solution=\n";
  for (size_t t = 0; t < steps; ++t) {
    out << t << ":";
    for (const DiscretePath& p : plan.paths) {
      const VertexId v = p[std::min(t, p.size() - 1)];  // stay at the last position
      if (!problem.g().valid(v)) throw std::invalid_argument("plan holds an invalid vertex");
      const Cell c = problem.grid->cellOf(v);
      out << "(" << c.x << "," << c.y << "),";
    }
    out << "\n";
  }
  return out.str();
}

void writeLacamPlan(const std::string& path, const Problem& problem, const DiscretePlan& plan,
                    const std::string& solverName, double compTimeMs) {
  writeOutputFile(path, lacamPlanText(problem, plan, solverName, compTimeMs));
}

}  // namespace mapf
