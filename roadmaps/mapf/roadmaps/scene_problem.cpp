#include <mapf/roadmaps/scene_problem.hpp>

#include <cmath>

#include <mapf/util/input_error.hpp>

namespace mapf::roadmaps {

VertexId vertexAt(const Graph& g, const Point& p) {
  constexpr double eps = 1e-9;
  for (VertexId v = 0; v < g.numVertices(); ++v) {
    const Point& q = g.position(v);
    if (std::fabs(q.x - p.x) <= eps && std::fabs(q.y - p.y) <= eps && std::fabs(q.z - p.z) <= eps)
      return v;
  }
  return kNoVertex;
}

std::shared_ptr<const Graph> endpointGraph(const Scene& scene) {
  auto g = std::make_shared<Graph>(scene.dimension);
  for (const SceneAgent& a : scene.agents)
    for (const Point& p : {a.start, a.goal})
      if (vertexAt(*g, p) == kNoVertex) g->addVertex(p);
  return g;
}

Problem makeSceneProblem(const Scene& scene, std::shared_ptr<const Graph> roadmap) {
  if (roadmap->dimension() != scene.dimension)
    throw InputError(scene.file, 0,
                     "the roadmap is " + std::to_string(roadmap->dimension()) + "D, the scene " +
                         std::to_string(scene.dimension) + "D");
  std::vector<Agent> agents;
  for (int i = 0; i < scene.numAgents(); ++i) {
    const SceneAgent& s = scene.agents[i];
    Agent a;
    a.start = vertexAt(*roadmap, s.start);
    a.goal = vertexAt(*roadmap, s.goal);
    for (const auto& [v, what] : {std::pair{a.start, "start"}, std::pair{a.goal, "goal"}})
      if (v == kNoVertex)
        throw InputError(scene.file, s.line,
                         "agent " + std::to_string(i) + ": the roadmap has no vertex at its " +
                             what + " (build the roadmap from this scene: mapf roadmap build)");
    // Discs and spheres are exact as a radius; other shapes go to the solver as they are
    // (CCBS plans them exactly with the geometry module), with their bounding radius.
    a.radius = s.shape.boundingRadius();
    const geometry::ShapeKind kind = s.shape.kind();
    if (kind != geometry::ShapeKind::Disc && kind != geometry::ShapeKind::Sphere &&
        kind != geometry::ShapeKind::Point)
      a.shape = s.shape.describe();
    a.speed = s.speed;
    agents.push_back(a);
  }
  return makeGraphProblem(std::move(roadmap), std::move(agents));
}

}  // namespace mapf::roadmaps
