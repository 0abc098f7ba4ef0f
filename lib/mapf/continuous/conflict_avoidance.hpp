#pragma once
// The conflict avoidance table of bounded-suboptimal CCBS's focal low level, in continuous
// time: the other agents' current paths, indexed by space and time, so that SIPP can ask how
// many other agents a wait or a move of its agent collides with (ECBS's h_FOCAL, Barer et al.
// 2014). Collisions are CCBS's own: the PairGeometry's collisionInterval (discs in closed
// form, shapes through the geometry module, points by their headway).
//
// Space is cut into square cells over (x, y) (z is ignored: the cells are columns). Each
// segment of a path (a move, a wait, and the final wait that lasts forever) is listed in
// every cell that its swept box, grown by the agent's reach, meets; a query looks only at the
// segments listed in the cells of its own grown box whose time windows meet its own.
#include <unordered_map>
#include <vector>

#include <mapf/continuous/disc_motion.hpp>
#include <mapf/continuous/pair_geometry.hpp>
#include <mapf/model/graph.hpp>
#include <mapf/model/plan.hpp>

namespace mapf {

class ConflictAvoidance {
 public:
  /// `geometry` (the detection geometry CCBS finds conflicts with) and `g` must outlive this.
  ConflictAvoidance(const Graph& g, const PairGeometry& geometry, int numAgents);

  /// Makes `path` agent's current path (nullptr: none). The path must stay alive and
  /// unchanged while it is set; setting the same pointer again does nothing.
  void setPath(int agent, const TimedPath* path);
  /// The number of agents other than `agent` whose current paths collide with `agent` making
  /// `motion` (a move, or a wait that may last until +inf).
  int count(int agent, const DiscMotion& motion) const;
  /// The same for the move from u to v during [t0, t1] (a wait at u when u == v).
  int count(int agent, VertexId u, VertexId v, double t0, double t1) const;
  /// The times at which `agent` resting at v would collide with some other agent's current
  /// path: disjoint open intervals in ascending order (the union of the collision intervals).
  void occupied(int agent, VertexId v, std::vector<TimeInterval>& out) const;

 private:
  struct Entry {
    int agent;
    VertexId from, to;
    double t0, t1;
  };
  using CellKey = long long;
  // The cells that the box of a and b, grown by `grow`, meets.
  void cellsOf(const Point& a, const Point& b, double grow, std::vector<CellKey>& out) const;

  const Graph& g_;
  const PairGeometry& geometry_;
  double cellSize_ = 1;
  double maxReach_ = 0;
  double slack_ = 0;  // time windows this far apart can still collide (points' headway)
  std::vector<const TimedPath*> paths_;
  std::vector<std::vector<CellKey>> cellsOfAgent_;  // where each agent's entries are listed
  std::unordered_map<CellKey, std::vector<Entry>> cells_;
  mutable std::vector<unsigned> seen_;  // per agent: the query that last counted it
  mutable unsigned query_ = 0;
  mutable std::vector<CellKey> scratch_;
};

}  // namespace mapf
