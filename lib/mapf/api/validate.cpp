#include <mapf/api/validate.hpp>

#include <stdexcept>

#include <mapf/validate/continuous_validator.hpp>
#include <mapf/validate/discrete_validator.hpp>
#include <mapf/validate/shaped_validator.hpp>

namespace mapf {

namespace {
bool anySpeedOtherThanOne(const Problem& problem) {
  for (const Agent& a : problem.agents)
    if (a.speed != 1) return true;
  return false;
}
}  // namespace

ValidationReport validate(const Problem& problem, const Plan& plan, const ValidateOptions& options) {
  const auto discrete = toDiscretePlan(plan);
  // Speeds only mean something in continuous time: a discrete plan at speed 2 is checked
  // there (where each move must last its length / speed).
  if (discrete && !options.continuous && !anyLargeAgent(problem) && !anySpeedOtherThanOne(problem))
    return validateDiscretePlan(problem, *discrete);
  if (!anyShapedAgent(problem)) return validateTimedPlan(problem, plan);
  const ShapedValidator* shaped = shapedValidator();
  if (!shaped)
    throw std::invalid_argument(
        "agents with shapes need the geometry module: link mapf::geometry and call "
        "mapf::geometry::registerShapedAgents()");
  return (*shaped)(problem, plan);
}

}  // namespace mapf
