#pragma once
// A MAPF problem from a scene and a roadmap built for it: each agent's start and goal are the
// roadmap vertices at those coordinates (the builder adds them), its radius is its shape's
// bounding radius (exact for disc and sphere agents; other shapes are planned as their
// bounding disc), its speed the scene's. CCBS uses x and y only: in 3D scenes the agents are
// kept apart as vertical cylinders of that radius (conservative).
#include <memory>

#include <mapf/model/problem.hpp>
#include <mapf/roadmaps/scene.hpp>

namespace mapf::roadmaps {

/// Throws InputError(scene file, agent line) when the roadmap has no vertex at an agent's
/// start or goal, or its dimension differs from the scene's.
Problem makeSceneProblem(const Scene& scene, std::shared_ptr<const Graph> roadmap);
/// The vertex at p (within 1e-9 in every coordinate), or kNoVertex.
VertexId vertexAt(const Graph& g, const Point& p);

}  // namespace mapf::roadmaps
