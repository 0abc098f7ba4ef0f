#include <mapf/geometry/register.hpp>

#include <mapf/geometry/ccbs_shapes.hpp>
#include <mapf/geometry/grid_footprints.hpp>
#include <mapf/geometry/shaped_validation.hpp>
#include <mapf/validate/shaped_validator.hpp>

namespace mapf::geometry {

void registerShapedAgents() {
  registerCcbsShapes();
  registerGridFootprints();
  registerShapedValidator([](const Problem& problem, const Plan& plan) {
    return validateShapedPlan(problem, plan);
  });
}

}  // namespace mapf::geometry
