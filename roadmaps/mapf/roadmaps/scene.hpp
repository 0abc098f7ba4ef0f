#pragma once
// A geometric scene (the paper's "MAPF in Euclidean space"): a bounded workspace in 2D or 3D,
// static obstacles, and agents with a start, a goal, a shape and a speed.
//
// Scene file (YAML; JSON with the same keys is read too, as YAML contains JSON):
//   dimension: 2                          # 2 or 3 (default 2)
//   bounds: [[0, 10], [0, 6]]             # [[xmin, xmax], [ymin, ymax]] (+ [zmin, zmax] in 3D)
//   obstacles:
//     - {type: box, center: [x, y], size: [w, h], yaw: 0.3}      # yaw optional (radians)
//     - {type: circle, center: [x, y], radius: r}
//     - {type: polygon, points: [[x, y], ...]}                    # convex, absolute coordinates
//     # 3D:
//     - {type: box, center: [x, y, z], size: [w, h, d], yaw: 0}
//     - {type: sphere, center: [x, y, z], radius: r}
//     - {type: mesh, file: shelf.obj}     # relative to the scene file; its convex hull
//   agents:
//     - {start: [x, y], goal: [x, y], shape: {type: disc, radius: 0.3}, speed: 1.0}
//     - {start: [x, y], goal: [x, y], radius: 0.3}                # "radius" alone: a disc
// The shape object is geometry/shape.hpp's instance syntax (disc, box, polygon, sphere,
// capsule, mesh with points); speed defaults to 1.
//
// Every obstacle is a convex geometry::Shape placed at a reference point, so the exact timed
// queries of geometry/timed_pair.hpp apply to agent/obstacle pairs. A non-convex obstacle is
// given as several convex ones (a polygon must be convex; a mesh stands for its convex hull).
// The bounds are walls: an agent's shape must stay inside them.
#include <array>
#include <string>
#include <vector>

#include <mapf/model/graph.hpp>
#include <mapf/geometry/shape.hpp>

namespace mapf::roadmaps {

/// A static convex obstacle.
struct SceneObstacle {
  std::string type;        ///< "box", "circle", "polygon", "sphere", "mesh" as in the file
  geometry::Shape shape;   ///< relative to `at`
  Point at;                ///< the reference point (box/circle/sphere centre, polygon centroid)
  int line = 0;            ///< line of the obstacle in the scene file
};

/// An agent of a scene: where it starts and must go, its shape and speed.
struct SceneAgent {
  Point start;            ///< its start position (the reference point of its shape)
  Point goal;             ///< its goal position
  geometry::Shape shape;  ///< its shape, which translates without rotating
  double speed = 1;       ///< distance per unit time
  int line = 0;           ///< line of the agent in the scene file
};

/// A geometric scene: the workspace, its obstacles and the agents.
struct Scene {
  std::string file;  ///< path it was read from (for messages)
  int dimension = 2;  ///< 2 or 3
  std::array<std::array<double, 2>, 3> bounds{};  ///< [axis][min, max]; z is [0, 0] in 2D
  std::vector<SceneObstacle> obstacles;  ///< static, convex
  std::vector<SceneAgent> agents;        ///< agent i becomes the problem's agent i

  int numAgents() const { return static_cast<int>(agents.size()); }  ///< agents.size()
  /// The largest bounding radius of the agents' shapes.
  double maxBoundingRadius() const;
};

/// Reads a scene; throws InputError(file, line, ...) for every malformed or inconsistent
/// entry (yaml-cpp's marks give the line), and for .obj files that cannot be read.
Scene readScene(const std::string& path);
/// The same from text; `file` names it in errors, `baseDir` resolves mesh files.
Scene parseScene(const std::string& text, const std::string& file, const std::string& baseDir);

/// The vertices of a Wavefront .obj file ("v x y z" lines; the rest is ignored).
std::vector<geometry::Vec3> readObjVertices(const std::string& path);

}  // namespace mapf::roadmaps
