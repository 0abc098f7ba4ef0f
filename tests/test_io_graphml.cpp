#include <gtest/gtest.h>

#include <cmath>

#include <mapf/io/graphml.hpp>
#include "io_test_util.hpp"

using namespace mapf;
using mapf::testing::expectInputError;
using mapf::testing::fixture;
using mapf::testing::benchmarkData;
using mapf::testing::writeScratch;

namespace {

/// A GraphML document with the given body inside <graph>, keys declared as boost writes them.
std::string graphMl(const std::string& body, const std::string& edgeDefault = "directed") {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"                                   // 1
         "<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\">\n"                    // 2
         "  <key id=\"key0\" for=\"node\" attr.name=\"coords\" attr.type=\"string\" />\n"  // 3
         "  <key id=\"key1\" for=\"edge\" attr.name=\"weight\" attr.type=\"double\" />\n"  // 4
         "  <graph id=\"G\" edgedefault=\"" + edgeDefault + "\">\n" +                      // 5
         body + "  </graph>\n</graphml>\n";
}
std::string node(const std::string& id, const std::string& coords) {
  return "    <node id=\"" + id + "\"><data key=\"key0\">" + coords + "</data></node>\n";
}

/// Every directed edge of `a` is in `b` with the same weight, and the counts agree.
void expectSameGraph(const Graph& a, const Graph& b) {
  ASSERT_EQ(a.numVertices(), b.numVertices());
  ASSERT_EQ(a.numEdges(), b.numEdges());
  EXPECT_EQ(a.dimension(), b.dimension());
  for (VertexId v = 0; v < a.numVertices(); ++v) {
    EXPECT_EQ(a.position(v).x, b.position(v).x);
    EXPECT_EQ(a.position(v).y, b.position(v).y);
    EXPECT_EQ(a.position(v).z, b.position(v).z);
    for (const Edge& e : a.neighbors(v)) {
      const auto w = b.edgeWeight(v, e.to);
      ASSERT_TRUE(w.has_value()) << v << " -> " << e.to;
      EXPECT_EQ(*w, e.weight);
    }
  }
}

}  // namespace

// ompl_roadmap.graphml is laid out as OMPL's PlannerData::printGraphML writes it (boost's
// write_graphml of a bidirectional graph: edgedefault "directed", each edge listed both ways,
// "coords" and "weight" keys); undirected.graphml holds the same graph with each edge once
// under edgedefault "undirected" and one edge without a weight.
TEST(IoGraphMl, ReadsOmplLayoutAndUndirectedGraphs) {
  for (const std::string file : {"ompl_roadmap.graphml", "undirected.graphml"}) {
    SCOPED_TRACE(file);
    const Graph g = readGraphMl(fixture(file));
    ASSERT_EQ(g.numVertices(), 4);
    EXPECT_EQ(g.dimension(), 2);
    EXPECT_EQ(g.position(1).x, 3);
    EXPECT_EQ(g.position(2).y, 4);
    EXPECT_DOUBLE_EQ(g.position(3).x, 0.523599);
    EXPECT_DOUBLE_EQ(g.position(3).y, -0.015);
    EXPECT_EQ(g.numEdges(), 8);  // 4 edges, each both ways
    EXPECT_EQ(g.edgeWeight(0, 1), 3.0);
    EXPECT_EQ(g.edgeWeight(1, 0), 3.0);
    EXPECT_EQ(g.edgeWeight(2, 1), 4.5);  // the file's weight, not the length 4
    EXPECT_EQ(g.edgeWeight(0, 2), 5.0);  // undirected.graphml: no weight, Euclidean length
    EXPECT_EQ(g.edgeWeight(0, 3), 0.523814);
    EXPECT_FALSE(g.hasEdge(1, 3));

    const Graph e = readGraphMl(fixture(file), EdgeWeights::Euclidean);
    EXPECT_EQ(e.edgeWeight(2, 1), 4.0);
    EXPECT_EQ(e.edgeWeight(0, 1), 3.0);
  }
}

TEST(IoGraphMl, Reads3dDirected) {
  const Graph g = readGraphMl(fixture("roadmap3d.graphml"));
  ASSERT_EQ(g.numVertices(), 3);
  EXPECT_EQ(g.dimension(), 3);
  EXPECT_EQ(g.position(2).z, 5.5);
  EXPECT_EQ(g.numEdges(), 3);
  EXPECT_EQ(g.edgeWeight(0, 1), 3.0);  // sqrt(1 + 4 + 4)
  EXPECT_TRUE(g.hasEdge(1, 2));
  EXPECT_FALSE(g.hasEdge(2, 1));  // directed: only the listed direction
}

