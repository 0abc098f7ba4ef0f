#pragma once
// Probabilistic roadmaps for a scene, built with OMPL (PRM, PRM*, LazyPRM, SPARS2).
//
// One roadmap serves every agent of the scene: it is valid for a disc (a sphere in 3D) of
// the LARGEST BOUNDING RADIUS of the agents' shapes, which contains every agent's shape at
// any position. So every vertex and edge is usable by every agent (a non-disc agent is
// treated as its bounding disc; narrow passages that only a thin box could pass are lost).
//
// - State space: OMPL's RealVectorStateSpace in 2 or 3 dimensions with the scene's bounds.
// - State validity: FCL discrete collision of that disc/sphere with every obstacle, and the
//   disc inside the bounds (SceneCollision::fclStateValid).
// - Motion validity: exact and continuous, not sampled: the disc's swept volume along the
//   segment against every obstacle, in closed form (geometry's ShapePair: a line through a
//   convex Minkowski difference). No resolution parameter; touching is allowed, overlap by
//   more than 1e-9 is not.
// - Construction: to a number of planner vertices (deterministic for a seed: the planner
//   grows its roadmap until it has N milestones, checked after every sample) or for a time
//   (not reproducible). PRM and PRM* run PRM::growRoadmap (sampling and connecting, no
//   expansion step, whose timing is wall-clock based). LazyPRM adds milestones without
//   checking edges; after construction every LazyPRM edge is checked with the motion
//   validator and the invalid ones are dropped. SPARS2 runs constructRoadmap until N guards
//   or its max-failures stop (it stops on its own once the space is covered).
// - ompl::RNG::setSeed(seed) is called before any OMPL object is created, so equal seeds give
//   equal roadmaps (byte-identical GraphML) when built to a vertex count.
// - Terminals: every agent's start and goal becomes a vertex (points shared by agents are
//   one vertex), joined to its `terminalNeighbors` nearest vertices that it sees (the motion
//   is valid), scanning vertices nearest first.
// - Edge weight = Euclidean length (mapf::Graph::addEdge).
#include <string>
#include <vector>

#include <mapf/model/graph.hpp>
#include <mapf/roadmaps/scene.hpp>

namespace mapf::roadmaps {

/// The OMPL planner that builds the roadmap.
enum class RoadmapPlanner {
  Prm,      ///< "prm": ompl::geometric::PRM
  PrmStar,  ///< "prmstar": ompl::geometric::PRMstar
  LazyPrm,  ///< "lazyprm": ompl::geometric::LazyPRM (edges checked afterwards)
  Spars2,   ///< "spars2": ompl::geometric::SPARStwo (a sparse roadmap)
};
/// Sets `out` from "prm", "prmstar", "lazyprm", "spars2"; false (out unchanged) when unknown.
bool parseRoadmapPlanner(const std::string& name, RoadmapPlanner& out);
/// The name parseRoadmapPlanner() reads.
const char* plannerName(RoadmapPlanner p);

/// How buildRoadmap() builds (`mapf roadmap build` flags: --planner, --vertices, --time,
/// --seed, --neighbors).
struct RoadmapOptions {
  RoadmapPlanner planner = RoadmapPlanner::Prm;  ///< the OMPL planner
  int vertices = 200;        ///< planner vertices to build (when timeSeconds == 0)
  double timeSeconds = 0;    ///< > 0: build for this long instead of to a vertex count
  unsigned seed = 1;         ///< OMPL's seed (0 is not allowed by OMPL; taken as 1)
  int terminalNeighbors = 10;  ///< nearest visible vertices each start and goal is joined to
  double maxSeconds = 60;    ///< safety stop when building to a vertex count
};

/// A roadmap built for a scene, with what the build did.
struct RoadmapBuild {
  Graph graph{2};                ///< the roadmap; edge weights are Euclidean lengths
  std::vector<VertexId> starts;  ///< per agent, its start vertex
  std::vector<VertexId> goals;   ///< per agent, its goal vertex
  std::vector<int> unreachable;  ///< agents whose goal is not reachable from the start
  int plannerVertices = 0;       ///< vertices the planner made (before terminals)
  int droppedEdges = 0;          ///< LazyPRM edges found invalid and dropped
  double seconds = 0;            ///< construction time, terminals included
  bool stoppedByTime = false;    ///< maxSeconds stopped a vertex-count build
  double radius = 0;             ///< radius of the disc (sphere) the roadmap is free for
};

/// Builds the roadmap. Throws InputError(scene file, agent line) when an agent's start or
/// goal is not valid for the roadmap's disc (overlaps an obstacle or leaves the bounds).
RoadmapBuild buildRoadmap(const Scene& scene, const RoadmapOptions& options);

/// The defaults used when a command needs a roadmap and none is given: PRM, 200 vertices,
/// seed 1.
RoadmapOptions defaultRoadmapOptions();

}  // namespace mapf::roadmaps
