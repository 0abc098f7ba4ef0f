#include <mapf/validate/report_format.hpp>

#include <mapf/io/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <utility>

namespace mapf {

// The JSON text of numbers and strings is the JSON module's, so every file mapf writes agrees.
std::string formatReportNumber(double x) { return json::formatNumber(x); }

std::string jsonString(const std::string& s) { return json::quote(s); }

namespace {

std::string jsonIntList(const std::vector<int>& xs) {
  std::string out = "[";
  for (size_t k = 0; k < xs.size(); ++k) out += (k ? ", " : "") + std::to_string(xs[k]);
  return out + "]";
}

std::string agentList(const std::vector<int>& agents) {
  std::string out;
  for (size_t k = 0; k < agents.size(); ++k) out += (k ? ", " : "") + std::to_string(agents[k]);
  return out;
}

std::string conflictLine(const ConflictReport& c) {
  std::string line = std::string(conflictKindName(c.kind)) + " conflict at step " +
                     std::to_string(c.t) + ": ";
  if (c.kind == ConflictKind::Following && c.agents.size() == 2)
    return line + "agent " + std::to_string(c.agents[0]) + " follows agent " +
           std::to_string(c.agents[1]);
  return line + "agents " + agentList(c.agents);
}

}  // namespace

namespace {

std::string conflictJson(const ConflictReport& c) {
  return "{\"kind\": " + jsonString(conflictKindName(c.kind)) + ", \"agents\": " + jsonIntList(c.agents) +
         ", \"t\": " + std::to_string(c.t) + "}";
}

// t is the interval [enter, exit] of the overlap (exit null when it never ends).
std::string collisionJson(const CollisionReport& c) {
  return "{\"kind\": " + jsonString(c.kind) + ", \"agents\": " + jsonIntList(c.agents) + ", \"t\": [" +
         formatReportNumber(c.tEnter) + ", " + formatReportNumber(c.tExit) + "]}";
}

}  // namespace

// "conflicts" lists every conflict, discrete (t a time step) and continuous (t an interval);
// "collisions" repeats the continuous ones, as scripts written before read them there.
std::string validationReportJson(const ValidationReport& r) {
  std::string out = "{\"valid\": ";
  out += r.valid ? "true" : "false";
  out += ", \"conflicts\": [";
  bool first = true;
  for (const ConflictReport& c : r.conflicts) out += (std::exchange(first, false) ? "" : ", ") + conflictJson(c);
  for (const CollisionReport& c : r.collisions) out += (std::exchange(first, false) ? "" : ", ") + collisionJson(c);
  out += "], \"soc\": " + formatReportNumber(r.soc);
  out += ", \"makespan\": " + formatReportNumber(r.makespan);
  out += ", \"fuel\": " + formatReportNumber(r.fuel);
  out += ", \"errors\": [";
  for (size_t k = 0; k < r.errors.size(); ++k) out += (k ? ", " : "") + jsonString(r.errors[k]);
  out += "], \"collisions\": [";
  for (size_t k = 0; k < r.collisions.size(); ++k) out += (k ? ", " : "") + collisionJson(r.collisions[k]);
  return out + "]}";
}

std::string validationReportText(const ValidationReport& r, const Problem& problem) {
  std::ostringstream out;
  out << "rules: forbid " << (problem.rules.forbidden.kinds().empty()
                                  ? std::string("nothing")
                                  : problem.rules.forbidden.toString())
      << ", at target: " << atTargetName(problem.rules.atTarget) << "\n";
  for (const std::string& e : r.errors) out << "error: " << e << "\n";
  for (const ConflictReport& c : r.conflicts) out << conflictLine(c) << "\n";
  for (const CollisionReport& c : r.collisions)
    out << c.kind << " collision during [" << formatReportNumber(c.tEnter) << ", "
        << formatReportNumber(c.tExit) << "]: agents " << agentList(c.agents) << "\n";
  out << "valid: " << (r.valid ? "yes" : "no") << ", soc " << formatReportNumber(r.soc)
      << ", makespan " << formatReportNumber(r.makespan) << ", fuel "
      << formatReportNumber(r.fuel) << "\n";
  return out.str();
}

}  // namespace mapf
