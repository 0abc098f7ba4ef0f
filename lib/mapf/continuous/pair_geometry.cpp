#include <mapf/continuous/pair_geometry.hpp>

#include <algorithm>

#include <sstream>

#include <mapf/continuous/agent_graph.hpp>
#include <mapf/continuous/point_headway.hpp>

namespace mapf {

namespace {
DiscMotion withRadius(DiscMotion m, double r) {
  m.radius = r;
  return m;
}
ShapedGeometryFactory& registeredFactory() {
  static ShapedGeometryFactory f;
  return f;
}
}  // namespace

TimeInterval DiscPairGeometry::collisionInterval(int i, const DiscMotion& a, int j,
                                                 const DiscMotion& b) const {
  if (points(i, j)) {
    const HeadwayGaps gaps = headwayGaps(a, b);
    if (!gaps.collide(headway_)) return {};
    const double t = std::max(gaps.firstA, gaps.firstB);
    return {t, t + headway_};
  }
  return mapf::collisionInterval(withRadius(a, radii_[i]), withRadius(b, radii_[j]));
}

double DiscPairGeometry::unsafeIntervalEnd(int i, const DiscMotion& a, int j,
                                           const DiscMotion& b, double precision) const {
  if (points(i, j)) {  // closed form: a delayed by d collides for d in (lo - h, hi + h)
    const HeadwayGaps gaps = headwayGaps(a, b);
    return gaps.collide(headway_) ? a.t0 + gaps.hi + headway_ : a.t0;
  }
  return mapf::unsafeIntervalEnd(withRadius(a, radii_[i]), withRadius(b, radii_[j]), precision);
}

TimeInterval DiscPairGeometry::unsafeStarts(int i, const DiscMotion& a, int j,
                                            const DiscMotion& b) const {
  if (points(i, j)) {  // a delayed by d collides for d in (lo - h, hi + h)
    const HeadwayGaps gaps = headwayGaps(a, b);
    if (gaps.empty()) return {};
    return {a.t0 + gaps.lo - headway_, a.t0 + gaps.hi + headway_};
  }
  return mapf::unsafeStarts(withRadius(a, radii_[i]), withRadius(b, radii_[j]));
}

double DiscPairGeometry::contactDistance(int i, int j) const {
  return std::max(0.0, radii_[i] + radii_[j] - kOverlapTolerance);
}

TimeInterval DiscPairGeometry::presenceOverlap(int m, const DiscMotion& a, int w, Vector3 at) const {
  if (points(m, w)) {
    const double t = passageTime(a, at);
    if (!(t < kInf)) return {};
    return {t - headway_, (a.waiting() ? a.t1 : t) + headway_};
  }
  return mapf::presenceOverlap(withRadius(a, radii_[m]), at, radii_[w]);
}

bool DiscPairGeometry::footprintClear(int agent, const GridMap& map, Cell a, Cell b) const {
  if (a.x == b.x && a.y == b.y) return discClear(map, a, radii_[agent]);
  return sweptDiscClear(map, a, b, radii_[agent]);
}

std::string DiscPairGeometry::footprintKey(int agent) const {
  std::ostringstream s;
  s.precision(17);
  s << "disc:" << radii_[agent];
  return s.str();
}

void registerShapedGeometry(ShapedGeometryFactory factory) {
  registeredFactory() = std::move(factory);
}

const ShapedGeometryFactory* shapedGeometryFactory() {
  return registeredFactory() ? &registeredFactory() : nullptr;
}

}  // namespace mapf
