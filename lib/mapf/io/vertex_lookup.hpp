#pragma once
// Finding a roadmap vertex by its coordinates, for files that name positions as x, y[, z]
// (instances and plans). Coordinates match when each differs by at most
// 1e-9 * max(1, |coordinate|), so values written by mapf (round-trip precision) and
// values copied from the GraphML text both match exactly.
#include <string>
#include <utility>
#include <vector>

#include <mapf/model/graph.hpp>

namespace mapf {

class VertexLookup {
 public:
  explicit VertexLookup(const Graph& graph);

  /// The vertex at p; kNoVertex when none is. When several vertices share the point,
  /// `ambiguous` (if given) is set to true and the first of them is returned.
  VertexId find(const Point& p, bool* ambiguous = nullptr) const;

  static bool sameCoordinate(double a, double b);

 private:
  const Graph& graph_;
  std::vector<std::pair<double, VertexId>> byX_;  // sorted by x
};

/// "(3, 5)" or "(1.5, 2, 0.25)" for messages.
std::string pointText(const Point& p, int dimension);

}  // namespace mapf