TEST(IoGraphMl, ReadsContinuousCbsRoadmaps) {
  const Graph ex = readGraphMl(benchmarkData("ccbs/Examples/roadmap.xml"), EdgeWeights::Euclidean);
  EXPECT_EQ(ex.numVertices(), 170);
  EXPECT_EQ(ex.position(0).x, 70);
  EXPECT_EQ(ex.position(0).y, 182);
  EXPECT_DOUBLE_EQ(ex.position(2).x, 182.563);
  EXPECT_EQ(ex.numEdges(), 698);  // e0..e697, each direction listed
  EXPECT_TRUE(ex.hasEdge(89, 155));
  EXPECT_TRUE(ex.hasEdge(155, 89));
  EXPECT_DOUBLE_EQ(*ex.edgeWeight(89, 155), ex.distance(89, 155));
  // The file's weights (1, OMPL's default) are shorter than the edges: a weight is a length.
  expectInputError([] { readGraphMl(benchmarkData("ccbs/Examples/roadmap.xml")); },
                   "roadmap.xml:", "is below the distance");

  const Graph sparse =
      readGraphMl(benchmarkData("ccbs/Instances/roadmaps/sparse/map.xml"), EdgeWeights::Euclidean);
  EXPECT_EQ(sparse.numVertices(), 170);
  // n85 and n120 sit at the same point, joined both ways by an edge of length 0.
  const Graph sparseLen =
      readGraphMl(benchmarkData("ccbs/Instances/roadmaps/sparse/map.xml"), EdgeWeights::Euclidean);
  EXPECT_EQ(sparseLen.edgeWeight(85, 120), 0.0);
  EXPECT_EQ(sparseLen.edgeWeight(120, 85), 0.0);
  const Graph dense =
      readGraphMl(benchmarkData("ccbs/Instances/roadmaps/dense/map.xml"), EdgeWeights::Euclidean);
  EXPECT_EQ(dense.numVertices(), 878);
  EXPECT_GT(dense.numEdges(), sparse.numEdges());
  // Every edge is listed both ways.
  for (const Graph* g : {&ex, &sparse, &dense})
    for (VertexId v = 0; v < g->numVertices(); ++v)
      for (const Edge& e : g->neighbors(v)) EXPECT_TRUE(g->hasEdge(e.to, v));
}

TEST(IoGraphMl, FirstDataChildWithoutKeys) {
  const std::string path = writeScratch(
      "nokeys.graphml",
      "<graphml>\n<graph edgedefault=\"undirected\">\n"
      "<node id=\"p\"><data key=\"whatever\">1.5,2</data><data key=\"other\">junk</data></node>\n"
      "<node id=\"q\"><data key=\"whatever\">4.5,6</data></node>\n"
      "<edge source=\"p\" target=\"q\"/>\n</graph>\n</graphml>\n");
  const Graph g = readGraphMl(path);
  ASSERT_EQ(g.numVertices(), 2);
  EXPECT_EQ(g.position(0).x, 1.5);
  EXPECT_EQ(g.edgeWeight(1, 0), 5.0);
}

TEST(IoGraphMl, SeparateXyKeysAndPerEdgeDirection) {
  const std::string path = writeScratch(
      "xy.graphml",
      "<graphml>\n"
      "<key id=\"dx\" for=\"node\" attr.name=\"x\" attr.type=\"double\"/>\n"
      "<key id=\"dy\" for=\"node\" attr.name=\"y\" attr.type=\"double\"/>\n"
      "<key id=\"w\" for=\"edge\" attr.name=\"weight\" attr.type=\"double\"><default>2</default></key>\n"
      "<graph edgedefault=\"directed\">\n"
      "<node id=\"a\"><data key=\"dx\">0</data><data key=\"dy\">0</data></node>\n"
      "<node id=\"b\"><data key=\"dy\">1</data><data key=\"dx\">0</data></node>\n"
      "<edge source=\"a\" target=\"b\" directed=\"false\"/>\n"
      "<edge source=\"a\" target=\"a\"/>\n"
      "</graph>\n</graphml>\n");
  const Graph g = readGraphMl(path);
  EXPECT_EQ(g.position(1).y, 1);
  EXPECT_EQ(g.numEdges(), 2);  // the self-loop is skipped
  EXPECT_EQ(g.edgeWeight(1, 0), 2.0);  // the key's default weight
}

