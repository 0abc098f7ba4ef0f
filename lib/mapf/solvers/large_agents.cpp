#include <mapf/solvers/large_agents.hpp>

#include <algorithm>
#include <stdexcept>

#include <mapf/search/distance_table.hpp>
#include <mapf/solvers/preflight.hpp>

namespace mapf {

namespace {

VertexId pos(const DiscretePath& p, int t) {
  return t < static_cast<int>(p.size()) ? p[t] : p.back();
}

struct CellBox {
  int xlo, ylo, xhi, yhi;
};

CellBox boxOf(const Grid& grid, const DiscretePath& p) {
  CellBox b{grid.cellOf(p[0]).x, grid.cellOf(p[0]).y, grid.cellOf(p[0]).x, grid.cellOf(p[0]).y};
  for (VertexId v : p) {
    const Cell c = grid.cellOf(v);
    b.xlo = std::min(b.xlo, c.x), b.xhi = std::max(b.xhi, c.x);
    b.ylo = std::min(b.ylo, c.y), b.yhi = std::max(b.yhi, c.y);
  }
  return b;
}

// Whether two boxes of cell centres are farther apart (along x or y) than `reach`.
bool apart(const CellBox& a, const CellBox& b, double reach) {
  return a.xlo - b.xhi > reach || b.xlo - a.xhi > reach || a.ylo - b.yhi > reach ||
         b.ylo - a.yhi > reach;
}

ConflictPtr makeConflict(ConflictKind kind, int t, int a, std::vector<Constraint> ca, int b,
                         std::vector<Constraint> cb) {
  auto c = std::make_shared<Conflict>();
  c->kind = kind;
  c->t = t;
  c->agents = {a, b};
  c->branches = {std::move(ca), std::move(cb)};
  return c;
}

int squaredDistance(const Grid& grid, VertexId u, VertexId v) {
  const Cell a = grid.cellOf(u), b = grid.cellOf(v);
  return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y);
}

// Multi-constraint branching (Li et al. 2019): sets Sa of a's actions and Sb of b's actions
// in one step such that every action of Sa collides with every action of Sb; then every
// conflict-free plan avoids all of Sa or all of Sb, so the two children "a avoids Sa" and
// "b avoids Sb" lose no plan. Grown greedily from the conflicting pair, alternating between
// the agents, nearest candidates first (waits only when `resting`: the vertex form).
struct MutualSets {
  std::vector<GridAction> a, b;
};

MutualSets mutuallyColliding(const FootprintTable& table, int fa, GridAction xa, int fb,
                             GridAction xb, bool resting) {
  const Grid& grid = table.grid();
  auto candidates = [&](int self, int other, GridAction mine, GridAction theirs) {
    std::vector<GridAction> c;
    table.collidingActions(self, other, theirs, c);
    c.erase(std::remove_if(c.begin(), c.end(),
                           [&](const GridAction& x) {
                             return (resting && x.from != x.to) ||
                                    (x.from == mine.from && x.to == mine.to);
                           }),
            c.end());
    std::stable_sort(c.begin(), c.end(), [&](const GridAction& x, const GridAction& y) {
      return squaredDistance(grid, x.from, mine.from) + squaredDistance(grid, x.to, mine.to) <
             squaredDistance(grid, y.from, mine.from) + squaredDistance(grid, y.to, mine.to);
    });
    return c;
  };
  MutualSets s{{xa}, {xb}};
  const std::vector<GridAction> ca = candidates(fa, fb, xa, xb), cb = candidates(fb, fa, xb, xa);
  size_t ia = 0, ib = 0;
  auto tryAdd = [&](int self, int other, const GridAction& x, std::vector<GridAction>& mine,
                    const std::vector<GridAction>& theirs) {
    for (const GridAction& y : theirs)
      if (!table.collide(self, x, other, y)) return;
    mine.push_back(x);
  };
  while (ia < ca.size() || ib < cb.size()) {
    if (ia < ca.size()) tryAdd(fa, fb, ca[ia++], s.a, s.b);
    if (ib < cb.size()) tryAdd(fb, fa, cb[ib++], s.b, s.a);
  }
  return s;
}

std::vector<Constraint> constraintsOf(int agent, const std::vector<GridAction>& actions, int t,
                                      bool resting) {
  std::vector<Constraint> out;
  for (const GridAction& x : actions)
    out.push_back(resting ? Constraint::vertex(agent, x.to, t)
                          : Constraint::edge(agent, x.from, x.to, t));
  return out;
}

}  // namespace

