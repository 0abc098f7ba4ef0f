#pragma once
// mapf::validate: the one call that checks a plan with the independent validators, as
// `mapf validate` does. It shares no conflict code with the solvers.
#include <mapf/model/plan.hpp>
#include <mapf/model/problem.hpp>
#include <mapf/validate/report.hpp>

namespace mapf {

/// How validate() reads the plan.
struct ValidateOptions {
  /// Check the plan in continuous time even when it is discrete and all agents are points
  /// (`mapf validate --continuous`). Plans with real times, agents with a radius or a shape
  /// are always checked in continuous time.
  bool continuous = false;
};

/// Checks `plan` against `problem`: every agent starts at its source and ends at its target,
/// moves only along edges, and no forbidden conflict (Problem::rules) or collision happens.
/// - Discrete plans of point agents: the discrete validator (the paper's conflict kinds).
/// - Plans with real times, discs: the continuous validator (exact disc intervals).
/// - Agents with a shape: the geometry module's validator with the exact shapes; it must be
///   registered (mapf::geometry::registerShapedAgents(), in <mapf/geometry/register.hpp>),
///   else std::invalid_argument.
/// The report also carries the plan's costs (sum of costs, makespan, sum of fuel).
ValidationReport validate(const Problem& problem, const Plan& plan, const ValidateOptions& options = {});

}  // namespace mapf
