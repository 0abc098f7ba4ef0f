#include <mapf/solvers/lns_improvement.hpp>

#include <algorithm>
#include <map>
#include <utility>

namespace mapf {

namespace {

// ALNS (as in MAPF-LNS): each kind's weight moves towards the improvement its
// neighbourhoods gave by this factor ...
constexpr double kReaction = 0.1;
// ... and stays above this share of the largest, so that every kind is still tried.
constexpr double kWeightFloor = 0.01;
// Map neighbourhoods look at most at this many vertices around their centre.
constexpr int kMapVertices = 4096;

}  // namespace

void addRandomAgents(std::vector<int>& n, int size, int numAgents, std::mt19937_64& rng) {
  size = std::min(size, numAgents);
  std::vector<char> in(numAgents, 0);
  for (int a : n) in[a] = 1;
  std::uniform_int_distribution<int> any(0, numAgents - 1);
  while (static_cast<int>(n.size()) < size) {
    const int a = any(rng);
    if (in[a]) continue;
    in[a] = 1;
    n.push_back(a);
  }
}

LnsImprovement::LnsImprovement(SippPpSearch& pp, const Problem& problem,
                               const LnsImprovementOptions& o, std::mt19937_64& rng,
                               const Deadline& deadline)
    : pp_(pp), problem_(problem), opt_(o), rng_(rng), deadline_(deadline),
      n_(problem.numAgents()), weights_(kKinds, 1.0), visitors_(problem.g().numVertices()),
      inSet_(problem.numAgents(), 0) {
  for (int a = 0; a < n_; ++a) {
    index(a, true);
    soc_ += cost(a);
    lowerBound_ += pp_.alone(a);
  }
  reserveAll();
}

void LnsImprovement::index(int agent, bool add) {
  for (const Waypoint& w : paths()[agent]) {
    std::vector<int>& list = visitors_[w.v];
    auto it = std::find(list.begin(), list.end(), agent);
    if (add && it == list.end()) list.push_back(agent);
    if (!add && it != list.end()) list.erase(it);
  }
}

std::vector<int> LnsImprovement::randomNeighbourhood(std::vector<int> n) {
  addRandomAgents(n, opt_.neighborhood, n_, rng_);
  return n;
}

// The agent most delayed over its single-agent shortest time, with the agents met on its
// current and on its shortest path (those that delay it), a random choice of them when there
// are more.
std::vector<int> LnsImprovement::agentNeighbourhood() {
  int centre = -1;
  for (int round = 0; round < 2 && centre < 0; ++round) {
    double worst = 1e-9;
    for (int a = 0; a < n_; ++a) {
      const double delay = cost(a) - pp_.alone(a);
      if (delay > worst && !tabu_.count(a)) {
        worst = delay;
        centre = a;
      }
    }
    if (centre < 0) tabu_.clear();
  }
  if (centre < 0) return randomNeighbourhood({});  // no agent is delayed
  tabu_.insert(centre);
  std::vector<int> met;
  inSet_[centre] = 1;
  for (const TimedPath* p : {&paths()[centre], &pp_.alonePath(centre)})
    for (const Waypoint& w : *p)
      for (int b : visitors_[w.v])
        if (!inSet_[b]) {
          inSet_[b] = 1;
          met.push_back(b);
        }
  inSet_[centre] = 0;
  for (int b : met) inSet_[b] = 0;
  std::shuffle(met.begin(), met.end(), rng_);
  if (static_cast<int>(met.size()) > opt_.neighborhood - 1) met.resize(opt_.neighborhood - 1);
  met.insert(met.begin(), centre);
  return randomNeighbourhood(std::move(met));
}

// The agents whose paths visit the vertices nearest to a random vertex, breadth first.
std::vector<int> LnsImprovement::mapNeighbourhood() {
  const Graph& g = problem_.g();
  std::uniform_int_distribution<int> anyVertex(0, g.numVertices() - 1);
  std::vector<int> n;
  std::vector<VertexId> queue{anyVertex(rng_)};
  std::set<VertexId> seen{queue[0]};
  for (size_t q = 0; q < queue.size() && q < static_cast<size_t>(kMapVertices); ++q) {
    for (int b : visitors_[queue[q]])
      if (!inSet_[b] && static_cast<int>(n.size()) < opt_.neighborhood) {
        inSet_[b] = 1;
        n.push_back(b);
      }
    if (static_cast<int>(n.size()) >= opt_.neighborhood) break;
    for (const Edge& e : g.neighbors(queue[q]))
      if (seen.insert(e.to).second) queue.push_back(e.to);
  }
  for (int b : n) inSet_[b] = 0;
  return randomNeighbourhood(std::move(n));
}

std::vector<int> LnsImprovement::neighbourhood(Kind kind) {
  switch (kind) {
    case Kind::Agent:
      return agentNeighbourhood();
    case Kind::Map:
      return mapNeighbourhood();
    case Kind::Random:
      break;
  }
  return randomNeighbourhood({});
}

void LnsImprovement::reserveAll() {
  pp_.clearReservations({});
  pp_.holdCaches();
  for (int a = 0; a < n_; ++a) pp_.reserve(a, paths()[a]);
}

bool LnsImprovement::replanInPlace(const std::vector<int>& n, std::map<int, TimedPath>& fresh,
                                   double& gain) {
  std::vector<int> order = n;
  std::shuffle(order.begin(), order.end(), rng_);
  std::map<int, std::vector<int>> old;
  for (int a : order) old[a] = pp_.withdraw(a);
  bool planned = true;
  for (int a : order) {
    if (deadline_.expired()) {
      planned = false;
      break;
    }
    SippResult r = pp_.planAgent(a);
    if (r.status != SippResult::Status::Found) {
      planned = false;
      break;
    }
    pp_.reserve(a, r.path);
    fresh[a] = std::move(r.path);
  }
  gain = 0;
  if (planned)
    for (auto& [a, p] : fresh) gain += cost(a) - p.back().t;
  if (planned && gain > 1e-9 * std::max(1.0, soc_)) return true;
  // Restore the old reservations.
  for (auto& [a, p] : fresh) pp_.withdraw(a);
  for (auto& [a, ids] : old) pp_.reinstate(a, ids);
  return false;
}

bool LnsImprovement::step() {
  ++steps_;
  // Withdrawn segments stay filed: start afresh when they outnumber the live ones.
  if (pp_.table().numSegments() > 2 * pp_.table().numLive() + 4096) reserveAll();
  Kind kind = Kind::Random;
  if (opt_.kind == "adaptive") {
    std::discrete_distribution<int> pick(weights_.begin(), weights_.end());
    kind = static_cast<Kind>(pick(rng_));
  } else if (opt_.kind == "agent") {
    kind = Kind::Agent;
  } else if (opt_.kind == "map") {
    kind = Kind::Map;
  }
  const std::vector<int> n = neighbourhood(kind);
  std::map<int, TimedPath> fresh;
  double gain = 0;  // (0 when some agent of n found no path)
  const bool kept = replanInPlace(n, fresh, gain);
  double& w = weights_[static_cast<int>(kind)];
  w = kReaction * std::max(0.0, gain) + (1 - kReaction) * w;
  const double top = *std::max_element(weights_.begin(), weights_.end());
  for (double& x : weights_) x = std::max(x, kWeightFloor * top);
  if (!kept) return false;  // (restored)
  std::vector<TimedPath>& paths = pp_.paths();
  for (auto& [a, p] : fresh) {
    index(a, false);
    paths[a] = std::move(p);
    index(a, true);
  }
  soc_ -= gain;
  tabu_.clear();
  return true;
}

}  // namespace mapf
