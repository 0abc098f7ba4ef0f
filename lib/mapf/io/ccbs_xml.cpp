#include <mapf/io/ccbs_xml.hpp>

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <optional>

#include <mapf/io/input_file.hpp>
#include <mapf/io/json.hpp>
#include <mapf/io/output_file.hpp>
#include <mapf/io/text_util.hpp>
#include <mapf/util/input_error.hpp>

namespace mapf {

namespace {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

// ---- Small parsing helpers ----

std::string trim(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::optional<long> parseLong(const std::string& text) {
  const std::string s = trim(text);
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (errno != 0 || *end != '\0') return std::nullopt;
  return v;
}

std::optional<double> parseDouble(const std::string& text) {
  const std::string s = trim(text);
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (errno != 0 || *end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string text(const XMLElement* e) { return e->GetText() ? e->GetText() : ""; }

// Loads a well-formed XML document or throws with tinyxml2's line and message.
std::unique_ptr<XMLDocument> load(const std::string& path) {
  const std::string content = readInputFile(path);
  auto doc = std::make_unique<XMLDocument>();
  if (doc->Parse(content.data(), content.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(path, doc->ErrorLineNum(),
                     std::string("not well-formed XML: ") + doc->ErrorName());
  return doc;
}

// The <root> element; a corrupted name (the upstream warehouse map's <roo1>) is named.
const XMLElement* rootOf(const std::string& path, const XMLDocument& doc) {
  const XMLElement* root = doc.RootElement();
  if (!root) throw InputError(path, 0, "no root element");
  if (std::string(root->Name()) != "root")
    throw InputError(path, root->GetLineNum(),
                     std::string("root element is <") + root->Name() + ">, expected <root>");
  return root;
}

int intAttribute(const std::string& path, const XMLElement* e, const char* name) {
  const XMLAttribute* a = e->FindAttribute(name);
  if (!a) throw InputError(path, e->GetLineNum(), std::string("missing attribute ") + name);
  const std::optional<long> v = parseLong(a->Value());
  if (!v || *v < std::numeric_limits<int>::min() || *v > std::numeric_limits<int>::max())
    throw InputError(
        path, a->GetLineNum(),
        std::string("attribute ") + name + "=\"" + a->Value() + "\" is not an integer");
  return static_cast<int>(*v);
}

double doubleAttribute(const std::string& path, const XMLElement* e, const char* name) {
  const XMLAttribute* a = e->FindAttribute(name);
  if (!a) throw InputError(path, e->GetLineNum(), std::string("missing attribute ") + name);
  const std::optional<double> v = parseDouble(a->Value());
  if (!v)
    throw InputError(path, a->GetLineNum(),
                     std::string("attribute ") + name + "=\"" + a->Value() + "\" is not a number");
  return *v;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// ---- Map ----

int positiveSize(const std::string& path, const XMLElement* e) {
  const std::optional<long> v = parseLong(text(e));
  if (!v || *v <= 0 || *v > 100000)
    throw InputError(
        path, e->GetLineNum(),
        "<" + std::string(e->Name()) + "> must be a positive integer, got '" + trim(text(e)) + "'");
  return static_cast<int>(*v);
}

// The cells of one <row>: "0 1 0 ..." (separated by whitespace) or "010..." (one digit per
// cell). Only 0 (free) and 1 (obstacle) are cells.
std::vector<char> rowCells(const std::string& path, const XMLElement* row, int width) {
  const std::string s = trim(text(row));
  std::vector<char> cells;
  const bool spaced =
      std::any_of(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c) != 0; });
  size_t k = 0;
  while (k < s.size()) {
    if (std::isspace(static_cast<unsigned char>(s[k]))) {
      ++k;
      continue;
    }
    size_t end = k + 1;
    if (spaced)
      while (end < s.size() && !std::isspace(static_cast<unsigned char>(s[end]))) ++end;
    const std::string token = s.substr(k, end - k);
    if (token != "0" && token != "1")
      throw InputError(path, row->GetLineNum(),
                       "row has '" + token + "' where a cell (0 or 1) was expected");
    cells.push_back(token == "1");
    k = end;
  }
  if (static_cast<int>(cells.size()) != width)
    throw InputError(path, row->GetLineNum(),
                     "row has " + std::to_string(cells.size()) + " cells, expected width " +
                         std::to_string(width));
  return cells;
}

// A <grid width= height=> attribute, when present, must agree with <width>/<height>.
void checkGridAttribute(const std::string& path, const XMLElement* grid, const char* name,
                        int expected) {
  if (!grid->FindAttribute(name)) return;
  if (intAttribute(path, grid, name) != expected)
    throw InputError(path, grid->GetLineNum(),
                     std::string("<grid ") + name + "=\"" + grid->Attribute(name) +
                         "\"> disagrees with <" + name + "> = " + std::to_string(expected));
}

}  // namespace

GridMap readCcbsMap(const std::string& path) {
  auto doc = load(path);
  const XMLElement* root = rootOf(path, *doc);
  const XMLElement* map = root->FirstChildElement("map");
  if (!map) throw InputError(path, root->GetLineNum(), "no <map> element in <root>");
  const XMLElement *width = nullptr, *height = nullptr, *grid = nullptr;
  std::string unknown;  // names the misspelt tags in the message for a missing one
  for (const XMLElement* e = map->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string name = lower(e->Name());
    const XMLElement** slot = name == "width"    ? &width
                              : name == "height" ? &height
                              : name == "grid"   ? &grid
                                                 : nullptr;
    if (!slot) {
      unknown += " <" + std::string(e->Name()) + "> (line " + std::to_string(e->GetLineNum()) + ")";
      continue;
    }
    if (*slot) throw InputError(path, e->GetLineNum(), "duplicate <" + name + ">");
    *slot = e;
  }
  const auto missing = [&](const char* tag) {
    std::string msg = std::string("no <") + tag + "> in <map>";
    if (!unknown.empty()) msg += "; unexpected elements:" + unknown;
    throw InputError(path, map->GetLineNum(), msg);
  };
  if (!width) missing("width");
  if (!height) missing("height");
  if (!grid) missing("grid");
  const int w = positiveSize(path, width), h = positiveSize(path, height);
  checkGridAttribute(path, grid, "width", w);
  checkGridAttribute(path, grid, "height", h);

  // Rows are counted before the grid is made: a map that declares a huge size costs only
  // what the file holds.
  int rows = 0;
  for (const XMLElement* row = grid->FirstChildElement("row"); row; row = row->NextSiblingElement("row")) ++rows;
  if (rows < h)
    throw InputError(path, grid->GetLineNum(),
                     "<grid> has " + std::to_string(rows) + " rows, expected height " + std::to_string(h));
  if (static_cast<long long>(w) * h > std::numeric_limits<int>::max())
    throw InputError(path, grid->GetLineNum(),
                     "a map of " + std::to_string(w) + " x " + std::to_string(h) + " cells is too large");
  GridMap out(w, h);
  int i = 0;
  for (const XMLElement* row = grid->FirstChildElement(); row; row = row->NextSiblingElement()) {
    if (std::string(row->Name()) != "row")
      throw InputError(path, row->GetLineNum(),
                       "unexpected <" + std::string(row->Name()) + "> in <grid>");
    if (i == h)
      throw InputError(path, row->GetLineNum(),
                       "more than height = " + std::to_string(h) + " rows");
    const std::vector<char> cells = rowCells(path, row, w);
    for (int j = 0; j < w; ++j) out.setBlocked(j, i, cells[j] != 0);
    ++i;
  }
  if (i != h)
    throw InputError(
        path, grid->GetLineNum(),
        "<grid> has " + std::to_string(i) + " rows, expected height " + std::to_string(h));
  out.setName(fileBaseName(path));
  return out;
}

bool isCcbsGridMap(const std::string& path) {
  auto doc = load(path);
  const XMLElement* root = doc->RootElement();
  return root && std::string(root->Name()) == "root";
}

// ---- Tasks ----

std::vector<CcbsTask> readCcbsTasks(const std::string& path) {
  auto doc = load(path);
  const XMLElement* root = rootOf(path, *doc);
  std::vector<CcbsTask> tasks;
  for (const XMLElement* e = root->FirstChildElement("agent"); e;
       e = e->NextSiblingElement("agent")) {
    CcbsTask t;
    t.line = e->GetLineNum();
    const bool anyCell = e->FindAttribute("start_i") || e->FindAttribute("start_j") ||
                         e->FindAttribute("goal_i") || e->FindAttribute("goal_j");
    const bool anyId = e->FindAttribute("start_id") || e->FindAttribute("goal_id");
    if (anyCell) {
      t.hasCells = true;
      t.startI = intAttribute(path, e, "start_i");
      t.startJ = intAttribute(path, e, "start_j");
      t.goalI = intAttribute(path, e, "goal_i");
      t.goalJ = intAttribute(path, e, "goal_j");
    }
    if (anyId) {
      t.hasIds = true;
      t.startId = intAttribute(path, e, "start_id");
      t.goalId = intAttribute(path, e, "goal_id");
    }
    if (!anyCell && !anyId)
      throw InputError(path, t.line,
                       "<agent> has neither start_i/start_j/goal_i/goal_j nor start_id/goal_id");
    tasks.push_back(t);
  }
  if (tasks.empty())
    throw InputError(path, root->GetLineNum(), "no agents: the task file has no <agent> in <root>");
  return tasks;
}

namespace {

std::vector<CcbsTask> firstTasks(const std::string& path, int numAgents) {
  std::vector<CcbsTask> tasks = readCcbsTasks(path);
  if (numAgents < 0) return tasks;
  if (numAgents > static_cast<int>(tasks.size()))
    throw InputError(path, 0,
                     "asked for " + std::to_string(numAgents) + " agents but the task file has " +
                         std::to_string(tasks.size()));
  tasks.resize(numAgents);
  return tasks;
}

Agent makeAgent(VertexId s, VertexId g, double radius) {
  Agent a;
  a.start = s;
  a.goal = g;
  a.radius = radius;
  return a;
}

}  // namespace

std::vector<Agent> readCcbsAgents(const std::string& path, const Grid& grid, int numAgents,
                                  double radius) {
  const int width = grid.map().width();
  std::vector<Agent> agents;
  for (const CcbsTask& t : firstTasks(path, numAgents)) {
    // i = row (y), j = column (x); ids count cells row by row (id = i * width + j).
    const auto vertex = [&](int i, int j, const char* what) {
      const VertexId v = grid.vertexAt(j, i);
      if (v == kNoVertex)
        throw InputError(path, t.line,
                         std::string(what) + " (i = " + std::to_string(i) +
                             ", j = " + std::to_string(j) + ") is outside the map or blocked");
      return v;
    };
    const auto fromId = [&](int id, const char* what) {
      if (id < 0 || static_cast<long long>(id) >= static_cast<long long>(width) * grid.map().height())
        throw InputError(path, t.line,
                         std::string(what) + " id " + std::to_string(id) + " is outside the map");
      return vertex(id / width, id % width, what);
    };
    if (t.hasCells)
      agents.push_back(
          makeAgent(vertex(t.startI, t.startJ, "start"), vertex(t.goalI, t.goalJ, "goal"), radius));
    else
      agents.push_back(makeAgent(fromId(t.startId, "start"), fromId(t.goalId, "goal"), radius));
  }
  return agents;
}

std::vector<Agent> readCcbsAgents(const std::string& path, const Graph& graph, int numAgents,
                                  double radius) {
  std::vector<Agent> agents;
  for (const CcbsTask& t : firstTasks(path, numAgents)) {
    if (!t.hasIds) throw InputError(path, t.line, "a roadmap task needs start_id and goal_id");
    for (int id : {t.startId, t.goalId})
      if (!graph.valid(id))
        throw InputError(path, t.line,
                         "vertex id " + std::to_string(id) +
                             " is not a node of the roadmap (it has " +
                             std::to_string(graph.numVertices()) + ")");
    agents.push_back(makeAgent(t.startId, t.goalId, radius));
  }
  return agents;
}

// ---- Config ----

CcbsConfig readCcbsConfig(const std::string& path) {
  auto doc = load(path);
  const XMLElement* root = rootOf(path, *doc);
  const XMLElement* algorithm = root->FirstChildElement("algorithm");
  if (!algorithm) throw InputError(path, root->GetLineNum(), "no <algorithm> in <root>");
  CcbsConfig c;
  const auto bad = [&](const XMLElement* e, const std::string& expected) {
    throw InputError(
        path, e->GetLineNum(),
        "<" + std::string(e->Name()) + "> must be " + expected + ", got '" + trim(text(e)) + "'");
  };
  const auto flag = [&](const char* name, bool& out) {
    const XMLElement* e = algorithm->FirstChildElement(name);
    if (!e) return;
    const std::string v = lower(trim(text(e)));
    if (v == "true" || v == "1")
      out = true;
    else if (v == "false" || v == "0")
      out = false;
    else
      bad(e, "true, false, 1 or 0");
  };
  const auto integer = [&](const char* name, int& out, int lo, int hi) {
    const XMLElement* e = algorithm->FirstChildElement(name);
    if (!e) return;
    const std::optional<long> v = parseLong(text(e));
    if (!v || *v < lo || *v > hi)
      bad(e, "an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
    out = static_cast<int>(*v);
  };
  const auto real = [&](const char* name, double& out, double lo, bool openLo) {
    const XMLElement* e = algorithm->FirstChildElement(name);
    if (!e) return;
    const std::optional<double> v = parseDouble(text(e));
    if (!v || *v < lo || (openLo && *v == lo))
      bad(e, std::string("a number ") + (openLo ? "> " : ">= ") + std::to_string(lo));
    out = *v;
  };
  flag("use_cardinal", c.useCardinal);
  flag("use_disjoint_splitting", c.useDisjointSplitting);
  integer("hlh_type", c.hlhType, 0, 2);
  integer("connectedness", c.connectedness, 2, 5);
  real("focal_weight", c.focalWeight, 1.0, false);
  real("agent_size", c.agentSize, 0.0, false);
  real("precision", c.precision, 0.0, true);
  real("timelimit", c.timelimit, -std::numeric_limits<double>::max(), false);
  if (c.timelimit <= 0) c.timelimit = std::numeric_limits<double>::infinity();
  return c;
}

Problem loadCcbsGridProblem(const std::string& mapPath, const std::string& taskPath, int numAgents,
                            const CcbsConfig& config) {
  auto grid = std::make_shared<const Grid>(readCcbsMap(mapPath), config.neighborhood());
  Problem p = makeGridProblem(grid, readCcbsAgents(taskPath, *grid, numAgents, config.agentSize));
  p.scenName = fileBaseName(taskPath);
  return p;
}

// ---- Log ----

namespace {

// Continuous-CBS's (i, j) of a vertex: (row, column) on grids, (x, y) on roadmaps.
std::pair<double, double> ccbsCoordinates(const Problem& problem, VertexId v) {
  if (problem.onGrid()) {
    const Cell c = problem.grid->cellOf(v);
    return {double(c.y), double(c.x)};
  }
  const Point& p = problem.g().position(v);
  return {p.x, p.y};
}

struct Section {
  VertexId from, to;
  double duration;
};

// The path up to its final arrival at the goal as sections; consecutive waits merged.
std::vector<Section> sections(const TimedPath& path, VertexId goal, double& duration) {
  size_t end = path.size();
  while (end > 1 && path[end - 1].v == goal && path[end - 2].v == goal) --end;
  std::vector<Section> out;
  duration = end == 0 ? 0 : path[end - 1].t;
  for (size_t k = 1; k < end; ++k) {
    const double d = path[k].t - path[k - 1].t;
    if (d <= 0) continue;
    const bool wait = path[k].v == path[k - 1].v;
    if (wait && !out.empty() && out.back().from == out.back().to && out.back().to == path[k].v) {
      out.back().duration += d;
      continue;
    }
    out.push_back({path[k - 1].v, path[k].v, d});
  }
  return out;
}

// The task part of a log: the agents' starts and goals.
void writeAgents(const Problem& problem, XMLElement* root) {
  for (const Agent& a : problem.agents) {
    XMLElement* e = root->InsertNewChildElement("agent");
    if (problem.onGrid()) {
      const auto s = ccbsCoordinates(problem, a.start), g = ccbsCoordinates(problem, a.goal);
      e->SetAttribute("start_i", int(s.first));
      e->SetAttribute("start_j", int(s.second));
      e->SetAttribute("goal_i", int(g.first));
      e->SetAttribute("goal_j", int(g.second));
    } else {
      e->SetAttribute("start_id", a.start);
      e->SetAttribute("goal_id", a.goal);
    }
  }
}

}  // namespace

std::string ccbsLogText(const Problem& problem, const Plan& plan, double runtimeSeconds,
                        const std::string& taskPath) {
  std::unique_ptr<XMLDocument> doc;
  XMLElement* root = nullptr;
  if (!taskPath.empty()) {
    doc = load(taskPath);
    root = doc->RootElement();
    rootOf(taskPath, *doc);
    while (XMLElement* old = root->FirstChildElement("log")) root->DeleteChild(old);
  } else {
    doc = std::make_unique<XMLDocument>();
    doc->InsertEndChild(doc->NewDeclaration("xml version=\"1.0\" "));
    root = doc->NewElement("root");
    doc->InsertEndChild(root);
    writeAgents(problem, root);
  }
  XMLElement* log = root->InsertNewChildElement("log");
  XMLElement* summary = log->InsertNewChildElement("summary");
  double flowtime = 0, makespan = 0;
  const int n = std::min<int>(problem.numAgents(), static_cast<int>(plan.paths.size()));
  for (int i = 0; i < n; ++i) {
    double duration = 0;
    const std::vector<Section> secs = sections(plan.paths[i], problem.agents[i].goal, duration);
    flowtime += duration;
    makespan = std::max(makespan, duration);
    XMLElement* agent = log->InsertNewChildElement("agent");
    agent->SetAttribute("number", i);
    XMLElement* path = agent->InsertNewChildElement("path");
    path->SetAttribute("duration", duration);
    for (size_t k = 0; k < secs.size(); ++k) {
      XMLElement* s = path->InsertNewChildElement("section");
      const auto a = ccbsCoordinates(problem, secs[k].from);
      const auto b = ccbsCoordinates(problem, secs[k].to);
      s->SetAttribute("number", static_cast<int>(k));
      s->SetAttribute("start_i", a.first);
      s->SetAttribute("start_j", a.second);
      s->SetAttribute("goal_i", b.first);
      s->SetAttribute("goal_j", b.second);
      s->SetAttribute("duration", secs[k].duration);
    }
  }
  // Attribute order as Continuous-CBS writes it.
  summary->SetAttribute("time", runtimeSeconds);
  summary->SetAttribute("flowtime", flowtime);
  summary->SetAttribute("makespan", makespan);
  tinyxml2::XMLPrinter printer;
  doc->Print(&printer);
  return printer.CStr();
}

void writeCcbsLog(const std::string& path, const Problem& problem, const Plan& plan,
                  double runtimeSeconds, const std::string& taskPath) {
  writeOutputFile(path, ccbsLogText(problem, plan, runtimeSeconds, taskPath));
}

namespace {

// The vertex at Continuous-CBS coordinates (i, j): a cell on grids; on roadmaps the node at
// that position (to within 1e-6: the log prints 17 significant digits).
VertexId vertexAtCoordinates(const Problem& problem, double i, double j) {
  if (problem.onGrid()) {
    const double ri = std::round(i), rj = std::round(j);
    if (std::fabs(ri - i) > 1e-9 || std::fabs(rj - j) > 1e-9) return kNoVertex;
    // Outside the map before the conversion to int, which is undefined beyond an int's range.
    const GridMap& map = problem.grid->map();
    if (ri < 0 || rj < 0 || ri >= map.height() || rj >= map.width()) return kNoVertex;
    return problem.grid->vertexAt(int(rj), int(ri));
  }
  const Graph& g = problem.g();
  for (VertexId v = 0; v < g.numVertices(); ++v)
    if (std::fabs(g.position(v).x - i) <= 1e-6 && std::fabs(g.position(v).y - j) <= 1e-6) return v;
  return kNoVertex;
}

// Why (i, j) is no vertex, for messages.
std::string notAVertex(const Problem& problem, double i, double j) {
  const std::string at = "(" + json::formatNumber(i) + ", " + json::formatNumber(j) + ")";
  if (!problem.onGrid()) return at + " is not the position of any roadmap node";
  return "(i, j) = " + at + " is not a free cell of the map (i = row, j = column)";
}

// One <section>'s end, resolved: the vertex, or kNoVertex after recording why.
struct SectionReader {
  const std::string& path;
  const Problem& problem;
  const CcbsPositionLookup& lookup;
  std::vector<std::string>* offGraph;

  VertexId vertex(const XMLElement* s, const char* iName, const char* jName, int agent, int section) const {
    const double i = doubleAttribute(path, s, iName), j = doubleAttribute(path, s, jName);
    const VertexId v = lookup(i, j);
    if (v != kNoVertex) return v;
    const std::string why = "agent " + std::to_string(agent) + ", section " + std::to_string(section) + ": " +
                            notAVertex(problem, i, j);
    if (!offGraph) throw InputError(path, s->GetLineNum(), why);
    offGraph->push_back(InputError(path, s->GetLineNum(), why).what());
    return kNoVertex;
  }

  // A chain of sections: each starts where the previous one ends (as written, to within the
  // 1e-6 of the coordinates printed).
  void checkChained(const XMLElement* previous, const XMLElement* s) const {
    if (!previous) return;
    const bool same = std::fabs(doubleAttribute(path, previous, "goal_i") - doubleAttribute(path, s, "start_i")) <= 1e-6 &&
                      std::fabs(doubleAttribute(path, previous, "goal_j") - doubleAttribute(path, s, "start_j")) <= 1e-6;
    if (!same) throw InputError(path, s->GetLineNum(), "section does not start where the previous one ends");
  }

  // Agent `number`'s path: from its first section's start (its source when it has none).
  TimedPath timedPath(const XMLElement* p, int number) const {
    TimedPath tp;
    const XMLElement* previous = nullptr;
    int k = 0;
    for (const XMLElement* s = p->FirstChildElement("section"); s; s = s->NextSiblingElement("section"), ++k) {
      checkChained(previous, s);
      if (!previous) tp.push_back({0, vertex(s, "start_i", "start_j", number, k)});
      tp.push_back({tp.back().t + doubleAttribute(path, s, "duration"), vertex(s, "goal_i", "goal_j", number, k)});
      previous = s;
    }
    if (tp.empty()) tp.push_back({0, problem.agents[number].start});
    return tp;
  }
};

}  // namespace

CcbsLog readCcbsLog(const std::string& path, const Problem& problem, std::vector<std::string>* offGraph) {
  return readCcbsLog(
      path, problem, [&](double i, double j) { return vertexAtCoordinates(problem, i, j); }, offGraph);
}

CcbsLog readCcbsLog(const std::string& path, const Problem& problem, const CcbsPositionLookup& lookup,
                    std::vector<std::string>* offGraph) {
  auto doc = load(path);
  const XMLElement* root = rootOf(path, *doc);
  const XMLElement* log = root->FirstChildElement("log");
  if (!log) throw InputError(path, root->GetLineNum(), "no <log> in <root>");
  CcbsLog out;
  const XMLElement* summary = log->FirstChildElement("summary");
  if (!summary) throw InputError(path, log->GetLineNum(), "no <summary> in <log>");
  out.time = doubleAttribute(path, summary, "time");
  out.flowtime = doubleAttribute(path, summary, "flowtime");
  out.makespan = doubleAttribute(path, summary, "makespan");
  const SectionReader sections{path, problem, lookup, offGraph};
  for (const XMLElement* agent = log->FirstChildElement("agent"); agent;
       agent = agent->NextSiblingElement("agent")) {
    const int number = intAttribute(path, agent, "number");
    if (number != static_cast<int>(out.plan.paths.size()) || number >= problem.numAgents())
      throw InputError(path, agent->GetLineNum(),
                       "agent number " + std::to_string(number) + " out of order or unknown");
    const XMLElement* p = agent->FirstChildElement("path");
    if (!p) throw InputError(path, agent->GetLineNum(), "no <path> in <agent>");
    out.durations.push_back(doubleAttribute(path, p, "duration"));
    out.plan.paths.push_back(sections.timedPath(p, number));
  }
  return out;
}

}  // namespace mapf
