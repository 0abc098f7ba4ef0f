#include <mapf/continuous/reservation_table.hpp>

#include <algorithm>
#include <cmath>

namespace mapf {

namespace {

Vector3 vec(const Point& p) { return {p.x, p.y, p.z}; }
Vector3 sub(Vector3 a, Vector3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vector3 along(Vector3 p, Vector3 d, double s) { return {p.x + s * d.x, p.y + s * d.y, p.z + s * d.z}; }
double dot(Vector3 a, Vector3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double norm(Vector3 a) { return std::sqrt(dot(a, a)); }

}  // namespace

// The clamped closest points (Ericson, Real-Time Collision Detection, 5.1.9).
double ReservationTable::segmentDistance(Vector3 p0, Vector3 p1, Vector3 q0, Vector3 q1) {
  const Vector3 d1 = sub(p1, p0), d2 = sub(q1, q0), r = sub(p0, q0);
  const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  double s = 0, t = 0;
  if (a <= 0 && e <= 0) return norm(r);
  if (a <= 0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = dot(d1, r);
    if (e <= 0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = dot(d1, d2), denom = a * e - b * b;
      s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return norm(sub(along(p0, d1, s), along(q0, d2, t)));
}


ReservationTable::ReservationTable(const Graph& g, std::vector<double> reach)
    : g_(g), reach_(std::move(reach)), agentSegments_(reach_.size()) {
  for (double r : reach_) maxReach_ = std::max(maxReach_, r);
  const int n = g.numVertices();
  // Undirected edges.
  edgesAt_.assign(n, {});
  for (VertexId u = 0; u < n; ++u)
    for (const Edge& e : g.neighbors(u)) {
      const VertexId a = std::min(u, e.to), b = std::max(u, e.to);
      if (a == b || edgeOf(a, b) >= 0) continue;
      const int id = static_cast<int>(edgeEnds_.size());
      edgeEnds_.push_back({a, b});
      for (VertexId x : {a, b}) {
        auto& at = edgesAt_[x];
        const VertexId other = x == a ? b : a;
        at.insert(std::lower_bound(at.begin(), at.end(), std::make_pair(other, -1)), {other, id});
      }
    }
  // Buckets about the size of an edge (or of a footprint, if larger), at most ~4 per vertex.
  std::vector<double> lengths;
  for (const auto& [a, b] : edgeEnds_) lengths.push_back(g.distance(a, b));
  double cell = 1;
  if (!lengths.empty()) {
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
    cell = lengths[lengths.size() / 2];
  }
  cell = std::max(cell, 2 * maxReach_);
  double xlo = kInf, ylo = kInf, xhi = -kInf, yhi = -kInf;
  for (VertexId v = 0; v < n; ++v) {
    const Point& p = g.position(v);
    xlo = std::min(xlo, p.x);
    ylo = std::min(ylo, p.y);
    xhi = std::max(xhi, p.x);
    yhi = std::max(yhi, p.y);
  }
  if (n == 0) xlo = ylo = xhi = yhi = 0;
  if (!(cell > 0) || !std::isfinite(cell)) cell = 1;
  const double cells = 4.0 * n + 16;
  while (((xhi - xlo) / cell + 1) * ((yhi - ylo) / cell + 1) > cells) cell *= 2;
  x0_ = xlo;
  y0_ = ylo;
  cell_ = cell;
  nx_ = static_cast<int>((xhi - xlo) / cell) + 1;
  ny_ = static_cast<int>((yhi - ylo) / cell) + 1;
  cellVertices_.assign(static_cast<size_t>(nx_) * ny_, {});
  cellEdges_.assign(static_cast<size_t>(nx_) * ny_, {});
  for (VertexId v = 0; v < n; ++v) {
    const Point& p = g.position(v);
    forCells({p.x, p.y, p.x, p.y}, [&](size_t c) { cellVertices_[c].push_back(v); });
  }
  for (int id = 0; id < static_cast<int>(edgeEnds_.size()); ++id) {
    const Point &p = g.position(edgeEnds_[id].first), &q = g.position(edgeEnds_[id].second);
    forCells({std::min(p.x, q.x), std::min(p.y, q.y), std::max(p.x, q.x), std::max(p.y, q.y)},
             [&](size_t c) { cellEdges_[c].push_back(id); });
  }
  nearVertex_.assign(n, {});
  nearEdge_.assign(edgeEnds_.size(), {});
  vertexSeen_.assign(n, 0);
  edgeSeen_.assign(edgeEnds_.size(), 0);
}

int ReservationTable::edgeOf(VertexId from, VertexId to) const {
  const auto& at = edgesAt_[from];
  auto it = std::lower_bound(at.begin(), at.end(), std::make_pair(to, -1));
  return it != at.end() && it->first == to ? it->second : -1;
}

void ReservationTable::reserve(int agent, const TimedPath& path) {
  for (size_t k = 0; k < path.size(); ++k) {
    const bool last = k + 1 == path.size();
    const double t1 = last ? kInf : path[k + 1].t;
    if (!(t1 > path[k].t)) continue;  // a repeated waypoint carries no time
    ReservedSegment s;
    s.agent = agent;
    const Vector3 from = vec(g_.position(path[k].v));
    const Vector3 to = last ? from : vec(g_.position(path[k + 1].v));
    s.motion = DiscMotion{from, to, path[k].t, t1, 0};
    const int id = static_cast<int>(segments_.size());
    segments_.push_back(s);
    live_.push_back(1);
    ++numLive_;
    agentSegments_[agent].push_back(id);
    file(id, s);
  }
}

void ReservationTable::file(int id, const ReservedSegment&) {
  forElements(id, [&](VertexId v) { nearVertex_[v].push_back(id); },
              [&](int e) { nearEdge_[e].push_back(id); });
}

std::vector<int> ReservationTable::withdraw(int agent) {
  std::vector<int> ids = std::move(agentSegments_[agent]);
  agentSegments_[agent].clear();
  for (int id : ids) live_[id] = 0;
  numLive_ -= static_cast<int>(ids.size());
  return ids;
}

void ReservationTable::reinstate(int agent, const std::vector<int>& ids) {
  for (int id : ids) live_[id] = 1;
  numLive_ += static_cast<int>(ids.size());
  agentSegments_[agent] = ids;
}

void ReservationTable::clear() {
  segments_.clear();
  live_.clear();
  for (auto& l : agentSegments_) l.clear();
  numLive_ = 0;
  for (auto& l : nearVertex_) l.clear();
  for (auto& l : nearEdge_) l.clear();
}

}  // namespace mapf
