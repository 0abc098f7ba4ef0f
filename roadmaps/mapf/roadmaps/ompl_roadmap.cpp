#include <mapf/roadmaps/ompl_roadmap.hpp>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <numeric>

#include <mapf/roadmaps/scene_collision.hpp>
#include <mapf/util/input_error.hpp>

namespace mapf::roadmaps {

namespace ob = ompl::base;
namespace og = ompl::geometric;

bool parseRoadmapPlanner(const std::string& name, RoadmapPlanner& out) {
  if (name == "prm") out = RoadmapPlanner::Prm;
  else if (name == "prmstar") out = RoadmapPlanner::PrmStar;
  else if (name == "lazyprm") out = RoadmapPlanner::LazyPrm;
  else if (name == "spars2") out = RoadmapPlanner::Spars2;
  else return false;
  return true;
}

const char* plannerName(RoadmapPlanner p) {
  switch (p) {
    case RoadmapPlanner::Prm: return "prm";
    case RoadmapPlanner::PrmStar: return "prmstar";
    case RoadmapPlanner::LazyPrm: return "lazyprm";
    case RoadmapPlanner::Spars2: return "spars2";
  }
  return "?";
}

RoadmapOptions defaultRoadmapOptions() { return RoadmapOptions{}; }

namespace {

Point statePoint(const ob::State* s, int dim) {
  const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return Point{v[0], v[1], dim == 3 ? v[2] : 0.0};
}

// The exact swept-disc test as OMPL's motion validator.
class SweptShapeValidator : public ob::MotionValidator {
 public:
  SweptShapeValidator(const ob::SpaceInformationPtr& si, const SceneCollision& c, int dim)
      : ob::MotionValidator(si), collision_(c), dim_(dim) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    return collision_.motionValid(statePoint(s1, dim_), statePoint(s2, dim_));
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& lastValid) const override {
    const auto s = collision_.firstContact(statePoint(s1, dim_), statePoint(s2, dim_));
    if (!s) return true;
    const double f = std::max(0.0, *s - 1e-6);  // just before the contact
    if (lastValid.first) si_->getStateSpace()->interpolate(s1, s2, f, lastValid.first);
    lastValid.second = f;
    return false;
  }

 private:
  const SceneCollision& collision_;
  int dim_;
};

// LazyPRM grows its roadmap only inside solve(); this exposes its milestone step (sampling
// valid states, connecting them without checking the edges).
class LazyRoadmap : public og::LazyPRM {
 public:
  using og::LazyPRM::LazyPRM;
  // OMPL 1.5's ~LazyPRM does not free the milestones' states (LeakSanitizer shows every
  // state cloned in grow() lost); freeMemory() frees them and empties the graph, so a base
  // destructor that did free them would find nothing left to free twice.
  ~LazyRoadmap() override { freeMemory(); }
  void grow(const ob::PlannerTerminationCondition& ptc) {
    if (!isSetup()) setup();
    ob::ValidStateSamplerPtr sampler = si_->allocValidStateSampler();
    ob::State* work = si_->allocState();
    while (!ptc())
      if (sampler->sample(work)) addMilestone(si_->cloneState(work));
    si_->freeState(work);
  }
};

// Restores OMPL's log level on every exit path.
struct QuietOmpl {
  ompl::msg::LogLevel before = ompl::msg::getLogLevel();
  QuietOmpl() { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); }
  ~QuietOmpl() { ompl::msg::setLogLevel(before); }
};

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Runs the planner and copies its roadmap (PlannerData) into `out`.
void runPlanner(const ob::SpaceInformationPtr& si, const RoadmapOptions& opt,
                const SceneCollision& collision, int dim, RoadmapBuild& out) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  const auto t0 = Clock::now();
  std::function<unsigned long()> count;
  bool timeStop = false;
  const ob::PlannerTerminationCondition ptc([&] {
    if (opt.timeSeconds > 0) return since(t0) >= opt.timeSeconds;
    if (count() >= static_cast<unsigned long>(opt.vertices)) return true;
    if (since(t0) >= opt.maxSeconds) timeStop = true;
    return timeStop;
  });
  ob::PlannerData data(si);
  std::unique_ptr<ob::Planner> keep;  // the states of `data` belong to the planner
  switch (opt.planner) {
    case RoadmapPlanner::Prm:
    case RoadmapPlanner::PrmStar: {
      std::unique_ptr<og::PRM> prm;
      if (opt.planner == RoadmapPlanner::Prm) prm = std::make_unique<og::PRM>(si);
      else prm = std::make_unique<og::PRMstar>(si);
      prm->setProblemDefinition(pdef);
      prm->setup();
      count = [&p = *prm] { return p.milestoneCount(); };
      prm->growRoadmap(ptc);
      prm->getPlannerData(data);
      keep = std::move(prm);
      break;
    }
    case RoadmapPlanner::LazyPrm: {
      auto lazy = std::make_unique<LazyRoadmap>(si);
      lazy->setProblemDefinition(pdef);
      lazy->setup();
      count = [&p = *lazy] { return p.milestoneCount(); };
      lazy->grow(ptc);
      lazy->getPlannerData(data);
      keep = std::move(lazy);
      break;
    }
    case RoadmapPlanner::Spars2: {
      auto spars = std::make_unique<og::SPARStwo>(si);
      spars->setProblemDefinition(pdef);
      spars->setup();
      count = [&p = *spars] { return static_cast<unsigned long>(p.milestoneCount()); };
      spars->constructRoadmap(ptc, true);
      spars->getPlannerData(data);
      keep = std::move(spars);
      break;
    }
  }
  out.stoppedByTime = timeStop;
  for (unsigned i = 0; i < data.numVertices(); ++i)
    out.graph.addVertex(statePoint(data.getVertex(i).getState(), dim));
  out.plannerVertices = out.graph.numVertices();
  const bool lazy = opt.planner == RoadmapPlanner::LazyPrm;
  for (unsigned i = 0; i < data.numVertices(); ++i) {
    std::vector<unsigned> to;
    data.getEdges(i, to);
    std::sort(to.begin(), to.end());
    for (unsigned j : to) {
      if (j == i || out.graph.hasEdge(i, j)) continue;
      const Point& a = out.graph.position(i);
      const Point& b = out.graph.position(j);
      if (lazy && !collision.motionValid(a, b)) {  // LazyPRM never checked this edge
        ++out.droppedEdges;
        continue;
      }
      out.graph.addEdge(i, j);
      out.graph.addEdge(j, i);
    }
  }
}

