#pragma once
// Random bodies of the tests (sampled_geometry.hpp) for the shaped-agent property tests, with
// the shape texts Agent::shape takes; all numbers are k / 100, which the texts give exactly.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "continuous_cases.hpp"
#include "sampled_geometry.hpp"

namespace mapf::test {

inline double hundredths(std::mt19937& rng, double lo, double hi) {
  return cases_detail::hundredths(rng, lo, hi);
}

// A random convex polygon: the hull of 3-6 points in [-size/2, size/2]^2 (coordinates k / 100),
// not too thin.
inline Body randomPolygon(std::mt19937& rng, double size) {
  for (;;) {
    std::vector<V3> points;
    for (int k = cases_detail::integer(rng, 3, 6); k > 0; --k)
      points.push_back(
          {hundredths(rng, -size / 2, size / 2), hundredths(rng, -size / 2, size / 2), 0});
    const std::vector<V3> hull = convexHullOf(points);
    double area = 0;
    for (size_t k = 0; k < hull.size(); ++k)
      area += cross(hull[k], hull[(k + 1) % hull.size()]).z / 2;
    if (hull.size() >= 3 && area > 0.06 * size * size) return polygonBody(hull);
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
