#include <mapf/io/vertex_lookup.hpp>

#include <algorithm>
#include <cmath>

#include <mapf/io/json.hpp>

namespace mapf {

VertexLookup::VertexLookup(const Graph& graph) : graph_(graph) {
  byX_.reserve(graph.numVertices());
  for (VertexId v = 0; v < graph.numVertices(); ++v) byX_.emplace_back(graph.position(v).x, v);
  std::sort(byX_.begin(), byX_.end());
}

bool VertexLookup::sameCoordinate(double a, double b) {
  return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::max(std::fabs(a), std::fabs(b)));
}

VertexId VertexLookup::find(const Point& p, bool* ambiguous) const {
  if (ambiguous) *ambiguous = false;
  const double tol = 1e-9 * std::max(1.0, std::fabs(p.x)) * 2;
  auto it = std::lower_bound(byX_.begin(), byX_.end(), std::make_pair(p.x - tol, kNoVertex));
  VertexId found = kNoVertex;
  for (; it != byX_.end() && it->first <= p.x + tol; ++it) {
    const Point& q = graph_.position(it->second);
    if (!sameCoordinate(p.x, q.x) || !sameCoordinate(p.y, q.y) || !sameCoordinate(p.z, q.z))
      continue;
    if (found == kNoVertex || it->second < found) {
      if (found != kNoVertex && ambiguous) *ambiguous = true;
      found = it->second;
    } else if (ambiguous) {
      *ambiguous = true;
    }
  }
  return found;
}

std::string pointText(const Point& p, int dimension) {
  std::string s = "(" + json::formatNumber(p.x) + ", " + json::formatNumber(p.y);
  if (dimension == 3) s += ", " + json::formatNumber(p.z);
  return s + ")";
}

}  // namespace mapf
