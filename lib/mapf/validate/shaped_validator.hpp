#pragma once
// The validator for large agents with shapes lives in the geometry module (FCL, Eigen, CGAL),
// which mapf_core must not depend on. It registers itself here at run time
// (mapf::geometry::registerShapedAgents()), as the CCBS and grid footprint geometries do;
// mapf::validate() asks for it only when some agent has a shape.
#include <functional>

#include <mapf/model/plan.hpp>
#include <mapf/model/problem.hpp>
#include <mapf/validate/report.hpp>

namespace mapf {

/// Checks a plan of agents with shapes (Agent::shape) with the exact shapes.
using ShapedValidator = std::function<ValidationReport(const Problem&, const Plan&)>;

/// Registers the shaped validator (the last registration wins).
void registerShapedValidator(ShapedValidator validator);
/// The registered shaped validator, or nullptr when none is.
const ShapedValidator* shapedValidator();

}  // namespace mapf
