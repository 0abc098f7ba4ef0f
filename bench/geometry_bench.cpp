// Geometry benchmark (bench/geometry.sh): timed pair queries per second for several shape
// pairs, unsafe-interval queries per second, and the time to annotate a random roadmap of
// 100,000 undirected edges with a conflict table (built, then loaded from the disk cache).
// Everything is generated from fixed seeds.
//
// Usage: mapf_geometry_bench [EDGES]    (default 100000)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

#include <mapf/geometry/conflict_kinds.hpp>
#include <mapf/geometry/conflict_table.hpp>

using namespace mapf;
using namespace mapf::geometry;

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct MotionPair {
  Motion a, b;
};

// Random moves and waits in a 6 x 6 square (or cube in 3D).
std::vector<MotionPair> randomMotions(int n, unsigned seed, int dim) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> pos(-3, 3), start(0, 1), dur(1, 3), coin(0, 1);
  const auto point = [&] {
    const double x = pos(gen), y = pos(gen);
    return Point{x, y, dim == 3 ? pos(gen) : 0};
  };
  const auto motion = [&] {
    const Point from = point();
    const double t0 = start(gen), t1 = t0 + dur(gen);
    if (coin(gen) < 0.2) return Motion::wait(from, t0, t1);
    return Motion::move(from, point(), t0, t1);
  };
  std::vector<MotionPair> out;
  for (int i = 0; i < n; ++i) out.push_back({motion(), motion()});
  return out;
}

void benchPairs(const char* name, const Shape& a, const Shape& b,
                const std::vector<MotionPair>& motions) {
  const ShapePair pair(a, b);
  int colliding = 0;
  const auto start = Clock::now();
  for (const MotionPair& m : motions) colliding += pair.overlapInterval(m.a, m.b).has_value();
  const double t = secondsSince(start);
  int unsafe = 0;
  const auto start2 = Clock::now();
  for (const MotionPair& m : motions)
    unsafe += unsafeStartTimes(pair, m.a.from, m.a.to, m.a.t1 - m.a.t0, m.b).has_value();
  const double t2 = secondsSince(start2);
  std::printf("%-18s %12.0f %10.1f%% %14.0f %10.1f%%\n", name, motions.size() / t,
              100.0 * colliding / motions.size(), motions.size() / t2,
              100.0 * unsafe / motions.size());
}

// A random geometric roadmap with exactly `edges` undirected edges: 25,000 vertices per
// 100,000 edges in a square, joined at random among the pairs closer than `reach`.
Graph randomRoadmap(int edges, unsigned seed) {
  std::mt19937 gen(seed);
  const int n = std::max(10, edges / 4);
  const double side = 500.0 * std::sqrt(n / 25000.0);
  std::uniform_real_distribution<double> u(0, side);
  Graph g(2);
  for (int i = 0; i < n; ++i) g.addVertex(Point{u(gen), u(gen), 0});
  for (double reach = 5.0;; reach *= 1.05) {
    const int cells = std::max(1, int(side / reach));
    std::vector<std::vector<int>> grid(cells * cells);
    const auto cellOf = [&](double x) { return std::min(cells - 1, int(x / side * cells)); };
    for (int i = 0; i < n; ++i) grid[cellOf(g.position(i).y) * cells + cellOf(g.position(i).x)].push_back(i);
    std::vector<std::pair<int, int>> candidates;
    for (int i = 0; i < n; ++i) {
      const int cx = cellOf(g.position(i).x), cy = cellOf(g.position(i).y);
      for (int y = std::max(0, cy - 1); y <= std::min(cells - 1, cy + 1); ++y)
        for (int x = std::max(0, cx - 1); x <= std::min(cells - 1, cx + 1); ++x)
          for (int j : grid[y * cells + x])
            if (j > i && g.distance(i, j) < reach) candidates.emplace_back(i, j);
    }
    if (static_cast<int>(candidates.size()) < edges) continue;
    std::shuffle(candidates.begin(), candidates.end(), gen);
    for (int k = 0; k < edges; ++k) {
      g.addEdge(candidates[k].first, candidates[k].second);
      g.addEdge(candidates[k].second, candidates[k].first);
    }
    return g;
  }
}

