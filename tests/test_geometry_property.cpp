// Property tests: on thousands of random pairs of shapes and motions (fixed seeds), the
// closed-form overlap interval agrees with FCL's discrete collision test (an independent
// implementation: GJK/EPA in libccd) sampled over the common time window, and its ends agree
// with the boundary FCL finds by bisection.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include <mapf/geometry/conflict_kinds.hpp>
#include <mapf/geometry/convex_hull.hpp>
#include <mapf/geometry/fcl_shape.hpp>
#include <mapf/geometry/timed_pair.hpp>

using namespace mapf;
using namespace mapf::geometry;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Rng {
  std::mt19937 gen;
  explicit Rng(unsigned seed) : gen(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen); }
};

Shape randomShape(Rng& rng, int dim) {
  if (rng.integer(0, 9) == 0) return Shape::point(dim);
  const int pick = rng.integer(0, dim == 2 ? 2 : 3);
  if (dim == 2) {
    if (pick == 0) return Shape::disc(rng.uniform(0.2, 1.0));
    if (pick == 1)
      return Shape::rectangle(rng.uniform(0.2, 1.5), rng.uniform(0.2, 1.5), rng.uniform(-kPi, kPi));
    for (;;) {
      std::vector<Vec3> pts;
      for (int i = rng.integer(3, 7); i > 0; --i) pts.emplace_back(rng.uniform(-1, 1), rng.uniform(-1, 1), 0);
      const std::vector<Vec3> hull = convexHull2(pts);
      if (hull.size() >= 3) return Shape::polygon(hull);
    }
  }
  if (pick == 0) return Shape::sphere(rng.uniform(0.2, 1.0));
  if (pick == 1)
    return Shape::box(rng.uniform(0.2, 1.5), rng.uniform(0.2, 1.5), rng.uniform(0.2, 1.5),
                      rng.uniform(-kPi, kPi));
  if (pick == 2) return Shape::capsule(rng.uniform(0.1, 0.6), rng.uniform(0, 1.5));
  for (;;) {
    std::vector<Vec3> pts;
    for (int i = rng.integer(5, 10); i > 0; --i)
      pts.emplace_back(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    if (convexHull3(pts).dimension == 3) return Shape::convexMesh(pts);
  }
}

Point randomPoint(Rng& rng, int dim, double extent) {
  return Point{rng.uniform(-extent, extent), rng.uniform(-extent, extent),
               dim == 3 ? rng.uniform(-extent, extent) : 0};
}

Motion randomMotion(Rng& rng, int dim) {
  const double t0 = rng.uniform(0, 1), t1 = t0 + rng.uniform(1, 4);
  const Point from = randomPoint(rng, dim, 2.5);
  if (rng.uniform(0, 1) < 0.25) return Motion::wait(from, t0, t1);
  return Motion::move(from, randomPoint(rng, dim, 2.5), t0, t1);
}

struct Tally {
  int cases = 0, colliding = 0, samples = 0, boundaries = 0, fclMisses = 0;
};

// Second oracle for two polygonal shapes in the plane: the penetration depth by the
// separating axis theorem (the least overlap of the projections on the edge normals).
std::optional<double> satDepth(const Shape& sa, const Vec3& pa, const Shape& sb, const Vec3& pb) {
  const auto polygonal = [](const Shape& s) {
    return s.kind() == ShapeKind::Rectangle || s.kind() == ShapeKind::Polygon;
  };
  if (!polygonal(sa) || !polygonal(sb)) return std::nullopt;
  std::vector<Vec3> A, B;
  for (const Vec3& c : sa.core()) A.push_back(c + pa);
  for (const Vec3& c : sb.core()) B.push_back(c + pb);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double depth = kInf;
  for (const auto* poly : {&A, &B})
    for (size_t i = 0; i < poly->size(); ++i) {
      const Vec3 e = (*poly)[(i + 1) % poly->size()] - (*poly)[i];
      const Vec3 n = Vec3(e.y(), -e.x(), 0).normalized();
      double a0 = kInf, a1 = -kInf, b0 = kInf, b1 = -kInf;
      for (const Vec3& p : A) a0 = std::min(a0, p.dot(n)), a1 = std::max(a1, p.dot(n));
      for (const Vec3& p : B) b0 = std::min(b0, p.dot(n)), b1 = std::max(b1, p.dot(n));
      depth = std::min(depth, std::min(a1, b1) - std::max(a0, b0));
    }
  return depth;
}

// A pair of shapes for both implementations.
struct Pair {
  ShapePair exact;
  FclShape fa, fb;
  Pair(const Shape& a, const Shape& b) : exact(a, b), fa(a), fb(b) {}
};

// FCL's verdict at time t.
bool fclAt(const Pair& pair, const Motion& a, const Motion& b, double t) {
  return fclCollide(pair.fa, a.positionAt(t), pair.fb, b.positionAt(t));
}

// The time in (lo, hi) where FCL's verdict changes, by bisection (verdict at lo != at hi).
double fclBoundary(const Pair& pair, const Motion& a, const Motion& b, double lo, double hi) {
  const bool atLo = fclAt(pair, a, b, lo);
  for (int i = 0; i < 40; ++i) {
    const double mid = (lo + hi) / 2;
    (fclAt(pair, a, b, mid) == atLo ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

// Times within this distance of an interval end are not sampled: there the depth is below
// FCL's own tolerance (1e-6 in distance) times the relative speed.
double ambiguity(const Motion& a, const Motion& b) {
  const double speed = (a.velocity() - b.velocity()).norm();
  return 1e-5 / std::max(speed, 1e-3);
}

void checkCase(const Pair& pair, const Motion& a, const Motion& b, Tally& tally) {
  const double lo = std::max(a.t0, b.t0), hi = std::min(a.t1, b.t1);
  if (!(lo < hi)) return;
  ++tally.cases;
  const auto iv = pair.exact.overlapInterval(a, b);
  if (iv) {
    ++tally.colliding;
    ASSERT_LE(lo, iv->enter);
    ASSERT_LE(iv->enter, iv->exit);
    ASSERT_LE(iv->exit, hi);
  }
  const double margin = ambiguity(a, b);
  constexpr int kSamples = 12;
  for (int k = 0; k < kSamples; ++k) {
    const double t = lo + (k + 0.5) / kSamples * (hi - lo);
    if (iv && std::min(std::abs(t - iv->enter), std::abs(t - iv->exit)) < margin) continue;
    const bool expected = iv && t > iv->enter && t < iv->exit;
    ++tally.samples;
    ASSERT_EQ(fclAt(pair, a, b, t), expected)
        << pair.fa.shape.describe() << " vs " << pair.fb.shape.describe() << " at t = " << t
        << (iv ? " interval [" + std::to_string(iv->enter) + ", " + std::to_string(iv->exit) + "]"
               : " no interval");
    if (const auto depth = satDepth(pair.fa.shape, a.positionAt(t), pair.fb.shape, b.positionAt(t))) {
      ASSERT_EQ(*depth > 0, expected) << "SAT disagrees at t = " << t;
    }
  }
  // The ends of a clear overlap: FCL's own boundary by bisection. FCL decides contact to
  // about 1e-6 in distance, so the time tolerance is that over the rate at which the two
  // separate there (measured with FCL's distance a little outside the end); grazing ends,
  // whose rate is tiny, are skipped.
  if (iv && iv->exit - iv->enter > 10 * margin) {
    const double mid = (iv->enter + iv->exit) / 2;
    for (const auto& [end, outside] : {std::pair{iv->enter, lo}, std::pair{iv->exit, hi}}) {
      if (std::abs(end - outside) < 10 * margin) continue;  // the overlap reaches the window's end
      if (fclAt(pair, a, b, outside) || !fclAt(pair, a, b, mid)) continue;  // FCL unsure: skip
      const double step = std::min(1e-3, std::abs(end - outside) / 2);
      const double probe = end + (outside < end ? -step : step);
      const double rate = fclDistance(pair.fa, a.positionAt(probe), pair.fb, b.positionAt(probe)) / step;
      if (rate < 1e-2) continue;
      ++tally.boundaries;
      const double fclEnd = fclBoundary(pair, a, b, std::min(outside, mid), std::max(outside, mid));
      if (std::abs(fclEnd - end) <= 1e-5 / rate) continue;
      // FCL's GJK (libccd) now and then reports a collision of convex prisms that are apart
      // (by up to a few 1e-2 in these scenes); then the exact SAT depth must confirm our end.
      const auto depth = satDepth(pair.fa.shape, a.positionAt(end), pair.fb.shape, b.positionAt(end));
      ASSERT_TRUE(depth && std::abs(*depth) < 1e-9)
          << pair.fa.shape.describe() << " vs " << pair.fb.shape.describe() << ": end " << end
          << ", FCL's " << fclEnd;
      ++tally.fclMisses;
    }
  }
}

void runProperty(int dim, unsigned seed, int numCases) {
  Rng rng(seed);
  Tally tally;
  for (int i = 0; i < numCases && !::testing::Test::HasFatalFailure(); ++i) {
    const Shape a = randomShape(rng, dim);
    const Pair pair(a, randomShape(rng, dim));
    for (int j = 0; j < 4; ++j) checkCase(pair, randomMotion(rng, dim), randomMotion(rng, dim), tally);
  }
  // The random scenes must exercise both outcomes and the boundaries.
  EXPECT_GT(tally.colliding, tally.cases / 10);
  EXPECT_LT(tally.colliding, tally.cases * 9 / 10);
  EXPECT_GT(tally.boundaries, tally.colliding / 2);
  EXPECT_LE(tally.fclMisses, tally.boundaries / 1000);
  std::printf("dim %d: %d cases, %d colliding, %d samples, %d boundaries checked, %d FCL misses\n",
              dim, tally.cases, tally.colliding, tally.samples, tally.boundaries, tally.fclMisses);
}

}  // namespace

TEST(GeometryProperty, PlanarIntervalsMatchFclSampling) { runProperty(2, 20261213, 500); }

TEST(GeometryProperty, SpatialIntervalsMatchFclSampling) { runProperty(3, 4242, 300); }
