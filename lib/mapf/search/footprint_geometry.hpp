#pragma once
// The geometry of large agents on grids, as the discrete solvers (CBS, PP) need it, behind an
// interface: which actions of two agents collide, and where an agent's footprint fits.
//
// The discrete model of large agents (Li et al., AAAI 2019, "Multi-Agent Path Finding for
// Large Agents"): every action -- a wait or a move along a grid edge -- takes one time step;
// read as a continuous plan with waypoints at t = 0, 1, 2, ..., the agent's reference point
// moves at constant velocity along the straight segment between two cell centres during
// [t, t + 1]. Two actions collide when the agents' exact shapes overlap at some moment of
// that step, under the validator's conventions (touching is not a collision).
//
// Agents with a shape (Agent::shape) need the geometry module, which mapf_core does not link:
// geometry/grid_footprints.cpp implements this interface with the exact pair queries the
// validator uses and registers a factory here (mapf::geometry::registerGridFootprints()).
// Problems whose agents are only discs (Agent::radius) and points are served by
// DiscFootprints, in mapf_core.
#include <functional>
#include <memory>
#include <string>

#include <mapf/model/graph.hpp>
#include <mapf/model/grid.hpp>
#include <mapf/model/problem.hpp>

namespace mapf {

/// One action of one time step: from `from` at t to `to` at t + 1 (from == to: a wait).
struct StepMotion {
  Point from, to;
};

class FootprintGeometry {
 public:
  virtual ~FootprintGeometry() = default;

  /// Agents with the same footprint share its index (0 .. numFootprints()-1).
  virtual int numFootprints() const = 0;
  virtual int footprintOf(int agent) const = 0;
  /// A readable name of the footprint ("box:2x2", "disc 0.5", "point").
  virtual std::string describe(int footprint) const = 0;
  /// Max distance of a point of the footprint from the agent's reference point.
  virtual double boundingRadius(int footprint) const = 0;

  /// Whether footprint fa on motion a and footprint fb on motion b, over the same unit step,
  /// collide (exactly the validator's collision between the two agents).
  virtual bool collide(int fa, const StepMotion& a, int fb, const StepMotion& b) const = 0;
  /// Whether the footprint resting at cell a (a == b), or swept from the centre of a to the
  /// centre of b, overlaps no blocked or outside cell (the validator's blocked-cell check).
  virtual bool clear(int footprint, const GridMap& map, Cell a, Cell b) const = 0;
};

/// Discs (radius > 0) and points, with lib/continuous's closed forms: two discs collide when
/// their centres come closer than the sum of their radii (less a tolerance 10x below the
/// validator's, so this is the slightly stricter test); two points when they coincide; a
/// disc and a point when the point enters the disc.
class DiscFootprints : public FootprintGeometry {
 public:
  explicit DiscFootprints(const Problem& problem);

  int numFootprints() const override { return static_cast<int>(radii_.size()); }
  int footprintOf(int agent) const override { return footprint_[agent]; }
  std::string describe(int footprint) const override;
  double boundingRadius(int footprint) const override { return radii_[footprint]; }
  bool collide(int fa, const StepMotion& a, int fb, const StepMotion& b) const override;
  bool clear(int footprint, const GridMap& map, Cell a, Cell b) const override;

 private:
  std::vector<double> radii_;    // per footprint
  std::vector<int> footprint_;   // per agent
};

/// Whether two points on these motions (over the same unit step) coincide at some moment.
bool pointsMeet(const StepMotion& a, const StepMotion& b);

using FootprintGeometryFactory =
    std::function<std::unique_ptr<FootprintGeometry>(const Problem& problem)>;
/// Registers the factory for problems with shaped agents (the geometry module does this).
void registerFootprintGeometry(FootprintGeometryFactory factory);

/// The footprints of `problem`'s agents: DiscFootprints when no agent has a shape, else the
/// registered factory's. Throws std::invalid_argument when shapes are present and no factory
/// is registered, or the factory refuses a shape.
std::unique_ptr<FootprintGeometry> makeFootprintGeometry(const Problem& problem);

}  // namespace mapf
