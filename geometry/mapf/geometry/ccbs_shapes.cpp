#include <mapf/geometry/ccbs_shapes.hpp>

#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include <mapf/geometry/conflict_kinds.hpp>
#include <mapf/geometry/grid_footprints.hpp>
#include <mapf/continuous/agent_graph.hpp>
#include <mapf/continuous/pair_geometry.hpp>
#include <mapf/geometry/shape.hpp>
#include <mapf/geometry/timed_pair.hpp>

namespace mapf::geometry {

namespace {

Point point3(Vector3 p) { return Point{p.x, p.y, p.z}; }

Motion motionOf(const DiscMotion& m) {
  return Motion{m.t0, m.t1, point3(m.from), point3(m.to)};
}

TimeInterval openInterval(const std::optional<Interval>& iv) {
  if (!iv) return {};
  return TimeInterval{iv->enter, iv->exit};
}

class ShapeGeometry : public PairGeometry {
 public:
  ShapeGeometry(const Problem& problem, const std::vector<double>& conflictRadius)
      : discs_(conflictRadius), cell_(Shape::rectangle(1, 1)) {
    for (int a = 0; a < problem.numAgents(); ++a) {
      const Agent& ag = problem.agents[a];
      shaped_.push_back(!ag.shape.empty());
      realRadius_.push_back(ag.radius);
      if (ag.shape.empty()) {
        const int dim = !problem.grid && problem.g().dimension() == 3 ? 3 : 2;
        shapes_.push_back(conflictRadius[a] == 0 ? Shape::point(dim)
                          : dim == 3            ? Shape::sphere(conflictRadius[a])
                                                : Shape::disc(conflictRadius[a]));
        continue;
      }
      try {
        shapes_.push_back(parseShapeSpec(ag.shape));
      } catch (const ShapeError& e) {
        throw std::invalid_argument("agent " + std::to_string(a) + ": " + e.what());
      }
      // A disc agent (radius only) is a sphere on a 3D roadmap; a shape must match the graph.
      const int dim = shapes_.back().dimension(), graphDim = problem.grid ? 2 : problem.g().dimension();
      if (dim != graphDim)
        throw std::invalid_argument("agent " + std::to_string(a) + " has the " +
                                    std::to_string(dim) + "D shape " + ag.shape + " on a " +
                                    std::to_string(graphDim) + "D " +
                                    (problem.grid ? "grid" : "roadmap"));
    }
    // Footprint ids, so that a pair's ShapePair is found without formatting its shapes.
    std::map<std::string, int> ids;
    for (const Shape& shape : shapes_)
      footprint_.push_back(ids.emplace(shape.describe(), static_cast<int>(ids.size())).first->second);
    numFootprints_ = static_cast<int>(ids.size());
    if (numFootprints_ <= kMaxIndexedFootprints)
      pairOf_.assign(static_cast<size_t>(numFootprints_) * numFootprints_, nullptr);
  }

  TimeInterval collisionInterval(int i, const DiscMotion& a, int j,
                                 const DiscMotion& b) const override {
    if (!shaped_[i] && !shaped_[j]) return discs_.collisionInterval(i, a, j, b);
    return openInterval(pair(i, j).overlapInterval(motionOf(a), motionOf(b)));
  }

  double unsafeIntervalEnd(int i, const DiscMotion& a, int j, const DiscMotion& b,
                           double precision) const override {
    if (!shaped_[i] && !shaped_[j]) return discs_.unsafeIntervalEnd(i, a, j, b, precision);
    // Exact (closed form): the open interval of unsafe start times of a's move.
    const std::optional<Interval> u =
        unsafeStartTimes(pair(i, j), point3(a.from), point3(a.to), a.t1 - a.t0, motionOf(b));
    if (!u || !(a.t0 < u->exit)) return a.t0;
    return u->exit;
  }