void benchTable(const char* name, const Graph& g, const std::vector<Shape>& shapes,
                const std::string& cacheDir) {
  ConflictTableOptions options;
  options.cacheDir = cacheDir;
  const auto start = Clock::now();
  const auto built = ConflictTable::loadOrBuild(g, shapes, options);
  const double buildTime = secondsSince(start);
  const auto start2 = Clock::now();
  const auto loaded = ConflictTable::loadOrBuild(g, shapes, options);
  const double loadTime = secondsSince(start2);
  if (!built || !loaded || built->loadedFromCache() || !loaded->loadedFromCache()) {
    std::printf("%-28s failed (cache not written?)\n", name);
    return;
  }
  std::printf("%-28s %9.2f s %12.3f s %12lld\n", name, buildTime, loadTime,
              static_cast<long long>(built->numPairs()));
}

}  // namespace

int main(int argc, char** argv) {
  const int edges = argc > 1 ? std::atoi(argv[1]) : 100000;
  const std::vector<MotionPair> motions = randomMotions(200000, 1, 2);
  const std::vector<MotionPair> motions3 = randomMotions(200000, 3, 3);
  std::printf("Timed pair queries (200,000 random moves/waits, shapes precomputed as ShapePair)\n");
  std::printf("%-18s %12s %11s %14s %11s\n", "pair", "overlap/s", "colliding", "unsafe/s", "unsafe");
  benchPairs("disc/disc", Shape::disc(0.5), Shape::disc(0.4), motions);
  benchPairs("box/box", Shape::rectangle(0.8, 0.5, 0.3), Shape::rectangle(1.0, 0.6, -1.1), motions);
  benchPairs("polygon/polygon",
             Shape::polygon({{0.5, 0, 0}, {0.25, 0.43, 0}, {-0.25, 0.43, 0}, {-0.5, 0, 0},
                             {-0.25, -0.43, 0}, {0.25, -0.43, 0}}),
             Shape::polygon({{-0.4, -0.3, 0}, {0.6, -0.2, 0}, {0.1, 0.5, 0}}), motions);
  benchPairs("polygon/disc",
             Shape::polygon({{-0.4, -0.3, 0}, {0.6, -0.2, 0}, {0.1, 0.5, 0}}), Shape::disc(0.4), motions);
  benchPairs("sphere/sphere 3D", Shape::sphere(0.6), Shape::sphere(0.5), motions3);
  benchPairs("sphere/box 3D", Shape::sphere(0.6), Shape::box(1.0, 0.8, 0.6, 0.4), motions3);
  benchPairs("box/box 3D", Shape::box(1.2, 0.8, 0.6, 0.4), Shape::box(1.0, 0.8, 0.6), motions3);
  benchPairs("capsule/box 3D", Shape::capsule(0.3, 0.8), Shape::box(1.0, 0.8, 0.6, 0.4), motions3);

  const auto start = Clock::now();
  const Graph g = randomRoadmap(edges, 2);
  std::printf("\nRoadmap: %d vertices, %d undirected edges (generated in %.2f s)\n", g.numVertices(),
              g.numEdges() / 2, secondsSince(start));
  const std::string cacheDir = (std::filesystem::temp_directory_path() /
                                ("mapf_geometry_bench_" + std::to_string(::getpid())))
                                   .string();
  std::filesystem::remove_all(cacheDir);
  std::printf("%-28s %11s %14s %12s\n", "conflict table", "build", "load (cache)", "pairs");
  benchTable("disc 0.4", g, {Shape::disc(0.4)}, cacheDir);
  benchTable("box 0.8x0.5@0.3", g, {Shape::rectangle(0.8, 0.5, 0.3)}, cacheDir);
  benchTable("disc 0.4 + box 0.8x0.5@0.3", g, {Shape::disc(0.4), Shape::rectangle(0.8, 0.5, 0.3)},
             cacheDir);
  std::filesystem::remove_all(cacheDir);
  return 0;
}
