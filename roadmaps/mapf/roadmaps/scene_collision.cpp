#include <mapf/roadmaps/scene_collision.hpp>

#include <algorithm>
#include <limits>

#include <mapf/geometry/fcl_shape.hpp>

namespace mapf::roadmaps {

using geometry::Motion;
using geometry::Vec3;
using geometry::toVec;

SceneCollision::SceneCollision(const Scene& scene, const geometry::Shape& shape)
    : scene_(scene), shape_(shape), shapeFcl_(geometry::fclGeometry(shape)) {
  for (const SceneObstacle& o : scene.obstacles) {
    Obstacle ob;
    ob.at = o.at;
    ob.lo = toVec(o.at) + o.shape.aabbMin();
    ob.hi = toVec(o.at) + o.shape.aabbMax();
    ob.pair = std::make_shared<geometry::ShapePair>(shape, o.shape);
    ob.fcl = geometry::fclGeometry(o.shape);
    ob.fclPose = geometry::fclPose(o.shape, toVec(o.at));
    obstacles_.push_back(std::move(ob));
  }
}

bool SceneCollision::insideBounds(const Point& p) const {
  const Vec3 lo = toVec(p) + shape_.aabbMin(), hi = toVec(p) + shape_.aabbMax();
  for (int a = 0; a < scene_.dimension; ++a)
    if (lo[a] < scene_.bounds[a][0] || hi[a] > scene_.bounds[a][1]) return false;
  return true;
}

// Whether the axis-aligned box swept by the shape along a -> b meets the obstacle's box
// (a cheap filter before the exact query).
bool SceneCollision::boxesMeet(const Obstacle& o, const Point& a, const Point& b) const {
  const Vec3 lo = toVec(a).cwiseMin(toVec(b)) + shape_.aabbMin();
  const Vec3 hi = toVec(a).cwiseMax(toVec(b)) + shape_.aabbMax();
  for (int k = 0; k < scene_.dimension; ++k)
    if (hi[k] < o.lo[k] || lo[k] > o.hi[k]) return false;
  return true;
}

bool SceneCollision::stateValid(const Point& p) const {
  if (!insideBounds(p)) return false;
  for (const Obstacle& o : obstacles_)
    if (boxesMeet(o, p, p) && o.pair->collideAt(toVec(p), toVec(o.at))) return false;
  return true;
}

bool SceneCollision::fclStateValid(const Point& p) const {
  if (!insideBounds(p)) return false;
  const fcl::CollisionObjectd agent(shapeFcl_, geometry::fclPose(shape_, toVec(p)));
  for (const Obstacle& o : obstacles_) {
    if (!boxesMeet(o, p, p)) continue;
    const fcl::CollisionObjectd obstacle(o.fcl, o.fclPose);
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    if (fcl::collide(&agent, &obstacle, request, result) > 0) return false;
  }
  return true;
}

bool SceneCollision::motionValid(const Point& a, const Point& b) const {
  // The bounds are a box and the shape's box moves linearly: checking both ends suffices.
  if (!insideBounds(a) || !insideBounds(b)) return false;
  const Motion m = Motion::move(a, b, 0, 1);
  for (const Obstacle& o : obstacles_)
    if (boxesMeet(o, a, b) && o.pair->collide(m, Motion::wait(o.at, 0, 1))) return false;
  return true;
}

std::optional<double> SceneCollision::firstContact(const Point& a, const Point& b) const {
  double first = std::numeric_limits<double>::infinity();
  const Vec3 pa = toVec(a), d = toVec(b) - toVec(a);
  // Leaving the bounds: the first s at which a coordinate of the shape's box passes a wall.
  for (int k = 0; k < scene_.dimension; ++k) {
    const double lo = scene_.bounds[k][0] - shape_.aabbMin()[k];
    const double hi = scene_.bounds[k][1] - shape_.aabbMax()[k];
    if (pa[k] < lo || pa[k] > hi) return 0.0;
    if (d[k] > 0 && pa[k] + d[k] > hi) first = std::min(first, (hi - pa[k]) / d[k]);
    if (d[k] < 0 && pa[k] + d[k] < lo) first = std::min(first, (lo - pa[k]) / d[k]);
  }
  const Motion m = Motion::move(a, b, 0, 1);
  for (const Obstacle& o : obstacles_) {
    if (!boxesMeet(o, a, b)) continue;
    if (auto in = o.pair->overlapInterval(m, Motion::wait(o.at, 0, 1))) first = std::min(first, in->enter);
  }
  if (first > 1) return std::nullopt;
  return std::max(0.0, first);
}

std::optional<geometry::Interval> SceneCollision::obstacleOverlap(int i, const Motion& motion) const {
  const Obstacle& o = obstacles_[i];
  if (!boxesMeet(o, motion.from, motion.to)) return std::nullopt;
  return o.pair->overlapInterval(motion, Motion::wait(o.at, motion.t0, motion.t1));
}

}  // namespace mapf::roadmaps
