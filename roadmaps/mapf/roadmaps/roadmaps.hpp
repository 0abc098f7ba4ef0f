#pragma once
/// \file roadmaps.hpp
/// \brief Build a roadmap, then solve: geometric scenes, OMPL roadmaps for them, the MAPF
/// problem of a scene and the obstacle check of its plans (link mapf::roadmaps).
///
/// - readScene() reads a scene file (YAML or JSON): bounds, convex obstacles, agents with a
///   start, a goal, a shape and a speed;
/// - buildRoadmap() builds one OMPL roadmap (PRM, PRM*, LazyPRM, SPARS2; RoadmapOptions) that
///   every agent may use: it is free for the largest agent's bounding disc, and each agent's
///   start and goal are vertices of it;
/// - makeSceneProblem() makes the Problem: agents on those vertices with their exact shapes;
/// - mapf::solve() with "ccbs" plans it once mapf::geometry::registerShapedAgents() has run;
/// - mapf::validate() checks the agents against each other, checkObstacles() against the
///   obstacles and the bounds; renderSvg() draws the scene, the roadmap and the plan.
///
/// \code
///   #include <mapf/roadmaps/roadmaps.hpp>
///   mapf::roadmaps::Scene scene = mapf::roadmaps::readScene("warehouse.yaml");
///   mapf::roadmaps::RoadmapOptions options;  // PRM, 200 vertices, seed 1
///   auto graph = std::make_shared<const mapf::Graph>(mapf::roadmaps::buildRoadmap(scene, options).graph);
///   mapf::Problem problem = mapf::roadmaps::makeSceneProblem(scene, graph);
///   mapf::geometry::registerShapedAgents();
///   mapf::SolveResult r = mapf::solve(problem, "ccbs", 30.0);
///   bool ok = r.status == mapf::SolveStatus::Solved && mapf::validate(problem, r.plan).valid &&
///             mapf::roadmaps::checkObstacles(scene, *graph, r.plan).empty();
/// \endcode
///
/// examples/cpp/fleet.cpp is this as a complete program; docs/roadmaps.md describes the scene
/// files and the roadmap builder.

/// \namespace mapf::roadmaps
/// \brief Geometric scenes and OMPL roadmaps (mapf::roadmaps).

#include <mapf/geometry/register.hpp>
#include <mapf/mapf.hpp>
#include <mapf/roadmaps/obstacle_check.hpp>
#include <mapf/roadmaps/ompl_roadmap.hpp>
#include <mapf/roadmaps/render_svg.hpp>
#include <mapf/roadmaps/scene.hpp>
#include <mapf/roadmaps/scene_problem.hpp>
