// mapf roadmap build: an OMPL probabilistic roadmap for a scene, written as GraphML.
#include <cstdio>
#include <iostream>

#include "cli.hpp"
#include "commands.hpp"
#include <mapf/io/graphml.hpp>
#include <mapf/roadmaps/ompl_roadmap.hpp>
#include <mapf/roadmaps/scene.hpp>

namespace mapf::cli {

namespace {

std::string roadmapHelp() {
  return R"(usage: mapf roadmap build SCENE [--planner prm|prmstar|lazyprm|spars2]
                          [--vertices N | --time SEC] [--seed S] [--neighbors K]
                          -o ROADMAP.graphml

Builds one probabilistic roadmap (OMPL) for the scene's obstacles and writes it as GraphML
(readable by mapf and by Continuous-CBS). The roadmap is valid for a disc (sphere in 3D) of
the largest bounding radius of the agents' shapes, so every agent may use every edge
(the roadmap is built for that disc; solvers then plan each agent's exact shape). State validity: FCL; motions: exact
swept-disc test (continuous, no resolution). Every agent's start and goal is added as a
vertex and joined to its K nearest visible vertices. Edge weight = Euclidean length.

  SCENE                 scene file (YAML or JSON; see docs/roadmaps.md)
  --planner P           prm (default), prmstar, lazyprm or spars2
  --vertices N          planner vertices to build (default 200); deterministic for a seed
                        (SPARS2 may stop earlier: its sparse roadmap covers the space)
  --time SEC            build for SEC seconds instead (not reproducible)
  --seed S              OMPL's random seed (default 1)
  --neighbors K         neighbours of each start and goal (default 10)
  -o, --out FILE        the GraphML file to write
Exit status: 0 built and every start reaches its goal; 1 written, but some agent's goal
is not reachable on the roadmap (a warning per agent; try more vertices); 2 bad input.
)";
}

roadmaps::RoadmapOptions roadmapOptions(const Args& args) {
  roadmaps::RoadmapOptions o = roadmaps::defaultRoadmapOptions();
  if (auto p = args.get("--planner"))
    if (!roadmaps::parseRoadmapPlanner(*p, o.planner))
      throw UsageError("--planner must be prm, prmstar, lazyprm or spars2, not '" + *p + "'");
  if (args.has("--vertices") && args.has("--time"))
    throw UsageError("give --vertices or --time, not both");
  o.vertices = args.intOr("--vertices", o.vertices);
  if (o.vertices < 1) throw UsageError("--vertices must be at least 1");
  o.timeSeconds = args.doubleOr("--time", 0);
  if (args.has("--time") && !(o.timeSeconds > 0)) throw UsageError("--time must be > 0 seconds");
  const int seed = args.intOr("--seed", static_cast<int>(o.seed));
  if (seed < 1) throw UsageError("--seed must be a positive integer");
  o.seed = static_cast<unsigned>(seed);
  o.terminalNeighbors = args.intOr("--neighbors", o.terminalNeighbors);
  if (o.terminalNeighbors < 1) throw UsageError("--neighbors must be at least 1");
  return o;
}

}  // namespace

int reportRoadmap(const roadmaps::RoadmapBuild& b, const std::string& planner, const std::string& out) {
  std::printf("roadmap (%s): %d vertices (%d from the planner), %d edges, disc radius %g, %.3f s%s%s\n",
              planner.c_str(), b.graph.numVertices(), b.plannerVertices, b.graph.numEdges() / 2,
              b.radius, b.seconds, b.droppedEdges ? ", invalid lazy edges dropped: " : "",
              b.droppedEdges ? std::to_string(b.droppedEdges).c_str() : "");
  if (b.stoppedByTime) std::printf("roadmap: stopped by the time cap before reaching the vertex count\n");
  std::printf("roadmap written to %s\n", out.c_str());
  for (int i : b.unreachable)
    std::cerr << "warning: agent " << i << ": its goal is not reachable from its start on the roadmap\n";
  std::fflush(stdout);
  return b.unreachable.empty() ? 0 : 1;
}

int runRoadmap(int argc, char** argv, int first) {
  Args args;
  args.option("--planner");
  args.option("--vertices");
  args.option("--time");
  args.option("--seed");
  args.option("--neighbors");
  args.option("--out", "-o");
  args.flag("--help", "-h");
  args.parse(argc, argv, first);
  if (args.has("--help")) {
    std::cout << roadmapHelp();
    return 0;
  }
  const auto& pos = args.positional();
  if (pos.empty() || pos[0] != "build") throw UsageError("expected 'mapf roadmap build SCENE ...' (see --help)");
  if (pos.size() != 2) throw UsageError("mapf roadmap build takes one scene file");
  if (!args.has("--out")) throw UsageError("-o ROADMAP.graphml is required");
  const roadmaps::RoadmapOptions options = roadmapOptions(args);
  const roadmaps::Scene scene = roadmaps::readScene(pos[1]);
  const roadmaps::RoadmapBuild b = roadmaps::buildRoadmap(scene, options);
  writeGraphMl(*args.get("--out"), b.graph);
  return reportRoadmap(b, roadmaps::plannerName(options.planner), *args.get("--out"));
}

}  // namespace mapf::cli