std::string largeAgentsUnsupported(const Problem& problem, const std::string& solver) {
  const std::string who = solver + " with large agents (shapes or radii): ";
  if (!problem.onGrid()) return who + "grids only (use ccbs on roadmaps)";
  if (problem.grid->neighborhood() != 4)
    return who + "4-neighbour grids only: every action takes one time step, and the validator "
                 "requires a move to last its length / speed, which a diagonal move of one "
                 "step breaks (use --neighborhood 4, or ccbs)";
  for (int i = 0; i < problem.numAgents(); ++i)
    if (problem.agents[i].speed != 1)
      return who + "agent " + std::to_string(i) +
             " has speed " + std::to_string(problem.agents[i].speed) +
             "; one cell per time step needs speed 1";
  if (problem.rules.atTarget != AtTarget::Stay)
    return who + "stay-at-target only (a large agent cannot vanish from its target)";
  if (!(problem.rules.forbidden == ConflictSet::standard()))
    return who + "the conflicts are the shapes' collisions, so --forbid does not apply; "
                 "leave it at the default (vertex,edge,swapping)";
  return "";
}

std::string refuseLargeAgents(const Problem& problem, const std::string& solver) {
  if (!anyLargeAgent(problem)) return "";
  return solver + " plans point agents only, and some agent has a shape or a radius; use cbs "
                  "or pp (4-neighbour grids) or ccbs for large agents";
}

std::unique_ptr<FootprintTable> makeFootprintTable(const Problem& problem,
                                                   const Deadline& deadline) {
  return std::make_unique<FootprintTable>(problem, makeFootprintGeometry(problem), deadline);
}

std::vector<std::vector<int>> footprintDistances(const Problem& problem,
                                                 const FootprintTable& table,
                                                 const Deadline& deadline) {
  std::vector<std::vector<int>> d;
  for (int i = 0; i < problem.numAgents() && !deadline.expired(); ++i)
    d.push_back(stepsToTarget(table.usableGraph(table.footprintOf(i)), problem.agents[i].goal));
  return d;
}

std::string largeAgentsInfeasible(const Problem& problem, const FootprintTable& table,
                                  const std::vector<std::vector<int>>& distances) {
  const int n = problem.numAgents();
  for (int i = 0; i < n; ++i) {
    const Agent& a = problem.agents[i];
    const int f = table.footprintOf(i);
    const std::string who = "agent " + std::to_string(i) + " (" + table.geometry().describe(f) + ")";
    for (auto [v, what] : {std::pair{a.start, "source"}, std::pair{a.goal, "target"}})
      if (!table.usableVertex(f, v))
        return who + " cannot rest at its " + what + " " + describeVertex(problem, v) +
               ": its shape overlaps a blocked or outside cell there";
    if (distances[i][a.start] >= kUnreachable)
      return who + ": target " + describeVertex(problem, a.goal) +
             " is unreachable from its source " + describeVertex(problem, a.start) +
             " by the moves its shape can make";
  }
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const Agent &a = problem.agents[i], &b = problem.agents[j];
      const int fi = table.footprintOf(i), fj = table.footprintOf(j);
      const std::string pair = "agents " + std::to_string(i) + " and " + std::to_string(j);
      if (table.restingOverlap(fi, a.start, fj, b.start))
        return pair + " overlap at their sources";
      if (table.restingOverlap(fi, a.goal, fj, b.goal))
        return pair + " would overlap at their targets, where both stay";
    }
  return "";
}

// Target reasoning for large agents: `finished` rests at its target from before t on, and
// `other` rests overlapping it at t. Either finished's cost exceeds t, or it rests there for
// ever from t, and then other may not rest at any vertex overlapping it at any time >= t.
ConflictPtr largeTargetConflict(const FootprintTable& table, int finished, VertexId target,
                                int other, VertexId at, int t) {
  const int ff = table.footprintOf(finished), fo = table.footprintOf(other);
  std::vector<GridAction> hits;
  table.collidingActions(fo, ff, {target, target}, hits);
  std::vector<Constraint> away{Constraint::vertexFrom(other, at, t)};
  for (const GridAction& h : hits)
    if (h.from == h.to && h.to != at) away.push_back(Constraint::vertexFrom(other, h.to, t));
  auto c = std::make_shared<Conflict>();
  c->kind = ConflictKind::Vertex;
  c->target = true;
  c->t = t;
  c->agents = {finished, other};
  c->branches = {{Constraint::unfinished(finished, t)}, std::move(away)};
  return c;
}

