#include <mapf/continuous/paths_collide.hpp>

#include <mapf/continuous/conflicts.hpp>
#include <mapf/validate/continuous_validator.hpp>
#include <mapf/validate/disc_collision.hpp>

namespace mapf {

namespace {

// Segment k of a path as the validator's moving disc (the last one rests forever).
MovingDisc segmentDisc(const Graph& g, const TimedPath& p, size_t k, double radius) {
  const bool last = k + 1 == p.size();
  MovingDisc d;
  d.t0 = p[k].t;
  d.t1 = last ? kInf : p[k + 1].t;
  d.from = g.position(p[k].v);
  d.to = last ? d.from : g.position(p[k + 1].v);
  d.radius = radius;
  return d;
}

}  // namespace

bool pathsCollide(const Problem& problem, const PairGeometry& geometry, int a, const TimedPath& pa,
                  int b, const TimedPath& pb) {
  const Agent &A = problem.agents[a], &B = problem.agents[b];
  if (!A.shape.empty() || !B.shape.empty() || A.radius == 0 || B.radius == 0 || pa.empty() ||
      pb.empty())
    return firstConflict(a, pa, b, pb, problem.g(), geometry).has_value();
  const double tolerance = ContinuousValidationOptions{}.overlapTolerance;
  // The segments of both in time order, each pair whose windows meet.
  size_t i = 0, j = 0;
  while (i < pa.size() && j < pb.size()) {
    const MovingDisc da = segmentDisc(problem.g(), pa, i, A.radius);
    const MovingDisc db = segmentDisc(problem.g(), pb, j, B.radius);
    if (da.t1 >= db.t0 && db.t1 >= da.t0 && discCollisionInterval(da, db, tolerance)) return true;
    if (da.t1 < db.t1) {
      ++i;
    } else {
      ++j;
    }
  }
  return false;
}

}  // namespace mapf