  TimeInterval unsafeStarts(int i, const DiscMotion& a, int j, const DiscMotion& b) const override {
    if (!shaped_[i] && !shaped_[j]) return discs_.unsafeStarts(i, a, j, b);
    return openInterval(
        unsafeStartTimes(pair(i, j), point3(a.from), point3(a.to), a.t1 - a.t0, motionOf(b)));
  }

  TimeInterval presenceOverlap(int m, const DiscMotion& a, int w, Vector3 at) const override {
    if (!shaped_[m] && !shaped_[w]) return discs_.presenceOverlap(m, a, w, at);
    return openInterval(
        pair(m, w).overlapInterval(motionOf(a), Motion::wait(point3(at), a.t0, a.t1)));
  }

  bool footprintClear(int agent, const GridMap& map, Cell a, Cell b) const override {
    if (!shaped_[agent]) {
      const double r = realRadius_[agent];
      return a == b ? discClear(map, a, r) : sweptDiscClear(map, a, b, r);
    }
    if (map.blocked(a.x, a.y) || map.blocked(b.x, b.y)) return false;
    const Shape& s = shapes_[agent];
    const ShapePair& p = cells_.get(s, cell_);
    const Motion m{0, 1, Point{double(a.x), double(a.y), 0}, Point{double(b.x), double(b.y), 0}};
    const Vec3 pa(a.x, a.y, 0), pb(b.x, b.y, 0);
    if (reachesBeyondMap(map, pa.cwiseMin(pb) + s.aabbMin(), pa.cwiseMax(pb) + s.aabbMax()))
      return false;
    // Cells the footprint can reach: within its bounding radius of the segment's box.
    const int reach = static_cast<int>(std::ceil(s.boundingRadius() + 0.5));
    for (int y = std::min(a.y, b.y) - reach; y <= std::max(a.y, b.y) + reach; ++y)
      for (int x = std::min(a.x, b.x) - reach; x <= std::max(a.x, b.x) + reach; ++x)
        if (map.blocked(x, y) &&
            p.collide(m, Motion::wait(Point{double(x), double(y), 0}, 0, 1)))
          return false;
    return true;
  }

  double reach(int agent) const override { return shapes_[agent].boundingRadius(); }
  double contactDistance(int i, int j) const override {
    return !shaped_[i] && !shaped_[j] ? discs_.contactDistance(i, j) : 0;
  }
  double headway(int i, int j) const override {
    return !shaped_[i] && !shaped_[j] ? discs_.headway(i, j) : 0;
  }

  std::string footprintKey(int agent) const override {
    if (shaped_[agent]) return shapes_[agent].describe();
    std::ostringstream s;
    s.precision(17);
    s << "radius " << realRadius_[agent];
    return s.str();
  }

 private:
  const ShapePair& pair(int i, int j) const {
    if (pairOf_.empty()) return pairs_.get(shapes_[i], shapes_[j]);
    const ShapePair*& p = pairOf_[static_cast<size_t>(footprint_[i]) * numFootprints_ + footprint_[j]];
    if (!p) p = &pairs_.get(shapes_[i], shapes_[j]);
    return *p;
  }
  // Beyond this many distinct footprints the pairs are looked up by their shapes' text.
  static constexpr int kMaxIndexedFootprints = 1024;

  DiscPairGeometry discs_;
  std::vector<Shape> shapes_;
  std::vector<char> shaped_;
  std::vector<double> realRadius_;
  Shape cell_;  // a blocked grid cell: the unit square
  mutable ShapePairCache pairs_, cells_;
  std::vector<int> footprint_;  // per agent: its footprint's id
  int numFootprints_ = 0;
  mutable std::vector<const ShapePair*> pairOf_;  // by footprint pair, once looked up
};

}  // namespace

std::unique_ptr<PairGeometry> makeCcbsShapeGeometry(const Problem& problem,
                                                    const std::vector<double>& conflictRadius) {
  return std::make_unique<ShapeGeometry>(problem, conflictRadius);
}

void registerCcbsShapes() { registerShapedGeometry(makeCcbsShapeGeometry); }

}  // namespace mapf::geometry
