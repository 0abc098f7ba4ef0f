#include <mapf/search/footprint_geometry.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include <mapf/continuous/agent_graph.hpp>
#include <mapf/continuous/disc_motion.hpp>

namespace mapf {

namespace {

FootprintGeometryFactory& registeredFactory() {
  static FootprintGeometryFactory f;
  return f;
}

DiscMotion discMotion(const StepMotion& m, double radius) {
  return DiscMotion{Vector3{m.from.x, m.from.y}, Vector3{m.to.x, m.to.y}, 0, 1, radius};
}

}  // namespace

bool pointsMeet(const StepMotion& a, const StepMotion& b) {
  // Relative position r(s) = r0 + s d over s in [0, 1].
  const double r0x = a.from.x - b.from.x, r0y = a.from.y - b.from.y;
  const double dx = (a.to.x - a.from.x) - (b.to.x - b.from.x);
  const double dy = (a.to.y - a.from.y) - (b.to.y - b.from.y);
  constexpr double kTol = 1e-9;
  const double dd = dx * dx + dy * dy;
  if (dd == 0) return std::hypot(r0x, r0y) <= kTol;
  const double s = std::clamp(-(r0x * dx + r0y * dy) / dd, 0.0, 1.0);
  return std::hypot(r0x + s * dx, r0y + s * dy) <= kTol;
}

DiscFootprints::DiscFootprints(const Problem& problem) {
  std::map<double, int> index;
  for (const Agent& a : problem.agents) {
    auto it = index.emplace(a.radius, static_cast<int>(radii_.size())).first;
    if (it->second == static_cast<int>(radii_.size())) radii_.push_back(a.radius);
    footprint_.push_back(it->second);
  }
}

std::string DiscFootprints::describe(int footprint) const {
  if (!(radii_[footprint] > 0)) return "point";
  std::ostringstream s;
  s << "disc " << radii_[footprint];
  return s.str();
}

bool DiscFootprints::collide(int fa, const StepMotion& a, int fb, const StepMotion& b) const {
  const double ra = radii_[fa], rb = radii_[fb];
  if (!(ra > 0) && !(rb > 0)) return pointsMeet(a, b);
  return mapf::collide(discMotion(a, ra), discMotion(b, rb));
}

bool DiscFootprints::clear(int footprint, const GridMap& map, Cell a, Cell b) const {
  const double r = radii_[footprint];
  if (map.blocked(a.x, a.y) || map.blocked(b.x, b.y)) return false;
  if (!(r > 0)) return true;  // a point: the grid graph's edges already keep it clear
  return a == b ? discClear(map, a, r) : sweptDiscClear(map, a, b, r);
}

void registerFootprintGeometry(FootprintGeometryFactory factory) {
  registeredFactory() = std::move(factory);
}

std::unique_ptr<FootprintGeometry> makeFootprintGeometry(const Problem& problem) {
  const bool shaped = std::any_of(problem.agents.begin(), problem.agents.end(),
                                  [](const Agent& a) { return !a.shape.empty(); });
  if (!shaped) return std::make_unique<DiscFootprints>(problem);
  if (!registeredFactory())
    throw std::invalid_argument(
        "agents with shapes need the geometry module (call "
        "mapf::geometry::registerGridFootprints())");
  return registeredFactory()(problem);
}

}  // namespace mapf
