#pragma once
// Shaped agents for CCBS: the geometry module's implementation of lib/continuous's
// PairGeometry interface (exact Minkowski-difference queries of timed_pair.hpp and
// conflict_kinds.hpp for every pair that involves a shape; the closed disc forms for pairs of
// discs).
//
// Why an interface registered at run time: the CCBS solver lives in mapf_core, which must not
// depend on FCL / Eigen / CGAL; the geometry module depends on mapf_core. CCBS asks
// lib/continuous for a registered factory only when some agent has a shape, so disc-only
// problems never touch this code. Programs that link mapf_geometry (the mapf tool, the tests)
// call registerCcbsShapes() once.
//
// Grids: an agent's usable vertices and edges are decided by its exact footprint, not by its
// bounding disc: a vertex is usable when the shape resting at the cell centre overlaps no
// blocked (or outside) cell's closed unit square by more than the overlap tolerance, an edge
// when the shape translated along it does not (touching a blocked cell is allowed, as for
// discs).
#include <memory>
#include <vector>

#include <mapf/model/problem.hpp>

namespace mapf {
// lib/continuous/pair_geometry.hpp; only declared here, so that this header can be included
// beside lib/validate's headers.
class PairGeometry;
}  // namespace mapf

namespace mapf::geometry {

/// The PairGeometry of `problem`'s agents: Agent::shape parsed by parseShapeSpec, or a disc
/// of conflictRadius[a] for an agent without a shape (0: a point; two points keep the headway
/// of model/point_agents.hpp). Throws std::invalid_argument for a 3D
/// shape (CCBS plans in the plane) or a shape spec that does not parse.
std::unique_ptr<PairGeometry> makeCcbsShapeGeometry(const Problem& problem,
                                                    const std::vector<double>& conflictRadius);

/// Registers makeCcbsShapeGeometry with lib/continuous (idempotent).
void registerCcbsShapes();

}  // namespace mapf::geometry
