#pragma once
// MAPF-LNS's improvement phase (Li et al. 2021) in continuous time, on the pieces of sipp-pp
// (sipp_pp_search.hpp): a neighbourhood of agents is withdrawn from the reservation table
// and replanned by SIPP in a random order against the reservations of all the others; the
// new paths are kept when the sum of costs drops, otherwise the old ones are put back. Every
// kept plan is collision-free (each replanned agent avoids all the others' reservations, its
// rest at the target included). sipp-lns runs it until its time limit; ccbs's focal search
// (ccbs.hpp) runs it beside the high-level search, as an incumbent that may reach the bound.
//
// Neighbourhoods (kind): agent: the agent with the largest delay over its single-agent
// shortest time (not chosen since the last improvement) and agents whose paths visit the
// vertices of its current or its shortest path; random: agents drawn at random; map: the
// agents whose paths visit the vertices nearest (breadth first) to a random vertex;
// adaptive: one of the three drawn by weights that follow each kind's recent improvements
// (ALNS, Ropke & Pisinger 2006).
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <mapf/solvers/sipp_pp_search.hpp>

namespace mapf {

struct LnsImprovementOptions {
  std::string kind = "adaptive";  // agent, random, map or adaptive
  int neighborhood = 8;           // agents replanned per step
};

/// Adds agents drawn at random from 0..numAgents-1 (not yet in n) until n has `size`
/// agents (or all of them).
void addRandomAgents(std::vector<int>& n, int size, int numAgents, std::mt19937_64& rng);

class LnsImprovement {
 public:
  /// Starts from pp's paths(), which must be a plan (every agent planned around the others);
  /// the randomness is drawn from `rng`, the caller's.
  LnsImprovement(SippPpSearch& pp, const Problem& problem, const LnsImprovementOptions& o,
                 std::mt19937_64& rng, const Deadline& deadline);

  /// One neighbourhood replanned; true when its paths were kept (the sum of costs dropped).
  bool step();
  /// The current plan (pp's paths()) and its sum of costs.
  const std::vector<TimedPath>& paths() const { return pp_.paths(); }
  double soc() const { return soc_; }
  /// The sum of the single-agent shortest times: no plan costs less.
  double lowerBound() const { return lowerBound_; }
  long long steps() const { return steps_; }

 private:
  enum class Kind { Agent = 0, Random = 1, Map = 2 };
  static constexpr int kKinds = 3;

  std::vector<int> neighbourhood(Kind kind);
  std::vector<int> agentNeighbourhood();
  std::vector<int> mapNeighbourhood();
  std::vector<int> randomNeighbourhood(std::vector<int> n);
  // The agents of n withdrawn from the table and replanned in a random order; kept in the
  // table (true, paths in `fresh`) when every one found a path and the sum of costs drops,
  // otherwise the old reservations are put back. `gain`: how much it dropped (0 when some
  // agent found no path).
  bool replanInPlace(const std::vector<int>& n, std::map<int, TimedPath>& fresh, double& gain);
  // The table with every agent's current path, the interval caches held across steps.
  void reserveAll();
  // Agents whose paths visit vertex v (the neighbourhoods' spatial index).
  void index(int agent, bool add);
  double cost(int a) const { return paths()[a].empty() ? 0 : paths()[a].back().t; }

  SippPpSearch& pp_;
  const Problem& problem_;
  LnsImprovementOptions opt_;
  std::mt19937_64& rng_;
  const Deadline& deadline_;
  int n_;
  std::vector<double> weights_;             // per kind (adaptive)
  std::vector<std::vector<int>> visitors_;  // per vertex
  std::vector<char> inSet_;                 // scratch: membership of a neighbourhood
  std::set<int> tabu_;                      // agent neighbourhoods' centres since the last gain
  double soc_ = 0;
  double lowerBound_ = 0;
  long long steps_ = 0;
};

}  // namespace mapf
