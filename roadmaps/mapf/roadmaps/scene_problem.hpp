#pragma once
// A MAPF problem from a scene and a roadmap built for it: each agent's start and goal are the
// roadmap vertices at those coordinates (the builder adds them), its radius is its shape's
// bounding radius and its speed the scene's. Disc and sphere agents are exact as that radius;
// every other shape is also given as Agent::shape (Shape::describe), which CCBS plans and the
// validator checks exactly once mapf::geometry::registerShapedAgents() has run.
#include <memory>

#include <mapf/model/problem.hpp>
#include <mapf/roadmaps/scene.hpp>

namespace mapf::roadmaps {

/// The scene's agents on `roadmap` (built for this scene), with the default Rules.
/// Throws InputError(scene file, agent line) when the roadmap has no vertex at an agent's
/// start or goal, or its dimension differs from the scene's.
Problem makeSceneProblem(const Scene& scene, std::shared_ptr<const Graph> roadmap);
/// A graph of the scene's agents' starts and goals alone (one vertex per distinct point, no
/// edges): the graph of makeSceneProblem before any roadmap, for a plan that brings its own
/// positions (io/plan_io.hpp readFreeSpacePlan).
std::shared_ptr<const Graph> endpointGraph(const Scene& scene);
/// The vertex at p (within 1e-9 in every coordinate), or kNoVertex.
VertexId vertexAt(const Graph& g, const Point& p);

}  // namespace mapf::roadmaps
