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

// Distance between segments p0-p1 and q0-q1 (either may be a point): the clamped closest
// points (Ericson, Real-Time Collision Detection, 5.1.9).
double segmentDistance(Vector3 p0, Vector3 p1, Vector3 q0, Vector3 q1) {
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

// Slack on the filing distance: rounding, and point agents, whose reach is 0 (they interact
// where they share a point, within kPointShareTolerance).
constexpr double kFilingSlack = 1e-6;

}  // namespace

ReservationTable::ReservationTable(const Graph& g, std::vector<double> reach)
    : g_(g), reach_(std::move(reach)) {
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

template <class F>
void ReservationTable::forCells(const Box& b, F&& f) const {
  auto index = [&](double v, double origin, int count) {
    return std::clamp(static_cast<int>(std::floor((v - origin) / cell_)), 0, count - 1);
  };
  const int cx0 = index(b.xlo, x0_, nx_), cx1 = index(b.xhi, x0_, nx_);
  const int cy0 = index(b.ylo, y0_, ny_), cy1 = index(b.yhi, y0_, ny_);
  for (int y = cy0; y <= cy1; ++y)
    for (int x = cx0; x <= cx1; ++x) f(static_cast<size_t>(y) * nx_ + x);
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
    file(id, s);
  }
}

void ReservationTable::file(int id, const ReservedSegment& s) {
  const double range = reach_[s.agent] + maxReach_ + kFilingSlack;
  const Vector3 p = s.motion.from, q = s.motion.to;
  const Box box{std::min(p.x, q.x) - range, std::min(p.y, q.y) - range,
                std::max(p.x, q.x) + range, std::max(p.y, q.y) + range};
  if (++stamp_ == 0) {
    std::fill(vertexSeen_.begin(), vertexSeen_.end(), 0);
    std::fill(edgeSeen_.begin(), edgeSeen_.end(), 0);
    stamp_ = 1;
  }
  forCells(box, [&](size_t c) {
    for (VertexId v : cellVertices_[c]) {
      if (vertexSeen_[v] == stamp_) continue;
      vertexSeen_[v] = stamp_;
      const Vector3 x = vec(g_.position(v));
      if (segmentDistance(p, q, x, x) < range) nearVertex_[v].push_back(id);
    }
    for (int e : cellEdges_[c]) {
      if (edgeSeen_[e] == stamp_) continue;
      edgeSeen_[e] = stamp_;
      const Vector3 a = vec(g_.position(edgeEnds_[e].first)), b = vec(g_.position(edgeEnds_[e].second));
      if (segmentDistance(p, q, a, b) < range) nearEdge_[e].push_back(id);
    }
  });
}

void ReservationTable::clear() {
  segments_.clear();
  for (auto& l : nearVertex_) l.clear();
  for (auto& l : nearEdge_) l.clear();
}

}  // namespace mapf
