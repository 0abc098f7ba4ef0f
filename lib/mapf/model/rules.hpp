#pragma once
// The assumptions of Stern et al. 2019 as settings: which conflicts are forbidden, what an
// agent does at its target, and which objective is minimised.
#include <optional>
#include <string>
#include <vector>

namespace mapf {

/// The paper's conflict kinds between two (or, for cycles, more) agents' plans.
enum class ConflictKind {
  Vertex,     // two agents at the same vertex at the same time step
  Edge,       // two agents traverse the same edge in the same direction at the same time
  Following,  // an agent enters a vertex that another agent occupied at the previous step
  Cycle,      // agents move in a rotating cycle, each entering the vertex the next one leaves
  Swapping,   // two agents exchange their vertices along one edge (a 2-cycle)
};
constexpr int kNumConflictKinds = 5;

const char* conflictKindName(ConflictKind k);
std::optional<ConflictKind> parseConflictKind(const std::string& name);
std::vector<ConflictKind> allConflictKinds();

/// A set of forbidden conflict kinds, always closed under the paper's dominance relations:
/// forbidding following forbids cycle and swapping; forbidding cycle forbids swapping;
/// forbidding vertex forbids edge.
class ConflictSet {
 public:
  ConflictSet() = default;
  static ConflictSet of(const std::vector<ConflictKind>& kinds);
  /// The paper's ICBS setting: vertex, edge and swapping conflicts forbidden.
  static ConflictSet standard() {
    return of({ConflictKind::Vertex, ConflictKind::Edge, ConflictKind::Swapping});
  }
  /// Parses "vertex,swapping" (comma-separated kind names); throws std::invalid_argument.
  static ConflictSet parse(const std::string& list);

  bool forbids(ConflictKind k) const { return bits_ & bit(k); }
  void forbid(ConflictKind k);  // adds k and everything it dominates
  std::vector<ConflictKind> kinds() const;
  std::string toString() const;  // "vertex,edge,swapping"
  bool operator==(const ConflictSet& o) const { return bits_ == o.bits_; }

 private:
  static unsigned bit(ConflictKind k) { return 1u << static_cast<unsigned>(k); }
  unsigned bits_ = 0;
};

/// What an agent does once it has reached its target at the end of its plan.
enum class AtTarget {
  Stay,       // it stays there and conflicts with any later visitor
  Disappear,  // it leaves the graph
};
const char* atTargetName(AtTarget a);
std::optional<AtTarget> parseAtTarget(const std::string& s);

enum class Objective {
  SumOfCosts,  // "soc": sum over agents of the time it reaches its target for good
  Makespan,    // "makespan": the latest such time
  SumOfFuel,   // "fuel": number of non-wait actions (distance travelled on weighted graphs)
};
const char* objectiveName(Objective o);
std::optional<Objective> parseObjective(const std::string& s);

struct Rules {
  ConflictSet forbidden = ConflictSet::standard();
  AtTarget atTarget = AtTarget::Stay;
  Objective objective = Objective::SumOfCosts;
};

}  // namespace mapf
