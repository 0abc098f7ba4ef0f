#include <mapf/search/constraint_table.hpp>

#include <algorithm>

namespace mapf {

void MoveReservations::add(VertexId from, VertexId to, int t) {
  if (t >= static_cast<int>(byTime_.size())) byTime_.resize(t + 1);
  byTime_[t].push_back({from, to});
}

bool MoveReservations::closesCycle(VertexId u, VertexId v, int t) const {
  if (t < 0 || t >= static_cast<int>(byTime_.size())) return false;
  const std::vector<Move>& moves = byTime_[t];
  // Depth-first search over the reserved moves at t, from v; few moves share a time step,
  // so a linear scan per vertex is cheaper than an index.
  std::vector<VertexId> stack{v}, seen{v};
  while (!stack.empty()) {
    const VertexId x = stack.back();
    stack.pop_back();
    for (const Move& m : moves) {
      if (m.from != x) continue;
      if (m.to == u) return true;
      if (std::find(seen.begin(), seen.end(), m.to) != seen.end()) continue;
      seen.push_back(m.to);
      stack.push_back(m.to);
    }
  }
  return false;
}

void ConstraintTable::clear() {
  for (VertexId v : touched_) byVertex_[v].clear();
  touched_.clear();
  horizon_ = -1;
  unfinishedUntil_ = -1;
  requiredAt_.clear();
  moves_ = nullptr;
}

void ConstraintTable::push(VertexId v, const Entry& e) {
  if (byVertex_[v].empty()) touched_.push_back(v);
  byVertex_[v].push_back(e);
  horizon_ = std::max(horizon_, e.t1 == kForever ? e.t0 : e.t1 - 1);
}

void ConstraintTable::add(const Constraint& c) {
  switch (c.kind) {
    case Constraint::Kind::Vertex: addVertex(c.to, c.t, c.t + 1); break;
    case Constraint::Kind::Edge: addEdge(c.from, c.to, c.t); break;
    case Constraint::Kind::Enter: addEnter(c.to, c.t, c.t + 1); break;
    case Constraint::Kind::VertexFrom: addVertex(c.to, c.t, kForever); break;
    case Constraint::Kind::Range: addVertex(c.to, c.t0, c.t + 1); break;
    case Constraint::Kind::Unfinished:
      unfinishedUntil_ = std::max(unfinishedUntil_, c.t);
      horizon_ = std::max(horizon_, c.t);
      break;
    case Constraint::Kind::At:
      if (c.t >= static_cast<int>(requiredAt_.size())) requiredAt_.resize(c.t + 1, kNoVertex);
      requiredAt_[c.t] = c.to;
      horizon_ = std::max(horizon_, c.t);
      break;
  }
}

void ConstraintTable::addVertex(VertexId v, int t0, int t1) {
  push(v, {Constraint::Kind::Vertex, kNoVertex, t0, t1});
}

void ConstraintTable::addEdge(VertexId u, VertexId v, int t) {
  push(v, {Constraint::Kind::Edge, u, t, t + 1});
}

void ConstraintTable::addEdge(VertexId u, VertexId v, int t0, int t1) {
  push(v, {Constraint::Kind::Edge, u, t0, t1});
}

void ConstraintTable::addEnter(VertexId v, int t0, int t1) {
  push(v, {Constraint::Kind::Enter, kNoVertex, t0, t1});
}

bool ConstraintTable::vertexBlocked(VertexId v, int t) const {
  if (const VertexId r = requiredAt(t); r != kNoVertex && r != v) return true;
  for (const Entry& e : byVertex_[v])
    if (e.kind == Constraint::Kind::Vertex && t >= e.t0 && t < e.t1) return true;
  return false;
}

bool ConstraintTable::actionBlocked(VertexId u, VertexId v, int t) const {
  if (const VertexId r = requiredAt(t); r != kNoVertex && r != v) return true;
  for (const Entry& e : byVertex_[v]) {
    if (t < e.t0 || t >= e.t1) continue;
    switch (e.kind) {
      case Constraint::Kind::Vertex: return true;
      case Constraint::Kind::Edge:
        if (e.from == u) return true;
        break;
      case Constraint::Kind::Enter:
        if (u != v) return true;
        break;
      case Constraint::Kind::VertexFrom:  // stored as Vertex entries
      case Constraint::Kind::Range:       // stored as Vertex entries
      case Constraint::Kind::Unfinished:  // not per vertex (unfinishedUntil)
      case Constraint::Kind::At:          // not per vertex (requiredAt)
        break;
    }
  }
  return moves_ != nullptr && u != v && moves_->closesCycle(u, v, t);
}

int ConstraintTable::lastVertexBlock(VertexId v) const {
  int last = -1;
  for (const Entry& e : byVertex_[v])
    if (e.kind == Constraint::Kind::Vertex) last = std::max(last, e.t1 == kForever ? kForever : e.t1 - 1);
  return last;
}

int ConstraintTable::lastWaitBlock(VertexId v) const {
  // Staying at v from time f on does every wait at v arriving after f: a forbidden wait
  // arriving at t needs f >= t, so the agent may finish only after t - 1.
  int last = -1;
  for (const Entry& e : byVertex_[v])
    if (e.kind == Constraint::Kind::Edge && e.from == v)
      last = std::max(last, e.t1 == kForever ? kForever : e.t1 - 2);
  return last;
}

}  // namespace mapf
