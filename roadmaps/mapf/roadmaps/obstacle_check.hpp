#pragma once
// The obstacle check of a plan in a scene: no agent's shape (its own shape, not its bounding
// disc) overlaps an obstacle, or leaves the bounds, at any time along its path.
//
// Exact and continuous: each waiting or moving segment of the path (constant velocity
// between waypoints, then resting at the last waypoint forever, as under stay-at-target) is
// tested against each obstacle with geometry's closed-form overlap interval of the agent's
// shape and the obstacle's (convex shapes, Minkowski difference; a collision is a
// penetration depth > 1e-9, touching is allowed). Contacts with one obstacle on consecutive
// segments are merged into one interval.
//
// Errors read "agent 2: touches obstacle 3 (box) at t in [4.1, 4.6]" and
// "agent 0: leaves the bounds at t = 2.5". Paths too broken to simulate (unknown vertex,
// times not increasing) are left to the timed-plan validator.
#include <string>
#include <vector>

#include <mapf/model/graph.hpp>
#include <mapf/model/plan.hpp>
#include <mapf/api/validate.hpp>
#include <mapf/model/problem.hpp>
#include <mapf/roadmaps/scene.hpp>

namespace mapf::roadmaps {

/// One line per contact; empty when the plan keeps clear of every obstacle. `graph` gives
/// the positions of the plan's vertices; path i is agent i's, with shapes[i] (extra paths
/// beyond the shapes are not checked).
std::vector<std::string> checkObstacles(const Scene& scene, const Graph& graph, const Plan& plan,
                                        const std::vector<geometry::Shape>& shapes);
/// The same with the scene's own agent shapes.
std::vector<std::string> checkObstacles(const Scene& scene, const Graph& graph, const Plan& plan);
/// The same with the problem's agents as they are (their shape, else a disc or sphere of their
/// radius, as the validator sees them: geometry::agentShape), so that a --shape or --radius
/// given for the problem is what is checked against the obstacles.
std::vector<std::string> checkObstacles(const Scene& scene, const Problem& problem, const Plan& plan);

/// Adds checkObstacles(scene, problem, plan)'s contacts to `report` as errors (then invalid).
void appendObstacleContacts(ValidationReport& report, const Scene& scene, const Problem& problem,
                            const Plan& plan);
/// `mapf validate --scene`: mapf::validate, then the obstacle check with the problem's shapes.
ValidationReport validateInScene(const Scene& scene, const Problem& problem, const Plan& plan,
                                 const ValidateOptions& options = {});

}  // namespace mapf::roadmaps
