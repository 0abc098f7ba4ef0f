#pragma once
// The conflict geometry of pairs of agents, as CCBS needs it, behind an interface.
//
// Discs use the closed forms of disc_motion.hpp (DiscPairGeometry, the fast path). Agents
// with a shape (Agent::shape, geometry/shape.hpp's compact spec) need the geometry module,
// which mapf_core does not link: geometry/ccbs_shapes.cpp implements this interface with
// exact Minkowski-difference queries and registers a factory here
// (mapf::geometry::registerCcbsShapes()). CCBS asks for that factory only when some agent
// has a shape, and reports an error when none is registered.
//
// Motions are DiscMotions; an implementation ignores their radius field and uses the
// footprints of the agents named by index. Conventions are disc_motion.hpp's: open
// intervals; touching is not a collision. Two point agents (radius 0, no shape) follow the
// headway rule of model/point_agents.hpp instead (point_headway.hpp): headway(i, j) > 0 for
// them, and the methods below say what their results mean then.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <mapf/continuous/disc_motion.hpp>
#include <mapf/model/grid.hpp>
#include <mapf/model/point_agents.hpp>
#include <mapf/model/problem.hpp>

namespace mapf {

class PairGeometry {
 public:
  virtual ~PairGeometry() = default;

  /// The open interval of times inside both windows during which agent i on `a` and agent j
  /// on `b` collide (as collisionInterval). Two points (headway h > 0): non-empty when they
  /// collide, (t, t + h) with t the later of the two times at which each is first at a point
  /// they share (the windows need not overlap: they may be up to h apart).
  virtual TimeInterval collisionInterval(int i, const DiscMotion& a, int j,
                                         const DiscMotion& b) const = 0;
  /// As unsafeIntervalEnd: agent i starting move `a` at any time in [a.t0, end) collides with
  /// agent j on move `b`, and starting at `end` does not; a.t0 when they do not collide.
  virtual double unsafeIntervalEnd(int i, const DiscMotion& a, int j, const DiscMotion& b,
                                   double precision) const = 0;
  /// The open interval of start times s at which agent i, making move `a` (its geometry and
  /// duration fixed, a.t0 ignored) during [s, s + duration], collides with agent j on motion
  /// `b` (a move, or a wait that may last until +inf); empty when no start time collides.
  /// Two points: the starts for which some time gap at a shared point is below the headway.
  virtual TimeInterval unsafeStarts(int i, const DiscMotion& a, int j, const DiscMotion& b) const = 0;
  /// As presenceOverlap: the open interval of times (within a's window) during which agent m
  /// on move `a` overlaps agent w resting at `at`. Two points: (t - h, t + h) with t the time
  /// at which m passes `at` (any presence of w there then collides), empty if it does not.
  virtual TimeInterval presenceOverlap(int m, const DiscMotion& a, int w, Vector3 at) const = 0;
  /// The headway of agents i and j: > 0 when both are points (they collide when they are at
  /// one point less than this apart in time), 0 for every other pair (they collide when their
  /// bodies overlap at one time).
  virtual double headway(int i, int j) const {
    (void)i;
    (void)j;
    return 0;
  }

  /// Grids: whether agent `agent`'s footprint resting at cell `a` (a == b) or swept from the
  /// centre of a to the centre of b overlaps no blocked or outside cell.
  virtual bool footprintClear(int agent, const GridMap& map, Cell a, Cell b) const = 0;
  /// Agents with the same key have the same footprint (they share a usable subgraph).
  virtual std::string footprintKey(int agent) const = 0;
  /// The radius of a disc about the reference point that holds the agent's footprint; two
  /// agents farther apart than the sum of their reaches cannot collide (a cheap pre-test).
  virtual double reach(int agent) const = 0;
  /// A distance below which the reference points of agents i and j always mean an overlap,
  /// whatever their motions (0 when none is known). CCBS uses it to extend a mover's presence
  /// at a vertex past its arrival there: it cannot get farther away than speed x time.
  virtual double contactDistance(int i, int j) const {
    (void)i;
    (void)j;
    return 0;
  }
};

/// Discs of the given radii (one per agent), with disc_motion.hpp's closed forms; pairs of
/// points (radius 0) with point_headway.hpp's, for the given headway.
class DiscPairGeometry : public PairGeometry {
 public:
  explicit DiscPairGeometry(std::vector<double> radii, double headway = kPointHeadway)
      : radii_(std::move(radii)), headway_(headway) {}
  double radius(int agent) const { return radii_[agent]; }

  TimeInterval collisionInterval(int i, const DiscMotion& a, int j,
                                 const DiscMotion& b) const override;
  double unsafeIntervalEnd(int i, const DiscMotion& a, int j, const DiscMotion& b,
                           double precision) const override;
  TimeInterval unsafeStarts(int i, const DiscMotion& a, int j, const DiscMotion& b) const override;
  TimeInterval presenceOverlap(int m, const DiscMotion& a, int w, Vector3 at) const override;
  bool footprintClear(int agent, const GridMap& map, Cell a, Cell b) const override;
  std::string footprintKey(int agent) const override;
  double reach(int agent) const override { return radii_[agent]; }
  double contactDistance(int i, int j) const override;
  double headway(int i, int j) const override { return points(i, j) ? headway_ : 0; }

 private:
  bool points(int i, int j) const { return radii_[i] == 0 && radii_[j] == 0; }
  std::vector<double> radii_;
  double headway_;
};

/// Builds the geometry of a problem in which some agents have shapes; `conflictRadius` gives
/// each agent's disc radius for the agents without a shape (0: a point, and two points follow
/// the headway rule). Throws std::invalid_argument on a shape it cannot use.
using ShapedGeometryFactory = std::function<std::unique_ptr<PairGeometry>(
    const Problem& problem, const std::vector<double>& conflictRadius)>;

/// Registers the factory for shaped agents (the geometry module does this).
void registerShapedGeometry(ShapedGeometryFactory factory);
/// The registered factory, or nullptr.
const ShapedGeometryFactory* shapedGeometryFactory();

}  // namespace mapf
