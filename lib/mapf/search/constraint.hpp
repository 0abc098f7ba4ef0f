#pragma once
// A constraint of the constraint tree (CBS's high level) on one agent's plan.
#include <cstdint>

#include <mapf/model/graph.hpp>

namespace mapf {

struct Constraint {
  enum class Kind : uint8_t {
    Vertex,  // the agent may not be at `to` at time t
    Edge,    // the agent may not move from -> to arriving at time t
    Enter,   // the agent may not arrive at `to` at time t from another vertex (waiting is fine)
    VertexFrom,  // the agent may not be at `to` at any time >= t (target reasoning)
    Unfinished,  // the agent may not be at its target for good at t: its cost exceeds t
    At,          // the agent must be at `to` at time t (a positive constraint: disjoint splitting)
    Range,       // the agent may not be at `to` at any time in [t0, t] (corridor reasoning)
  };
  Kind kind = Kind::Vertex;
  int agent = -1;
  VertexId from = kNoVertex;
  VertexId to = kNoVertex;
  int t = 0;
  int t0 = 0;  // Range only: the first forbidden time

  static Constraint vertex(int agent, VertexId v, int t) { return {Kind::Vertex, agent, kNoVertex, v, t}; }
  static Constraint edge(int agent, VertexId u, VertexId v, int t) { return {Kind::Edge, agent, u, v, t}; }
  static Constraint enter(int agent, VertexId v, int t) { return {Kind::Enter, agent, kNoVertex, v, t}; }
  static Constraint vertexFrom(int agent, VertexId v, int t) { return {Kind::VertexFrom, agent, kNoVertex, v, t}; }
  static Constraint at(int agent, VertexId v, int t) { return {Kind::At, agent, kNoVertex, v, t}; }
  static Constraint range(int agent, VertexId v, int t0, int t1) {
    return {Kind::Range, agent, kNoVertex, v, t1, t0};
  }
  static Constraint unfinished(int agent, int t) { return {Kind::Unfinished, agent, kNoVertex, kNoVertex, t}; }
};

}  // namespace mapf
