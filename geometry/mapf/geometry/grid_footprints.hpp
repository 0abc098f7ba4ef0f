#pragma once
// Large agents for the discrete grid solvers (CBS, PP): the geometry module's implementation
// of lib/search's FootprintGeometry interface, registered at run time for the same reason as
// ccbs_shapes.hpp (mapf_core must not depend on the geometry libraries).
//
// It answers exactly as the validator (shaped_validation.hpp) checks, so that a plan that
// avoids every collision it reports passes `mapf validate`:
// - each agent's shape is agentShape() (the validator's: Agent::shape, else a disc of its
//   radius, else a point);
// - two actions collide when ShapePair::overlapInterval finds an overlap of the two shapes
//   over the unit step (depth > kOverlapTolerance; touching is not a collision); a pair of
//   unshaped agents (discs, points) is left to lib's DiscFootprints, as the validator leaves
//   it to the continuous validator;
// - a shaped footprint is clear at a cell (or along a move) when, resting there (or swept
//   along the move), it collides with no blocked or outside cell's closed unit square.
#include <memory>

#include <mapf/geometry/vec.hpp>
#include <mapf/model/grid_map.hpp>
#include <mapf/model/problem.hpp>

namespace mapf {
class FootprintGeometry;
}  // namespace mapf

namespace mapf::geometry {

/// The footprints of a grid problem's agents. Throws std::invalid_argument for a 3D shape or
/// a shape text that does not parse.
std::unique_ptr<FootprintGeometry> makeGridFootprints(const Problem& problem);

/// Registers makeGridFootprints with lib/search (idempotent).
void registerGridFootprints();

/// Whether a convex shape whose (tight) bounding box, resting or swept, is [lo, hi] reaches
/// past the ring of cells around `map`: then it overlaps cells outside the map, which count
/// as blocked, so it is not clear there. Tested before the scan of the cells the box
/// reaches, it also bounds that scan by the map, however large the shape.
bool reachesBeyondMap(const GridMap& map, const Vec3& lo, const Vec3& hi);

}  // namespace mapf::geometry
