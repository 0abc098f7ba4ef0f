#pragma once
// mapf's own instance file (JSON):
// {
//   "name": "corridor swap",                            (optional; becomes Problem::scenName)
//   "map": "maps/x.map"  or  "roadmap": "r.graphml",   (relative to the instance file)
//   "neighborhood": 4,                                  (grids: 4 | 8 | 16 | 32; default 4)
//   "edge_weights": "file" | "length",                  (roadmaps; default "file")
//   "agents": [{"start": [x, y] or vertex id, "goal": same, "radius": r, "speed": s,
//               "shape": {"type": "box", "size": [w, h], "yaw": a}}, ...],
//   "rules": {"forbid": ["vertex", "edge", "swapping"], "at_target": "stay"|"disappear",
//             "objective": "soc"|"makespan"|"fuel"}
// }
// Exactly one of "map" and "roadmap". On grids a position is the cell [x, y] (x = column,
// y = row) and must be passable; on roadmaps it is a vertex id (document order of the
// GraphML nodes) or the vertex's coordinates [x, y] ([x, y, z] in 3D). "radius" >= 0
// (default 0), "speed" > 0 (default 1). "edge_weights": "length" makes every roadmap edge
// weigh its Euclidean length, ignoring the file's weights (Continuous-CBS roadmaps carry
// OMPL's default weight 1 on every edge, but Continuous-CBS plans with the lengths). "rules" and each of its keys are optional (defaults:
// forbid vertex, edge, swapping; stay at target; sum of costs); "forbid" is a list of
// conflict kind names (or one comma-separated string), closed under dominance; [] forbids
// nothing. Problem::mapName is the map's file name; Problem::scenName is "name" when given,
// else the instance's file name.
// "shape" makes the agent a large agent (lib/io/shape_spec.hpp has every form: disc, box,
// polygon in 2D; sphere, box, capsule, mesh in 3D); it must have the dimension of the map
// (grids are 2D), sets Agent::shape to the compact text and Agent::radius to the shape's
// bounding radius, and excludes "radius" ("radius" alone means a disc).
// Unknown keys are an error (typos must not pass silently).
#include <string>

#include <mapf/model/problem.hpp>

namespace mapf {

/// Reads an instance file. Throws InputError with the file and line of the offending value.
Problem readInstance(const std::string& path);

}  // namespace mapf
