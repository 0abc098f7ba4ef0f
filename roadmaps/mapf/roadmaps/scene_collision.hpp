#pragma once
// One agent shape against a scene's obstacles and bounds: the collision tests behind the
// roadmap builder (state and motion validity) and the obstacle check of plans.
//
// - Obstacles: exact, through geometry's ShapePair (the Minkowski difference of the agent's
//   shape and the obstacle's, a convex region; a motion's overlap interval in closed form).
//   A collision needs penetration depth > geometry::kOverlapTolerance (1e-9): touching is
//   allowed, as in the validators.
// - Bounds: every point of the shape must lie inside the bounds (they are walls); the shape's
//   axis-aligned box is used, which is exact for discs, spheres and axis-aligned boxes.
// - fclStateValid: the same state test through FCL (the shape as an FCL geometry against each
//   obstacle's), used by the OMPL state-validity checker. FCL counts contact within about
//   1e-6 as a collision, so it never accepts a state the exact test rejects.
#include <fcl/fcl.h>

#include <memory>
#include <optional>
#include <vector>

#include <mapf/roadmaps/scene.hpp>
#include <mapf/geometry/timed_pair.hpp>

namespace mapf::roadmaps {

class SceneCollision {
 public:
  SceneCollision(const Scene& scene, const geometry::Shape& shape);

  const geometry::Shape& shape() const { return shape_; }
  /// The shape with its reference point at p lies inside the bounds.
  bool insideBounds(const Point& p) const;
  /// Inside the bounds and overlapping no obstacle (exact).
  bool stateValid(const Point& p) const;
  /// The same through FCL discrete collision (conservative, see above).
  bool fclStateValid(const Point& p) const;
  /// The straight motion a -> b stays inside the bounds and its swept shape overlaps no
  /// obstacle (exact; the endpoints included).
  bool motionValid(const Point& a, const Point& b) const;
  /// The first fraction s in [0, 1] of the motion a -> b at which the shape overlaps an
  /// obstacle (or leaves the bounds), or nullopt when the motion is valid.
  std::optional<double> firstContact(const Point& a, const Point& b) const;
  /// The time interval in which `motion` overlaps obstacle `i` (depth > tolerance), if any.
  std::optional<geometry::Interval> obstacleOverlap(int i, const geometry::Motion& motion) const;
  int numObstacles() const { return static_cast<int>(obstacles_.size()); }

 private:
  struct Obstacle {
    Point at;
    geometry::Vec3 lo, hi;  // axis-aligned box, absolute
    std::shared_ptr<geometry::ShapePair> pair;  // (agent shape, obstacle shape)
    std::shared_ptr<fcl::CollisionGeometryd> fcl;
    fcl::Transform3d fclPose;
  };
  bool boxesMeet(const Obstacle& o, const Point& a, const Point& b) const;

  const Scene& scene_;
  geometry::Shape shape_;
  std::shared_ptr<fcl::CollisionGeometryd> shapeFcl_;
  std::vector<Obstacle> obstacles_;
};

}  // namespace mapf::roadmaps
