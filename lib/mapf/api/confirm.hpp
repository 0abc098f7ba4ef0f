#pragma once
// Holding a solver to the independent validator: a plan reaches a user only once the
// validator, which shares no conflict code with the solvers, has accepted it.
#include <string>

#include <mapf/solvers/solver.hpp>
#include <mapf/validate/report.hpp>

namespace mapf {

/// The first thing `report` finds wrong, as one line ("" when it finds nothing).
std::string firstFinding(const ValidationReport& report);

/// Takes the validator's verdict on a solved result: when the validator rejects the plan, or
/// computes other costs than the solver reported, the result becomes status Error with the
/// finding as its message (a solver's bug never reaches a user as a plan). Otherwise the
/// result is marked validated. Results that are not solved are left as they are.
void confirmWithValidator(SolveResult& result, const ValidationReport& report);

}  // namespace mapf
