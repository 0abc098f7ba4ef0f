#include <mapf/geometry/grid_footprints.hpp>

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <mapf/search/footprint_geometry.hpp>
#include <mapf/geometry/shape.hpp>
#include <mapf/geometry/shaped_validation.hpp>
#include <mapf/geometry/timed_pair.hpp>

namespace mapf::geometry {

namespace {

Motion unitStep(const StepMotion& m) { return Motion{0, 1, m.from, m.to}; }

}  // namespace

bool reachesBeyondMap(const GridMap& map, const Vec3& lo, const Vec3& hi) {
  return lo.x() < -1.5 || lo.y() < -1.5 || hi.x() > map.width() + 0.5 ||
         hi.y() > map.height() + 0.5;
}

namespace {

class ShapeFootprints : public FootprintGeometry {
 public:
  explicit ShapeFootprints(const Problem& problem)
      : discs_(problem), cell_(Shape::rectangle(1, 1)) {
    std::map<std::string, int> index;
    for (int a = 0; a < problem.numAgents(); ++a) {
      const Agent& agent = problem.agents[a];
      const bool shaped = !agent.shape.empty();
      std::ostringstream key;
      key.precision(17);
      if (shaped)
        key << "shape " << agent.shape;
      else
        key << "radius " << agent.radius;
      auto it = index.emplace(key.str(), static_cast<int>(footprints_.size())).first;
      footprint_.push_back(it->second);
      if (it->second != static_cast<int>(footprints_.size())) continue;
      try {
        footprints_.push_back({shaped, agentShape(agent, 2), a});
      } catch (const ShapeError& e) {
        throw std::invalid_argument("agent " + std::to_string(a) + ": " + e.what());
      }
      if (footprints_.back().shape.dimension() != 2)
        throw std::invalid_argument("agent " + std::to_string(a) + " has the 3D shape " +
                                    agent.shape + " on a grid");
    }
  }

  int numFootprints() const override { return static_cast<int>(footprints_.size()); }
  int footprintOf(int agent) const override { return footprint_[agent]; }
  std::string describe(int f) const override { return footprints_[f].shape.describe(); }
  double boundingRadius(int f) const override { return footprints_[f].shape.boundingRadius(); }

  bool collide(int fa, const StepMotion& a, int fb, const StepMotion& b) const override {
    const Footprint &x = footprints_[fa], &y = footprints_[fb];
    if (!x.shaped && !y.shaped)
      return discs_.collide(discs_.footprintOf(x.agent), a, discs_.footprintOf(y.agent), b);
    return pairs_.get(x.shape, y.shape).overlapInterval(unitStep(a), unitStep(b)).has_value();
  }

  bool clear(int f, const GridMap& map, Cell a, Cell b) const override {
    const Footprint& fp = footprints_[f];
    if (!fp.shaped) return discs_.clear(discs_.footprintOf(fp.agent), map, a, b);
    if (map.blocked(a.x, a.y) || map.blocked(b.x, b.y)) return false;
    // As the validator's blocked-cell sweep: every blocked cell the swept box can reach.
    const Shape& s = fp.shape;
    const ShapePair& pair = cells_.get(s, cell_);
    const Point p{double(a.x), double(a.y), 0}, q{double(b.x), double(b.y), 0};
    const Motion motion = a == b ? Motion::wait(p, 0, 1) : Motion::move(p, q, 0, 1);
    const Vec3 lo = toVec(p).cwiseMin(toVec(q)) + s.aabbMin();
    const Vec3 hi = toVec(p).cwiseMax(toVec(q)) + s.aabbMax();
    if (reachesBeyondMap(map, lo, hi)) return false;
    for (int y = static_cast<int>(std::floor(lo.y() - 0.5));
         y <= static_cast<int>(std::ceil(hi.y() + 0.5)); ++y)
      for (int x = static_cast<int>(std::floor(lo.x() - 0.5));
           x <= static_cast<int>(std::ceil(hi.x() + 0.5)); ++x)
        if (map.blocked(x, y) &&
            pair.collide(motion, Motion::wait(Point{double(x), double(y), 0}, 0, 1)))
          return false;
    return true;
  }

 private:
  struct Footprint {
    bool shaped;
    Shape shape;
    int agent;  // the first agent with this footprint
  };
  DiscFootprints discs_;
  std::vector<Footprint> footprints_;
  std::vector<int> footprint_;
  Shape cell_;  // a blocked grid cell: the unit square
  mutable ShapePairCache pairs_, cells_;
};

}  // namespace

std::unique_ptr<FootprintGeometry> makeGridFootprints(const Problem& problem) {
  return std::make_unique<ShapeFootprints>(problem);
}

void registerGridFootprints() { registerFootprintGeometry(makeGridFootprints); }

}  // namespace mapf::geometry
