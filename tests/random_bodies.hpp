#pragma once
// Random bodies of the tests (sampled_geometry.hpp) for the shaped-agent property tests, with
// the shape texts Agent::shape takes; all numbers are k / 100, which the texts give exactly.
#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "continuous_cases.hpp"
#include "sampled_geometry.hpp"

namespace mapf::test {

inline double hundredths(std::mt19937& rng, double lo, double hi) {
  return cases_detail::hundredths(rng, lo, hi);
}

// The strictly convex hull, counter-clockwise, of points with integer coordinates (monotone
// chain; exact, so that no three corners are collinear).
inline std::vector<std::pair<int, int>> convexHullOf(std::vector<std::pair<int, int>> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return {};
  auto turn = [](std::pair<int, int> o, std::pair<int, int> a, std::pair<int, int> b) {
    return (long long)(a.first - o.first) * (b.second - o.second) -
           (long long)(a.second - o.second) * (b.first - o.first);
  };
  std::vector<std::pair<int, int>> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && turn(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && turn(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

// A random convex polygon: the hull of 3-6 points in [-size/2, size/2]^2 with coordinates
// k / 100, not too thin.
inline Body randomPolygon(std::mt19937& rng, double size) {
  const int half = int(std::round(size * 50));
  for (;;) {
    std::vector<std::pair<int, int>> points;
    for (int k = cases_detail::integer(rng, 3, 6); k > 0; --k)
      points.push_back(
          {cases_detail::integer(rng, -half, half), cases_detail::integer(rng, -half, half)});
    const std::vector<std::pair<int, int>> hull = convexHullOf(points);
    if (hull.size() < 3) continue;
    std::vector<V3> corners;
    double area = 0;
    for (size_t k = 0; k < hull.size(); ++k) {
      corners.push_back({hull[k].first / 100.0, hull[k].second / 100.0, 0});
      const auto& a = hull[k];
      const auto& b = hull[(k + 1) % hull.size()];
      area += (double(a.first) * b.second - double(a.second) * b.first) / 2e4;
    }
    if (area > 0.06 * size * size) return polygonBody(corners);
  }
}

// Rectangles, polygons, discs (shaped, or plain with a radius only) and points in 2D; boxes,
// spheres and points in 3D; at most `size` across (boxes: along each side).
inline Body randomShape(std::mt19937& rng, int dimension, double size = 1.2) {
  const double pi = std::acos(-1.0);
  const int pick = cases_detail::integer(rng, 0, 9);
  if (pick == 0) return roundBody(0, dimension, false);
  if (pick == 1) return roundBody(hundredths(rng, 0.15, size * 0.42), dimension, false);
  if (pick <= 3) return roundBody(hundredths(rng, 0.15, size / 2), dimension, true);
  const double side = size / 6;
  if (dimension == 3)
    return boxBody(hundredths(rng, side, size), hundredths(rng, side, size),
                   hundredths(rng, side, size), pick <= 6 ? 0 : hundredths(rng, -pi, pi));
  if (pick <= 6)
    return rectangleBody(hundredths(rng, side, size), hundredths(rng, side, size),
                         pick == 4 ? 0 : hundredths(rng, -pi, pi));
  return randomPolygon(rng, size);
}

// The bounding radius (Agent::radius of a shaped agent), computed here.
inline double boundingRadius(const Body& b) {
  if (b.kind == Body::Round) return b.radius;
  if (b.kind == Body::Box) return norm(b.half);
  double r = 0;
  for (V3 c : b.corners) r = std::max(r, norm(c));
  return r;
}

}  // namespace mapf::test
