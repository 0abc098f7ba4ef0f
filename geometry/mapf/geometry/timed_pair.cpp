#include <mapf/geometry/timed_pair.hpp>

#include <algorithm>
#include <stdexcept>

namespace mapf::geometry {

Vec3 Motion::velocity() const {
  if (isWait() || !(t1 > t0)) return Vec3::Zero();
  return (toVec(to) - toVec(from)) / (t1 - t0);
}

Vec3 Motion::positionAt(double t) const {
  if (isWait() || !(t1 > t0)) return toVec(from);
  return toVec(from) + velocity() * (t - t0);
}

namespace {

// The Minkowski difference B (+) (-A) of the two shapes' cores, grown by both radii.
ConvexRegion minkowskiDifference(const Shape& a, const Shape& b) {
  if (a.dimension() != b.dimension())
    throw std::invalid_argument("a 2D shape (" + a.describe() + ") and a 3D shape (" +
                                b.describe() + ") cannot be paired");
  std::vector<Vec3> points;
  points.reserve(a.core().size() * b.core().size());
  for (const Vec3& q : b.core())
    for (const Vec3& p : a.core()) points.push_back(q - p);
  return ConvexRegion(a.dimension(), points, a.roundRadius() + b.roundRadius());
}

}  // namespace

ShapePair::ShapePair(const Shape& a, const Shape& b, double overlapTolerance)
    : a_(a),
      b_(b),
      tolerance_(overlapTolerance),
      overlap_(minkowskiDifference(a, b)),
      collision_(overlap_.shrunk(overlapTolerance)) {}

bool ShapePair::collideAt(const Vec3& pa, const Vec3& pb) const {
  return collision_.contains(pa - pb);
}

namespace {

struct RelativeMotion {
  double lo, hi;  // the common time window
  Vec3 r0, d;     // relative position at lo, relative velocity
};

std::optional<RelativeMotion> relative(const Motion& a, const Motion& b) {
  const double lo = std::max(a.t0, b.t0), hi = std::min(a.t1, b.t1);
  if (!(lo <= hi)) return std::nullopt;
  return RelativeMotion{lo, hi, a.positionAt(lo) - b.positionAt(lo), a.velocity() - b.velocity()};
}

}  // namespace

bool ShapePair::collide(const Motion& a, const Motion& b) const {
  const auto rel = relative(a, b);
  if (!rel) return false;
  if (rel->lo == rel->hi) return collision_.contains(rel->r0);
  return collision_.lineInside(rel->r0, rel->d, 0, rel->hi - rel->lo).has_value();
}

std::optional<Interval> ShapePair::overlapInterval(const Motion& a, const Motion& b) const {
  const auto rel = relative(a, b);
  if (!rel) return std::nullopt;
  if (rel->lo == rel->hi) {
    if (!collision_.contains(rel->r0)) return std::nullopt;
    return Interval{rel->lo, rel->lo};
  }
  const double width = rel->hi - rel->lo;
  const auto exact = overlap_.lineInside(rel->r0, rel->d, 0, width);
  if (!exact || !collision_.lineInside(rel->r0, rel->d, 0, width)) return std::nullopt;
  // Clamped: lo + (hi - lo) may round past hi.
  return Interval{std::max(rel->lo, rel->lo + exact->enter), std::min(rel->hi, rel->lo + exact->exit)};
}

const ShapePair& ShapePairCache::get(const Shape& a, const Shape& b) {
  auto& slot = pairs_[{a.describe(), b.describe()}];
  if (!slot) slot = std::make_unique<ShapePair>(a, b, tolerance_);
  return *slot;
}

std::optional<Interval> overlapInterval(const Shape& a, const Motion& ma, const Shape& b,
                                        const Motion& mb) {
  return ShapePair(a, b).overlapInterval(ma, mb);
}

}  // namespace mapf::geometry
