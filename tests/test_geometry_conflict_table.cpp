#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>

#include <mapf/geometry/conflict_kinds.hpp>
#include <mapf/geometry/conflict_table.hpp>

using namespace mapf;
using namespace mapf::geometry;

namespace {

// A random roadmap: points in a square, each joined to the others within `reach`.
Graph randomRoadmap(int n, double side, double reach, unsigned seed, int dim = 2) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0, side);
  Graph g(dim);
  for (int i = 0; i < n; ++i) {
    const double x = u(gen), y = u(gen);
    g.addVertex(Point{x, y, dim == 3 ? u(gen) : 0});
  }
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (g.distance(i, j) < reach) {
        g.addEdge(i, j);
        g.addEdge(j, i);
      }
  return g;
}

std::string scratchDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("mapf_geometry_tests_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  return dir.string();
}

}  // namespace

void expectBruteForce(const Graph& g, const std::vector<Shape>& shapes) {
  const auto table = ConflictTable::build(g, shapes);
  ASSERT_TRUE(table);
  ASSERT_EQ(table->numVertices(), g.numVertices());
  ASSERT_GT(table->numEdges(), g.numVertices());
  std::vector<ShapePair> pairs;
  for (const Shape& a : shapes)
    for (const Shape& b : shapes) pairs.emplace_back(a, b);
  std::int64_t expectedPairs = 0;
  for (ElementId x = 0; x < table->numElements(); ++x)
    for (ElementId y = x; y < table->numElements(); ++y) {
      const auto ex = table->endpoints(x), ey = table->endpoints(y);
      bool expected = false;
      for (const ShapePair& p : pairs)
        expected = expected || sweptVolumesIntersect(p, g.position(ex[0]), g.position(ex[1]),
                                                     g.position(ey[0]), g.position(ey[1]));
      expectedPairs += expected;
      ASSERT_EQ(table->canConflict(x, y), expected) << x << " " << y;
      ASSERT_EQ(table->canConflict(y, x), expected) << y << " " << x;
    }
  EXPECT_EQ(table->numPairs(), expectedPairs);
  EXPECT_LT(expectedPairs, std::int64_t(table->numElements()) * table->numElements() / 4);
}

TEST(GeometryConflictTable, MatchesBruteForceOverAllPairs) {
  expectBruteForce(randomRoadmap(40, 10, 2.5, 3),
                   {Shape::disc(0.3), Shape::rectangle(0.6, 0.3, 0.4)});
}

TEST(GeometryConflictTable, MatchesBruteForceIn3D) {
  expectBruteForce(randomRoadmap(40, 6, 2.2, 4, 3),
                   {Shape::sphere(0.3), Shape::box(0.5, 0.4, 0.3, 0.2), Shape::capsule(0.15, 0.5)});
}

TEST(GeometryConflictTable, ElementsAndObviousConflicts) {
  Graph g(2);
  for (int i = 0; i < 4; ++i) g.addVertex(Point{double(i) * 3, 0, 0});
  g.addEdge(0, 1);
  g.addEdge(1, 0);
  g.addEdge(2, 3);  // one direction only: still one undirected element
  const auto table = ConflictTable::build(g, {Shape::disc(0.5)});
  ASSERT_TRUE(table);
  EXPECT_EQ(table->numEdges(), 2);
  const ElementId e01 = *table->edgeElement(0, 1), e23 = *table->edgeElement(3, 2);
  EXPECT_EQ(table->edgeElement(1, 0), e01);
  EXPECT_FALSE(table->edgeElement(1, 2));
  EXPECT_TRUE(table->canConflict(0, 0));  // two agents at one vertex
  EXPECT_TRUE(table->canConflict(e01, e01));
  EXPECT_TRUE(table->canConflict(e01, 1));  // an edge and its end
  EXPECT_FALSE(table->canConflict(0, 1));   // 3 apart, radius 0.5
  EXPECT_FALSE(table->canConflict(e01, 2));  // x in [0, 3] against x = 6: gap 3
  EXPECT_FALSE(table->canConflict(e01, e23));
  EXPECT_EQ(table->conflicting(0), (std::vector<ElementId>{0, e01}));
  // Wider agents: the vertices 3 apart block each other.
  const auto wide = ConflictTable::build(g, {Shape::disc(1.6)});
  EXPECT_TRUE(wide->canConflict(0, 1));
  EXPECT_TRUE(wide->canConflict(e01, e23));  // ends 3 apart: 3 < 3.2
  EXPECT_THROW(ConflictTable::build(g, {Shape::sphere(1)}), std::invalid_argument);
  EXPECT_THROW(ConflictTable::build(g, {}), std::invalid_argument);
  EXPECT_FALSE(ConflictTable::build(g, {Shape::disc(0.5)}, Deadline::in(1e-12)));
}