TEST(IoGraphMl, MalformedFilesNameTheLine) {
  struct Case {
    std::string name, text, where, what;
  };
  const std::vector<Case> cases = {
      {"badxml.graphml", graphMl(node("n0", "0,0") + "    <node id=\"n1\">\n"), "badxml.graphml:", "malformed XML"},
      {"notgraphml.graphml", "<?xml version=\"1.0\"?>\n<root/>\n", "notgraphml.graphml:2:", "not a GraphML"},
      {"nograph.graphml", "<graphml>\n</graphml>\n", "nograph.graphml:1:", "no <graph>"},
      {"missingnode.graphml",
       graphMl(node("n0", "0,0") + node("n1", "1,0") + "    <edge source=\"n0\" target=\"n7\"/>\n"),
       "missingnode.graphml:8:", "target 'n7' is not a node"},
      {"badcoords.graphml", graphMl(node("n0", "0,0") + node("n1", "1,abc")), "badcoords.graphml:7:",
       "bad coordinates '1,abc'"},
      {"onecoord.graphml", graphMl(node("n0", "5")), "onecoord.graphml:6:", "1 coordinates"},
      {"fourcoords.graphml", graphMl(node("n0", "1,2,3,4")), "fourcoords.graphml:6:", "4 coordinates"},
      {"emptycoords.graphml", graphMl(node("n0", "")), "emptycoords.graphml:6:", "bad coordinates"},
      {"mixeddim.graphml", graphMl(node("n0", "0,0") + node("n1", "1,2,3")), "mixeddim.graphml:7:",
       "3 coordinates, earlier nodes 2"},
      {"nodata.graphml", graphMl("    <node id=\"n0\"/>\n"), "nodata.graphml:6:", "no coordinates"},
      {"noid.graphml", graphMl("    <node><data key=\"key0\">0,0</data></node>\n"), "noid.graphml:6:",
       "without an id"},
      {"dupid.graphml", graphMl(node("n0", "0,0") + node("n1", "1,0") + node("n0", "2,0")),
       "dupid.graphml:8:", "duplicate node id 'n0'"},
      {"badweight.graphml",
       graphMl(node("n0", "0,0") + node("n1", "1,0") +
               "    <edge source=\"n0\" target=\"n1\">\n      <data key=\"key1\">heavy</data>\n    </edge>\n"),
       "badweight.graphml:9:", "weight 'heavy' is not a number"},
      {"negweight.graphml",
       graphMl(node("n0", "0,0") + node("n1", "1,0") +
               "    <edge source=\"n0\" target=\"n1\"><data key=\"key1\">-1</data></edge>\n"),
       "negweight.graphml:8:", "is negative"},
      {"nosource.graphml", graphMl(node("n0", "0,0") + "    <edge target=\"n0\"/>\n"), "nosource.graphml:7:",
       "without a source"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = writeScratch(c.name, c.text);
    expectInputError([&] { readGraphMl(path); }, c.where, c.what);
  }
  expectInputError([] { readGraphMl("/nonexistent/r.graphml"); }, "/nonexistent/r.graphml:", "cannot open");
}

TEST(IoGraphMl, WriteReadRoundTrip) {
  Graph g(2);
  g.addVertex({0, 0});
  g.addVertex({1.0 / 3.0, 2.5});
  g.addVertex({-7, 1e-7});
  g.addEdge(0, 1);
  g.addEdge(1, 0);
  g.addEdge(1, 2, 8.1);  // longer than the straight line (7.75), as a weight may be
  g.addEdge(2, 0, 12);
  const std::string path = mapf::testing::scratchDir() + "/roundtrip.graphml";
  writeGraphMl(path, g);
  expectSameGraph(g, readGraphMl(path));

  Graph g3(3);
  g3.addVertex({0, 0, 0});
  g3.addVertex({1, 1, std::sqrt(2.0)});
  g3.addEdge(0, 1);
  g3.addEdge(1, 0);
  writeGraphMl(path, g3);
  expectSameGraph(g3, readGraphMl(path));

  // Continuous-CBS roadmaps survive a round trip with their lengths (including the
  // zero-length edge of the sparse roadmap).
  const Graph ccbs = readGraphMl(benchmarkData("ccbs/Examples/roadmap.xml"), EdgeWeights::Euclidean);
  writeGraphMl(path, ccbs);
  expectSameGraph(ccbs, readGraphMl(path));
  const Graph lengths =
      readGraphMl(benchmarkData("ccbs/Instances/roadmaps/sparse/map.xml"), EdgeWeights::Euclidean);
  writeGraphMl(path, lengths);
  expectSameGraph(lengths, readGraphMl(path));
}

TEST(IoGraphMl, WrittenFileHasContinuousCbsLayout) {
  Graph g(2);
  g.addVertex({0.5, 1});
  g.addVertex({2, 1});
  g.addEdge(0, 1);
  g.addEdge(1, 0);
  const std::string path = mapf::testing::scratchDir() + "/layout.graphml";
  writeGraphMl(path, g);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Continuous-CBS takes node ids as "n" + index, coordinates as the first data child
  // without spaces, and one <edge> per direction.
  EXPECT_NE(text.find("<node id=\"n0\">\n      <data key=\"key0\">0.5,1</data>"), std::string::npos) << text;
  EXPECT_NE(text.find("source=\"n0\" target=\"n1\""), std::string::npos);
  EXPECT_NE(text.find("source=\"n1\" target=\"n0\""), std::string::npos);
  EXPECT_LT(text.find("attr.name=\"coords\""), text.find("attr.name=\"weight\""));
}
