#pragma once
// Printing a ValidationReport: as JSON for scripts (`mapf validate --json`) and as text for
// people. Both serve discrete reports (conflicts) and continuous ones (collisions).
#include <string>

#include <mapf/model/problem.hpp>
#include <mapf/validate/report.hpp>

namespace mapf {

/// {"valid": bool, "conflicts": [{"kind": "vertex", "agents": [i, j], "t": T}, ...],
///  "soc": .., "makespan": .., "fuel": .., "errors": ["...", ...],
///  "collisions": [{"kind": "edge-edge", "agents": [i, j], "t": [t_enter, t_exit]}, ...]}
/// on one line. Integral numbers print as integers, others in the shortest form that reads
/// back to the same double; a non-finite number prints as null (JSON has no infinity).
std::string validationReportJson(const ValidationReport& report);

/// One line with the rules, one line per error, conflict and collision, then
/// "valid: yes|no, soc S, makespan M, fuel F". Every line ends with '\n'.
std::string validationReportText(const ValidationReport& report, const Problem& problem);

/// A number as validationReportJson prints it ("3", "2.5", "null").
std::string formatReportNumber(double x);
/// `s` as a JSON string literal, quotes included.
std::string jsonString(const std::string& s);

}  // namespace mapf