ConflictPtr largeAgentConflict(const FootprintTable& table, int a, const DiscretePath& pa, int b,
                               const DiscretePath& pb, bool multiConstraint, bool targetReasoning) {
  const int fa = table.footprintOf(a), fb = table.footprintOf(b);
  const FootprintGeometry& geo = table.geometry();
  const Grid& grid = table.grid();
  if (apart(boxOf(grid, pa), boxOf(grid, pb), geo.boundingRadius(fa) + geo.boundingRadius(fb)))
    return nullptr;
  // The conflict of a's action xa and b's action xb, at time t (resting) or arriving at t.
  auto conflict = [&](GridAction xa, GridAction xb, int t, bool resting) {
    MutualSets s{{xa}, {xb}};
    if (multiConstraint) s = mutuallyColliding(table, fa, xa, fb, xb, resting);
    return makeConflict(resting ? ConflictKind::Vertex : ConflictKind::Edge, t, a,
                        constraintsOf(a, s.a, t, resting), b, constraintsOf(b, s.b, t, resting));
  };
  const int last = static_cast<int>(std::max(pa.size(), pb.size())) - 1;
  for (int t = 0; t <= last; ++t) {
    const VertexId va = pos(pa, t), vb = pos(pb, t);
    if (table.restingOverlap(fa, va, fb, vb)) {
      if (targetReasoning && t >= static_cast<int>(pa.size()) - 1)
        return largeTargetConflict(table, a, va, b, vb, t);
      if (targetReasoning && t >= static_cast<int>(pb.size()) - 1)
        return largeTargetConflict(table, b, vb, a, va, t);
      return conflict({va, va}, {vb, vb}, t, true);
    }
    if (t == last) break;
    const VertexId wa = pos(pa, t + 1), wb = pos(pb, t + 1);
    // When they also overlap resting at t + 1, the vertex conflict there is found next
    // (its constraints are the stronger ones).
    if (table.collide(fa, {va, wa}, fb, {vb, wb}) && !table.restingOverlap(fa, wa, fb, wb))
      return conflict({va, wa}, {vb, wb}, t + 1, false);
  }
  return nullptr;
}

bool largeBranchForced(const StepGraph& g, const Mdd& mdd, const std::vector<Constraint>& branch) {
  if (mdd.levels.empty() || branch.empty()) return false;
  const int depth = mdd.depth();
  auto level = [&](int t) -> std::vector<VertexId> {
    if (t < 0) return {};
    return t > depth ? std::vector<VertexId>{mdd.goal} : mdd.levels[t];
  };
  auto inSet = [&](Constraint::Kind kind, VertexId from, VertexId to, int t) {
    return std::any_of(branch.begin(), branch.end(), [&](const Constraint& c) {
      return c.kind == kind && c.to == to && c.t == t &&
             (kind != Constraint::Kind::Edge || c.from == from);
    });
  };
  const Constraint& first = branch.front();
  switch (first.kind) {
    case Constraint::Kind::Unfinished: return depth <= first.t;  // every cheapest path is done
    case Constraint::Kind::Vertex: {  // every path is somewhere in level t
      for (VertexId v : level(first.t))
        if (!inSet(Constraint::Kind::Vertex, kNoVertex, v, first.t)) return false;
      return true;
    }
    case Constraint::Kind::Edge: {  // every step of the MDD into level t is forbidden
      const std::vector<VertexId> before = level(first.t - 1), after = level(first.t);
      for (VertexId u : before)
        for (VertexId v : after)
          if ((u == v || g.hasEdge(u, v)) && !inSet(Constraint::Kind::Edge, u, v, first.t))
            return false;
      return true;
    }
    case Constraint::Kind::VertexFrom: {  // some level from t on lies wholly in the set
      for (int t = first.t; t <= std::max(first.t, depth + 1); ++t) {
        bool all = true;
        for (VertexId v : level(t))
          all = all && std::any_of(branch.begin(), branch.end(), [&](const Constraint& c) {
                  return c.kind == Constraint::Kind::VertexFrom && c.to == v && c.t <= t;
                });
        if (all) return true;
      }
      return false;
    }
    default: return false;
  }
}

void reserveLargeAgentPath(const FootprintTable& footprints, int fk, int fj,
                           const DiscretePath& path, ConstraintTable& table) {
  std::vector<GridAction> hits;
  const int last = static_cast<int>(path.size()) - 1;
  for (int t = 0; t <= last; ++t) {
    // j resting at path[t]: over [t, t+1) -- for ever from its last step.
    hits.clear();
    footprints.collidingActions(fk, fj, {path[t], path[t]}, hits);
    for (const GridAction& h : hits)
      if (h.from == h.to) table.addVertex(h.from, t, t == last ? kForever : t + 1);
    if (t == last) {
      for (const GridAction& h : hits)
        if (h.from != h.to) table.addEdge(h.from, h.to, t + 1, kForever);
      break;
    }
    // j's action in step [t, t+1].
    hits.clear();
    footprints.collidingActions(fk, fj, {path[t], path[t + 1]}, hits);
    for (const GridAction& h : hits) table.addEdge(h.from, h.to, t + 1, t + 2);
  }
}

}  // namespace mapf
