#include "problem_options.hpp"

#include <cmath>
#include <iostream>
#include <stdexcept>

#include <mapf/io/ccbs_xml.hpp>
#include <mapf/io/graphml.hpp>
#include <mapf/io/grid_problem.hpp>
#include <mapf/io/instance.hpp>
#include <mapf/io/shape_spec.hpp>
#include <mapf/io/task_problem.hpp>
#include <mapf/roadmaps/ompl_roadmap.hpp>
#include <mapf/roadmaps/scene_problem.hpp>

namespace mapf::cli {

void declareProblemOptions(Args& args) {
  args.option("--map", "-m");
  args.option("--scen", "-a");
  args.option("--agents", "-k");
  args.option("--instance");
  args.option("--neighborhood");
  args.option("--forbid");
  args.option("--at-target");
  args.option("--objective");
  args.option("--radius");
  args.option("--shape");
  args.option("--speed");
  args.option("--roadmap");
  args.option("--tasks");
  args.option("--ccbs-map");
  args.option("--ccbs-task");
  args.option("--ccbs-config");
  args.option("--scene");
}

std::string problemOptionsHelp(SceneWithoutRoadmap scene) {
  const std::string withoutRoadmap =
      scene == SceneWithoutRoadmap::BuildOne
          ? "                           (built by mapf roadmap build S; without --roadmap one is built\n"
            "                           first: prm, 200 vertices, seed 1). Each agent has its\n"
          : "                           (built by mapf roadmap build S), or without --roadmap\n"
            "                           at the plan's own positions (below). Each agent has its\n";
  return R"(Problem (a MovingAI grid, or an instance file):
  -m, --map FILE           MovingAI .map grid
  -a, --scen FILE          MovingAI .scen scenario (agents are its first N rows)
  -k, --agents N           number of agents (default: all rows of the scenario)
      --neighborhood K     grid moves: 4, 8, 16 or 32 neighbours (default 4)
      --instance FILE      mapf JSON instance (map or roadmap, agents, rules)
      --roadmap G.graphml  a roadmap (OMPL or Continuous-CBS GraphML) with
      --tasks T.xml        a Continuous-CBS task file (start_id / goal_id)
      --scene S            a geometric scene (YAML/JSON, docs/roadmaps.md): its agents
                           with starts and goals at the vertices of --roadmap G.graphml
)" + withoutRoadmap + R"(                           exact shape (discs and spheres as a radius) and the scene's
                           speed; in 3D scenes CCBS keeps the agents apart in 3D.
      --ccbs-map M.xml     Continuous-CBS grid map XML (or a GraphML roadmap) with
      --ccbs-task T.xml    its task file, and optionally
      --ccbs-config C.xml  its config (connectedness -> neighbourhood, agent_size ->
                           radius, timelimit -> --time-limit when not given,
                           focal_weight -> ccbs's --param w)
Rules (Stern et al. 2019; override the instance file's):
      --forbid LIST        forbidden conflicts, comma-separated from vertex, edge,
                           following, cycle, swapping (closed under dominance:
                           following => cycle => swapping, vertex => edge)
                           (default vertex,edge,swapping)
      --at-target MODE     stay (default) or disappear
      --objective OBJ      soc (default), makespan or fuel
Agents:
      --radius R           every agent is a disc of radius R (ccbs, sipp-pp; cbs and pp as
                           large agents on 4-neighbour grids; default 0 = point agents on
                           MovingAI maps and instances, sqrt(2)/4 on Continuous-CBS
                           files, as there)
      --shape SPEC         every agent is a large agent of this shape (overrides the
                           instance file's; sets the radius to the bounding radius):
                           2D (grids, 2D roadmaps): disc:R  box:WxH[@YAW]
                             polygon:X1,Y1;X2,Y2;...  (convex, relative to the agent)
                           3D roadmaps: sphere:R  box:WxHxD[@YAW]  capsule:RxL
                             mesh:X1,Y1,Z1;...  (convex hull); YAW in radians
                           (docs/shapes.md). validate checks the exact shapes; ccbs and
                           sipp-pp plan them; cbs and pp on 4-neighbour grids (one cell per
                           step); icbs, cbsh, icts, joint-astar refuse them
      --speed V            every agent's speed (default 1)
)";
}

namespace {

int agentsOption(const Args& args) {
  const int k = args.intOr("--agents", -1);
  if (args.has("--agents") && k < 1) throw UsageError("--agents must be at least 1");
  return k;
}

void applyRuleOptions(const Args& args, Rules& rules) {
  if (auto f = args.get("--forbid")) {
    try {
      rules.forbidden = ConflictSet::parse(*f);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--forbid: ") + e.what());
    }
  }
  if (auto a = args.get("--at-target")) {
    auto v = parseAtTarget(*a);
    if (!v) throw UsageError("--at-target must be stay or disappear, not '" + *a + "'");
    rules.atTarget = *v;
  }
  if (auto o = args.get("--objective")) {
    auto v = parseObjective(*o);
    if (!v) throw UsageError("--objective must be soc, makespan or fuel, not '" + *o + "'");
    rules.objective = *v;
  }
}

void applyAgentOptions(const Args& args, Problem& p) {
  if (args.has("--radius")) {
    const double r = args.doubleOr("--radius", 0);
    if (!(r >= 0 && std::isfinite(r))) throw UsageError("--radius must be a finite number >= 0");
    for (Agent& a : p.agents) {
      a.radius = r;
      a.shape.clear();  // a disc, whatever shape the instance file gave
    }
  }
  if (auto spec = args.get("--shape")) {
    if (args.has("--radius")) throw UsageError("give --radius or --shape, not both");
    ShapeSpec shape;
    try {
      shape = parseShapeSpecText(*spec);
    } catch (const ShapeSpecError& e) {
      throw UsageError(std::string("--shape: ") + e.what());
    }
    const int dim = p.g().dimension();
    if (shape.dimension != dim)
      throw UsageError("--shape: a " + std::to_string(shape.dimension) + "D " + shape.type +
                       " does not fit this " + std::to_string(dim) + "D " +
                       (p.onGrid() ? "grid map" : "roadmap"));
    for (Agent& a : p.agents) {
      a.shape = shape.text;
      a.radius = shape.boundingRadius;
    }
  }
  if (args.has("--speed")) {
    const double s = args.doubleOr("--speed", 1);
    if (!(s > 0)) throw UsageError("--speed must be > 0");
    for (Agent& a : p.agents) a.speed = s;
  }
}

Problem loadMovingAiProblem(const Args& args) {
  if (!args.has("--scen")) throw UsageError("--map needs --scen (-a) to give the agents");
  const int k = agentsOption(args);
  const int neighborhood = args.intOr("--neighborhood", 4);
  if (!validNeighborhood(neighborhood))
    throw UsageError("--neighborhood must be 4, 8, 16 or 32");
  return loadGridProblem(*args.get("--map"), *args.get("--scen"), k, neighborhood);
}

Problem loadRoadmapProblem(const Args& args) {
  if (!args.has("--tasks")) throw UsageError("--roadmap needs --tasks T.xml to give the agents");
  return mapf::loadRoadmapProblem(*args.get("--roadmap"), *args.get("--tasks"), agentsOption(args));
}

// Continuous-CBS's own files: map.xml (grid) or a GraphML roadmap, task.xml, config.xml.
Problem loadCcbsProblem(const Args& args) {
  if (!args.has("--ccbs-task")) throw UsageError("--ccbs-map needs --ccbs-task T.xml");
  CcbsConfig config;
  if (args.has("--ccbs-config")) config = readCcbsConfig(*args.get("--ccbs-config"));
  if (args.has("--neighborhood")) {
    const int k = args.intOr("--neighborhood", 4);
    if (!validNeighborhood(k)) throw UsageError("--neighborhood must be 4, 8, 16 or 32");
    config.connectedness = k == 4 ? 2 : k == 8 ? 3 : k == 16 ? 4 : 5;
  }
  return mapf::loadCcbsProblem(*args.get("--ccbs-map"), *args.get("--ccbs-task"),
                               agentsOption(args), config);
}

int countSources(const Args& args) {
  int n = 0;
  // With --scene, --roadmap is the scene's roadmap, not a source of its own.
  for (const char* o : {"--instance", "--map", "--ccbs-map", "--scene"}) n += args.has(o);
  if (!args.has("--scene")) n += args.has("--roadmap");
  return n;
}

Problem loadSceneProblem(const Args& args, SceneWithoutRoadmap withoutRoadmap,
                         std::optional<roadmaps::Scene>* keep) {
  if (args.has("--tasks")) throw UsageError("--scene gives the agents; --tasks does not apply");
  roadmaps::Scene scene = roadmaps::readScene(*args.get("--scene"));
  const bool endpoints = !args.has("--roadmap") && withoutRoadmap == SceneWithoutRoadmap::Endpoints;
  Problem p = roadmaps::makeSceneProblem(scene, endpoints ? roadmaps::endpointGraph(scene) : sceneRoadmap(args, scene));
  if (args.has("--agents")) {
    const int k = args.intOr("--agents", -1);
    if (k < 1 || k > p.numAgents())
      throw UsageError("--agents must be between 1 and the scene's " + std::to_string(p.numAgents()) + " agents");
    p.agents.resize(k);
  }
  p.mapName = fileBaseName(args.getOr("--roadmap", *args.get("--scene")));
  p.scenName = fileBaseName(*args.get("--scene"));
  if (keep) *keep = std::move(scene);
  return p;
}

}  // namespace

std::shared_ptr<const Graph> sceneRoadmap(const Args& args, const roadmaps::Scene& scene) {
  if (auto r = args.get("--roadmap"))
    return std::make_shared<const Graph>(readGraphMl(*r, EdgeWeights::Euclidean));
  const roadmaps::RoadmapOptions o = roadmaps::defaultRoadmapOptions();
  roadmaps::RoadmapBuild b = roadmaps::buildRoadmap(scene, o);
  std::cerr << "note: no --roadmap given; built one (" << roadmaps::plannerName(o.planner) << ", "
            << o.vertices << " vertices, seed " << o.seed << "): " << b.graph.numVertices()
            << " vertices\n";
  for (int i : b.unreachable)
    std::cerr << "warning: agent " << i << ": its goal is not reachable from its start on the roadmap\n";
  return std::make_shared<const Graph>(std::move(b.graph));
}

std::optional<double> ccbsConfigTimeLimit(const Args& args) {
  if (!args.has("--ccbs-config")) return std::nullopt;
  return readCcbsConfig(*args.get("--ccbs-config")).timelimit;
}

Problem loadProblem(const Args& args, SceneWithoutRoadmap scene,
                    std::optional<roadmaps::Scene>* keepScene) {
  Problem p;
  if (countSources(args) > 1)
    throw UsageError("give one of --instance, --map, --roadmap, --ccbs-map or --scene");
  if (args.has("--scene")) {
    p = loadSceneProblem(args, scene, keepScene);
  } else if (args.has("--roadmap")) {
    p = loadRoadmapProblem(args);
  } else if (args.has("--ccbs-map")) {
    p = loadCcbsProblem(args);
  } else if (args.has("--instance")) {
    if (args.has("--neighborhood"))
      throw UsageError("--neighborhood is set in the instance file (key \"neighborhood\")");
    p = readInstance(*args.get("--instance"));
    if (args.has("--agents")) {
      const int k = args.intOr("--agents", -1);
      if (k < 1 || k > p.numAgents())
        throw UsageError("--agents must be between 1 and the instance's " +
                         std::to_string(p.numAgents()) + " agents");
      p.agents.resize(k);
    }
  } else if (args.has("--map")) {
    p = loadMovingAiProblem(args);
  } else {
    throw UsageError(
        "no problem given: use --map M --scen S [--agents N], --instance FILE, "
        "--roadmap G --tasks T, --ccbs-map M --ccbs-task T or --scene S [--roadmap G]");
  }
  applyRuleOptions(args, p.rules);
  applyAgentOptions(args, p);
  return p;
}

}  // namespace mapf::cli