std::string pointText(const Point& p, int dim) {
  char buf[96];
  if (dim == 3) std::snprintf(buf, sizeof buf, "(%g, %g, %g)", p.x, p.y, p.z);
  else std::snprintf(buf, sizeof buf, "(%g, %g)", p.x, p.y);
  return buf;
}

// Adds p as a vertex (or finds the terminal already there) and joins it to the nearest
// vertices it sees.
VertexId addTerminal(RoadmapBuild& out, const Point& p, int k, const SceneCollision& c,
                     std::vector<std::pair<Point, VertexId>>& terminals) {
  for (const auto& [q, v] : terminals)
    if (q.x == p.x && q.y == p.y && q.z == p.z) return v;
  Graph& g = out.graph;
  const VertexId v = g.addVertex(p);
  terminals.emplace_back(p, v);
  std::vector<VertexId> order(v);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](VertexId a, VertexId b) { return g.distance(a, v) < g.distance(b, v); });
  int joined = 0;
  for (VertexId u : order) {
    if (joined >= k) break;
    if (!c.motionValid(p, g.position(u))) continue;
    g.addEdge(v, u);
    g.addEdge(u, v);
    ++joined;
  }
  return v;
}

std::vector<int> components(const Graph& g) {
  std::vector<int> comp(g.numVertices(), -1);
  int next = 0;
  for (VertexId s = 0; s < g.numVertices(); ++s) {
    if (comp[s] >= 0) continue;
    std::vector<VertexId> stack{s};
    comp[s] = next;
    while (!stack.empty()) {
      const VertexId u = stack.back();
      stack.pop_back();
      for (const Edge& e : g.neighbors(u))
        if (comp[e.to] < 0) {
          comp[e.to] = next;
          stack.push_back(e.to);
        }
    }
    ++next;
  }
  return comp;
}

}  // namespace

RoadmapBuild buildRoadmap(const Scene& scene, const RoadmapOptions& opt) {
  const auto t0 = Clock::now();
  const QuietOmpl quiet;
  ompl::RNG::setSeed(opt.seed == 0 ? 1 : opt.seed);  // before any OMPL object exists

  const int dim = scene.dimension;
  RoadmapBuild out;
  out.graph = Graph(dim);
  out.radius = scene.maxBoundingRadius();
  const geometry::Shape disc =
      dim == 2 ? geometry::Shape::disc(out.radius) : geometry::Shape::sphere(out.radius);
  const SceneCollision collision(scene, disc);

  for (int i = 0; i < scene.numAgents(); ++i) {
    const SceneAgent& a = scene.agents[i];
    for (const auto& [p, what] : {std::pair{a.start, "start"}, std::pair{a.goal, "goal"}})
      if (!collision.stateValid(p))
        throw InputError(scene.file, a.line,
                         "agent " + std::to_string(i) + ": " + what + " " + pointText(p, dim) +
                             " is not free for the roadmap's disc of radius " +
                             std::to_string(out.radius) +
                             " (the largest agent's bounding radius): it overlaps an obstacle "
                             "or leaves the bounds");
  }

  auto space = std::make_shared<ob::RealVectorStateSpace>(dim);
  ob::RealVectorBounds bounds(dim);
  for (int k = 0; k < dim; ++k) {
    bounds.setLow(k, scene.bounds[k][0]);
    bounds.setHigh(k, scene.bounds[k][1]);
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(
      [&collision, dim](const ob::State* s) { return collision.fclStateValid(statePoint(s, dim)); });
  si->setMotionValidator(std::make_shared<SweptShapeValidator>(si, collision, dim));
  si->setup();

  runPlanner(si, opt, collision, dim, out);

  std::vector<std::pair<Point, VertexId>> terminals;
  for (const SceneAgent& a : scene.agents) {
    out.starts.push_back(addTerminal(out, a.start, opt.terminalNeighbors, collision, terminals));
    out.goals.push_back(addTerminal(out, a.goal, opt.terminalNeighbors, collision, terminals));
  }
  const std::vector<int> comp = components(out.graph);
  for (int i = 0; i < scene.numAgents(); ++i)
    if (comp[out.starts[i]] != comp[out.goals[i]]) out.unreachable.push_back(i);
  out.seconds = since(t0);
  return out;
}

}  // namespace mapf::roadmaps
