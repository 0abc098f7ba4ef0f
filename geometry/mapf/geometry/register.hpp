#pragma once
// One call that makes mapf's solvers and validator handle agents with shapes.
//
// mapf_core must not depend on FCL / Eigen / CGAL, so the solvers and the validator ask for
// the geometry module's implementations through registries (lib/continuous/pair_geometry.hpp,
// lib/search/footprint_geometry.hpp, lib/validate/shaped_validator.hpp). A program that links
// mapf::geometry calls this once before it solves or validates problems with shaped agents.

/// \namespace mapf::geometry
/// \brief Agents with shapes (mapf::geometry): exact timed collision queries with FCL and CGAL.
namespace mapf::geometry {

/// Registers the CCBS shape geometry, the grid footprints of CBS and PP, and the shaped
/// validator (idempotent, cheap).
void registerShapedAgents();

}  // namespace mapf::geometry