TEST(GeometryConflictTable, CachedOnDiskAndReused) {
  const Graph g = randomRoadmap(60, 12, 2.5, 9);
  const std::vector<Shape> shapes = {Shape::disc(0.4)};
  ConflictTableOptions options;
  options.cacheDir = scratchDir("cache");
  const auto first = ConflictTable::loadOrBuild(g, shapes, options);
  ASSERT_TRUE(first);
  EXPECT_FALSE(first->loadedFromCache());
  ASSERT_FALSE(first->cacheFile().empty());
  EXPECT_TRUE(std::filesystem::exists(first->cacheFile()));
  EXPECT_EQ(first->cacheFile().rfind(options.cacheDir, 0), 0u);

  const auto second = ConflictTable::loadOrBuild(g, shapes, options);
  ASSERT_TRUE(second);
  EXPECT_TRUE(second->loadedFromCache());
  EXPECT_EQ(second->numPairs(), first->numPairs());
  for (ElementId e = 0; e < first->numElements(); ++e)
    ASSERT_EQ(second->conflicting(e), first->conflicting(e));

  // Another shape set or another graph has another key (and file).
  EXPECT_NE(conflictTableKey(g, {Shape::disc(0.41)}), conflictTableKey(g, shapes));
  EXPECT_EQ(conflictTableKey(g, {Shape::disc(0.4), Shape::disc(0.4)}), conflictTableKey(g, shapes));
  Graph moved = g;
  moved.addVertex(Point{100, 100, 0});
  EXPECT_NE(conflictTableKey(moved, shapes), conflictTableKey(g, shapes));

  // A damaged file is rebuilt, not trusted.
  std::filesystem::resize_file(first->cacheFile(), 40);
  const auto third = ConflictTable::loadOrBuild(g, shapes, options);
  ASSERT_TRUE(third);
  EXPECT_FALSE(third->loadedFromCache());
  EXPECT_EQ(third->numPairs(), first->numPairs());
  // A damaged count of partners (found reviewing the readers for tests/fuzz) made the
  // reader allocate terabytes; the file is rebuilt instead.
  {
    std::fstream f(first->cacheFile(), std::ios::in | std::ios::out | std::ios::binary);
    const std::int64_t huge = std::int64_t(1) << 60;
    f.seekp(8 + 8 + 2 * 8);  // magic, key, numVertices, numEdges, then numPartners
    f.write(reinterpret_cast<const char*>(&huge), sizeof huge);
  }
  const auto fourth = ConflictTable::loadOrBuild(g, shapes, options);
  ASSERT_TRUE(fourth);
  EXPECT_FALSE(fourth->loadedFromCache());
  EXPECT_EQ(fourth->numPairs(), first->numPairs());
  // Caching off: always built.
  options.useCache = false;
  EXPECT_FALSE(ConflictTable::loadOrBuild(g, shapes, options)->loadedFromCache());
  std::filesystem::remove_all(options.cacheDir);
}
