#include <mapf/model/rules.hpp>

#include <sstream>
#include <stdexcept>

namespace mapf {

const char* conflictKindName(ConflictKind k) {
  switch (k) {
    case ConflictKind::Vertex: return "vertex";
    case ConflictKind::Edge: return "edge";
    case ConflictKind::Following: return "following";
    case ConflictKind::Cycle: return "cycle";
    case ConflictKind::Swapping: return "swapping";
  }
  return "?";
}

std::vector<ConflictKind> allConflictKinds() {
  return {ConflictKind::Vertex, ConflictKind::Edge, ConflictKind::Following, ConflictKind::Cycle,
          ConflictKind::Swapping};
}

std::optional<ConflictKind> parseConflictKind(const std::string& name) {
  for (ConflictKind k : allConflictKinds())
    if (name == conflictKindName(k)) return k;
  return std::nullopt;
}

void ConflictSet::forbid(ConflictKind k) {
  bits_ |= bit(k);
  switch (k) {
    case ConflictKind::Following: forbid(ConflictKind::Cycle); break;
    case ConflictKind::Cycle: forbid(ConflictKind::Swapping); break;
    case ConflictKind::Vertex: forbid(ConflictKind::Edge); break;
    default: break;
  }
}

ConflictSet ConflictSet::of(const std::vector<ConflictKind>& kinds) {
  ConflictSet s;
  for (ConflictKind k : kinds) s.forbid(k);
  return s;
}

ConflictSet ConflictSet::parse(const std::string& list) {
  ConflictSet s;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    // trim blanks so "vertex, edge" works
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    if (b == std::string::npos) continue;
    item = item.substr(b, e - b + 1);
    auto k = parseConflictKind(item);
    if (!k)
      throw std::invalid_argument("unknown conflict kind '" + item +
                                  "' (expected vertex, edge, following, cycle, swapping)");
    s.forbid(*k);
  }
  return s;
}

std::vector<ConflictKind> ConflictSet::kinds() const {
  std::vector<ConflictKind> out;
  for (ConflictKind k : allConflictKinds())
    if (forbids(k)) out.push_back(k);
  return out;
}

std::string ConflictSet::toString() const {
  std::string s;
  for (ConflictKind k : kinds()) {
    if (!s.empty()) s += ",";
    s += conflictKindName(k);
  }
  return s;
}

const char* atTargetName(AtTarget a) { return a == AtTarget::Stay ? "stay" : "disappear"; }

std::optional<AtTarget> parseAtTarget(const std::string& s) {
  if (s == "stay") return AtTarget::Stay;
  if (s == "disappear") return AtTarget::Disappear;
  return std::nullopt;
}

const char* objectiveName(Objective o) {
  switch (o) {
    case Objective::SumOfCosts: return "soc";
    case Objective::Makespan: return "makespan";
    case Objective::SumOfFuel: return "fuel";
  }
  return "?";
}

std::optional<Objective> parseObjective(const std::string& s) {
  if (s == "soc") return Objective::SumOfCosts;
  if (s == "makespan") return Objective::Makespan;
  if (s == "fuel") return Objective::SumOfFuel;
  return std::nullopt;
}

}  // namespace mapf
