#pragma once
// The assumptions of Stern et al. 2019 as settings: which conflicts are forbidden, what an
// agent does at its target, and which objective is minimised.
#include <optional>
#include <string>
#include <vector>

namespace mapf {

/// The paper's conflict kinds between two (or, for cycles, more) agents' plans.
enum class ConflictKind {
  Vertex,     ///< two agents at the same vertex at the same time step
  Edge,       ///< two agents traverse the same edge in the same direction at the same time
  Following,  ///< an agent enters a vertex that another agent occupied at the previous step
  Cycle,      ///< agents move in a rotating cycle, each entering the vertex the next one leaves
  Swapping,   ///< two agents exchange their vertices along one edge (a 2-cycle)
};
/// The number of ConflictKind values.
constexpr int kNumConflictKinds = 5;

/// "vertex", "edge", "following", "cycle", "swapping".
const char* conflictKindName(ConflictKind k);
/// The kind named by conflictKindName(), nullopt for any other text.
std::optional<ConflictKind> parseConflictKind(const std::string& name);
/// Every kind, in declaration order.
std::vector<ConflictKind> allConflictKinds();

/// A set of forbidden conflict kinds, always closed under the paper's dominance relations:
/// forbidding following forbids cycle and swapping; forbidding cycle forbids swapping;
/// forbidding vertex forbids edge.
class ConflictSet {
 public:
  /// Nothing forbidden.
  ConflictSet() = default;
  /// `kinds` and everything they dominate.
  static ConflictSet of(const std::vector<ConflictKind>& kinds);
  /// The paper's ICBS setting: vertex, edge and swapping conflicts forbidden.
  static ConflictSet standard() {
    return of({ConflictKind::Vertex, ConflictKind::Edge, ConflictKind::Swapping});
  }
  /// Parses "vertex,swapping" (comma-separated kind names); throws std::invalid_argument.
  static ConflictSet parse(const std::string& list);

  /// Whether conflicts of kind k are forbidden.
  bool forbids(ConflictKind k) const { return bits_ & bit(k); }
  /// Adds k and everything it dominates.
  void forbid(ConflictKind k);
  /// The forbidden kinds, in declaration order.
  std::vector<ConflictKind> kinds() const;
  /// The kinds as parse() reads them: "vertex,edge,swapping" ("" when none).
  std::string toString() const;
  bool operator==(const ConflictSet& o) const { return bits_ == o.bits_; }  ///< same kinds

 private:
  static unsigned bit(ConflictKind k) { return 1u << static_cast<unsigned>(k); }
  unsigned bits_ = 0;
};

/// What an agent does once it has reached its target at the end of its plan.
enum class AtTarget {
  Stay,       ///< it stays there and conflicts with any later visitor
  Disappear,  ///< it leaves the graph
};
/// "stay", "disappear".
const char* atTargetName(AtTarget a);
/// The value named by atTargetName(), nullopt for any other text.
std::optional<AtTarget> parseAtTarget(const std::string& s);

/// The cost of a plan that solvers minimise.
enum class Objective {
  SumOfCosts,  ///< "soc": sum over agents of the time it reaches its target for good
  Makespan,    ///< "makespan": the latest such time
  SumOfFuel,   ///< "fuel": number of non-wait actions (distance travelled on weighted graphs)
};
/// "soc", "makespan", "fuel".
const char* objectiveName(Objective o);
/// The objective named by objectiveName(), nullopt for any other text.
std::optional<Objective> parseObjective(const std::string& s);

/// The paper's assumptions of a problem. The defaults are the usual ones: vertex, edge and
/// swapping conflicts forbidden, agents stay at their targets, sum of costs.
struct Rules {
  ConflictSet forbidden = ConflictSet::standard();  ///< which conflicts a plan must not have
  AtTarget atTarget = AtTarget::Stay;                ///< what an agent does at its target
  Objective objective = Objective::SumOfCosts;       ///< what solvers minimise
};

}  // namespace mapf
