#include <mapf/api/confirm.hpp>

#include <algorithm>
#include <cmath>

#include <mapf/validate/report_format.hpp>
#include <mapf/model/rules.hpp>

namespace mapf {

namespace {

std::string agentsText(const std::vector<int>& agents) {
  std::string out;
  for (size_t k = 0; k < agents.size(); ++k) out += (k ? ", " : "") + std::to_string(agents[k]);
  return out;
}

// Costs of continuous plans are sums of real lengths: equal up to rounding.
bool sameCost(double solver, double validator) {
  return std::abs(solver - validator) <= 1e-6 * std::max(1.0, std::abs(validator));
}

std::string costMismatch(const PlanCosts& solver, const ValidationReport& report) {
  auto line = [](const char* name, double s, double v) {
    return std::string("the solver reports ") + name + " " + formatReportNumber(s) +
           ", the validator computes " + formatReportNumber(v);
  };
  if (!sameCost(solver.soc, report.soc)) return line("soc", solver.soc, report.soc);
  if (!sameCost(solver.makespan, report.makespan))
    return line("makespan", solver.makespan, report.makespan);
  if (!sameCost(solver.fuel, report.fuel)) return line("fuel", solver.fuel, report.fuel);
  return "";
}

}  // namespace

std::string firstFinding(const ValidationReport& report) {
  if (!report.errors.empty()) return report.errors.front();
  if (!report.conflicts.empty()) {
    const ConflictReport& c = report.conflicts.front();
    return std::string(conflictKindName(c.kind)) + " conflict at step " + std::to_string(c.t) +
           ": agents " + agentsText(c.agents);
  }
  if (!report.collisions.empty()) {
    const CollisionReport& c = report.collisions.front();
    return c.kind + " collision during [" + formatReportNumber(c.tEnter) + ", " +
           formatReportNumber(c.tExit) + "]: agents " + agentsText(c.agents);
  }
  return report.valid ? "" : "the plan is invalid";
}

void confirmWithValidator(SolveResult& result, const ValidationReport& report) {
  if (result.status != SolveStatus::Solved) return;
  std::string finding = report.valid ? costMismatch(result.costs, report) : firstFinding(report);
  if (finding.empty()) {
    result.validated = true;
    return;
  }
  result.status = SolveStatus::Error;
  result.validated = false;
  result.message = "the validator rejects the solver's plan (a bug in the solver; please report "
                   "it with the problem): " + finding;
}

}  // namespace mapf
