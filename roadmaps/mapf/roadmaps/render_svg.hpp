#pragma once
// SVG pictures of a grid map or a scene, a roadmap, and a plan.
//
// - Static: obstacles (grey), roadmap edges (thin, light), each agent's path in its own
//   colour with its start (circle) and goal (square).
// - Animated (SMIL, plays in browsers): each agent drawn as its shape moves along its path by
//   <animateMotion> whose keyTimes are the plan's waypoint times (linear between them, so the
//   motion is the plan's constant-speed motion); a label "t = ..." advances in steps of
//   0.1 time units (coarser on long plans); the whole runs for the makespan plus one unit of
//   rest, and repeats.
// - Scenes are drawn with y up; grid maps with row 0 on top (as MovingAI maps are shown).
//   3D scenes are drawn as their x-y projection (said in a caption).
#include <string>
#include <vector>

#include <mapf/model/graph.hpp>
#include <mapf/model/grid_map.hpp>
#include <mapf/model/plan.hpp>
#include <mapf/roadmaps/scene.hpp>

namespace mapf::roadmaps {

/// What renderSvg() draws; the pointers are not owned and may be null where optional.
struct RenderInput {
  const Scene* scene = nullptr;   ///< either a scene
  const GridMap* map = nullptr;   ///< or a grid map
  const Graph* roadmap = nullptr; ///< edges to draw (optional)
  const Plan* plan = nullptr;     ///< optional; its vertices are `planGraph`'s
  const Graph* planGraph = nullptr;  ///< the graph of the plan's vertices
  /// The agents' shapes (scenes), else discs of these radii (grid maps; 0 draws a small dot).
  std::vector<double> radii;
  bool animate = false;  ///< add the agents moving along the plan (SMIL)
  std::string title;     ///< a caption (optional)
};

/// The SVG document. Throws std::invalid_argument when neither scene nor map is given or the
/// plan has no graph.
std::string renderSvg(const RenderInput& in);

}  // namespace mapf::roadmaps
