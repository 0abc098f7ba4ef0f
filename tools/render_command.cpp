// mapf render: an SVG picture of a grid map or a scene, with a roadmap and a plan.
#include <fstream>
#include <iostream>
#include <memory>

#include "cli.hpp"
#include "commands.hpp"
#include <mapf/io/graphml.hpp>
#include <mapf/io/grid_problem.hpp>
#include <mapf/io/output_file.hpp>
#include <mapf/io/movingai.hpp>
#include <mapf/io/plan_io.hpp>
#include "problem_options.hpp"
#include <mapf/roadmaps/render_svg.hpp>
#include <mapf/roadmaps/scene_problem.hpp>

namespace mapf::cli {

namespace {

std::string renderHelp() {
  return R"(usage: mapf render (--map M.map [--scen S.scen [--agents N]] | --scene S)
                   [--roadmap R.graphml] [--plan P.json] [--animate] -o OUT.svg

Draws an SVG picture: the grid map's blocked cells or the scene's obstacles, the roadmap's
edges, and each agent's path in its own colour (start: dot, goal: square). --animate adds
the agents as their shapes moving along the plan in time (SMIL animation: open the file
in a web browser) with a time label. 3D scenes are drawn as their x-y projection.

  --map M.map          a MovingAI grid map; a plan on it needs --scen (and --agents)
  --scene S            a scene file; a plan on it needs the roadmap it was solved on
                       (--roadmap; without it the default roadmap is built, as solve does)
  --roadmap R.graphml  roadmap edges to draw
  --plan P.json        a plan (mapf JSON, LaCAM text or a Continuous-CBS log)
  --animate            animated SVG
  --radius R           agents' radius on grid maps (drawing only; default 0.3)
  -o, --out OUT.svg    the file to write
)";
}

}  // namespace

void writeSvgFile(const std::string& path, const std::string& svg) { writeOutputFile(path, svg); }

int runRender(int argc, char** argv, int first) {
  Args args;
  args.option("--map", "-m");
  args.option("--scen", "-a");
  args.option("--agents", "-k");
  args.option("--scene");
  args.option("--roadmap");
  args.option("--plan", "-p");
  args.option("--radius");
  args.option("--out", "-o");
  args.flag("--animate");
  args.flag("--help", "-h");
  args.parse(argc, argv, first);
  if (args.has("--help")) {
    std::cout << renderHelp();
    return 0;
  }
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
  if (args.has("--map") == args.has("--scene")) throw UsageError("give --map or --scene");
  if (!args.has("--out")) throw UsageError("-o OUT.svg is required");
  if (args.has("--animate") && !args.has("--plan")) throw UsageError("--animate needs --plan");

  roadmaps::RenderInput in;
  in.animate = args.has("--animate");
  std::optional<roadmaps::Scene> scene;
  std::optional<GridMap> map;
  std::shared_ptr<const Graph> roadmap;
  Problem problem;
  std::optional<Plan> plan;
  if (args.has("--scene")) {
    scene = roadmaps::readScene(*args.get("--scene"));
    in.scene = &*scene;
    in.title = *args.get("--scene");
    if (args.has("--roadmap") || args.has("--plan")) roadmap = sceneRoadmap(args, *scene);
    if (args.has("--plan")) problem = roadmaps::makeSceneProblem(*scene, roadmap);
  } else {
    map = readMovingAiMap(*args.get("--map"));
    in.map = &*map;
    in.title = *args.get("--map");
    if (args.has("--roadmap"))
      roadmap = std::make_shared<const Graph>(readGraphMl(*args.get("--roadmap"), EdgeWeights::Euclidean));
    if (args.has("--plan")) {
      if (!args.has("--scen")) throw UsageError("a plan on a grid map needs --scen");
      problem = loadGridProblem(*args.get("--map"), *args.get("--scen"), args.intOr("--agents", -1), 4);
      const double r = args.doubleOr("--radius", 0.3);
      in.radii.assign(problem.numAgents(), r);
    }
  }
  in.roadmap = roadmap.get();
  if (args.has("--plan")) {
    plan = readPlan(*args.get("--plan"), problem);
    in.plan = &*plan;
    in.planGraph = &problem.g();
  }
  writeSvgFile(*args.get("--out"), roadmaps::renderSvg(in));
  std::cout << "picture written to " << *args.get("--out") << std::endl;
  return 0;
}

}  // namespace mapf::cli
