#include <mapf/io/graphml.hpp>

#include <tinyxml2.h>

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <vector>

#include <mapf/io/input_file.hpp>
#include <mapf/io/json.hpp>
#include <mapf/io/output_file.hpp>
#include <mapf/io/text_util.hpp>
#include <mapf/util/input_error.hpp>

namespace mapf {

namespace {

using tinyxml2::XMLElement;

const char* textOf(const XMLElement* e) {
  const char* t = e->GetText();
  return t ? t : "";
}

/// The key ids (the <key id=...> of the document) that carry what the reader needs.
struct KeyIds {
  std::string coords, x, y, z, weight;
  std::optional<double> weightDefault;
};

class GraphMlReader {
 public:
  GraphMlReader(const std::string& path, EdgeWeights weights) : path_(path), weights_(weights) {}

  Graph read() {
    tinyxml2::XMLDocument doc;
    const std::string content = readInputFile(path_);
    const tinyxml2::XMLError err = doc.Parse(content.data(), content.size());
    if (err != tinyxml2::XML_SUCCESS)
      throw InputError(path_, doc.ErrorLineNum(), std::string("malformed XML: ") + doc.ErrorName());
    const XMLElement* root = doc.RootElement();
    if (!root || std::string(root->Name()) != "graphml")
      throw InputError(path_, root ? root->GetLineNum() : 0,
                       "not a GraphML file (the root element is not <graphml>)");
    readKeys(root);
    const XMLElement* graphEl = root->FirstChildElement("graph");
    if (!graphEl) throw InputError(path_, root->GetLineNum(), "<graphml> has no <graph>");
    const char* edgeDefault = graphEl->Attribute("edgedefault");
    const bool undirected = edgeDefault && std::string(edgeDefault) == "undirected";

    Graph graph;
    readNodes(graphEl, graph);
    readEdges(graphEl, graph, undirected);
    return graph;
  }

 private:
  [[noreturn]] void fail(const XMLElement* at, const std::string& msg) const {
    throw InputError(path_, at->GetLineNum(), msg);
  }

  void readKeys(const XMLElement* root) {
    for (const XMLElement* k = root->FirstChildElement("key"); k; k = k->NextSiblingElement("key")) {
      const char* id = k->Attribute("id");
      const char* name = k->Attribute("attr.name");
      if (!id || !name) continue;
      const std::string forWhat = k->Attribute("for") ? k->Attribute("for") : "all";
      const std::string n = name;
      const bool forNodes = forWhat == "node" || forWhat == "all";
      const bool forEdges = forWhat == "edge" || forWhat == "all";
      if (forNodes && n == "coords") keys_.coords = id;
      if (forNodes && n == "x") keys_.x = id;
      if (forNodes && n == "y") keys_.y = id;
      if (forNodes && n == "z") keys_.z = id;
      if (forEdges && n == "weight") {
        keys_.weight = id;
        if (const XMLElement* d = k->FirstChildElement("default")) {
          keys_.weightDefault = parseFiniteNumber(textOf(d));
          if (!keys_.weightDefault) fail(d, "the default weight '" + trimBlanks(textOf(d)) + "' is not a number");
        }
      }
    }
  }

  static const XMLElement* dataWithKey(const XMLElement* owner, const std::string& key) {
    if (key.empty()) return nullptr;
    for (const XMLElement* d = owner->FirstChildElement("data"); d; d = d->NextSiblingElement("data")) {
      const char* k = d->Attribute("key");
      if (k && key == k) return d;
    }
    return nullptr;
  }

  /// Coordinates of one node as 2 or 3 numbers.
  std::vector<double> coordinates(const XMLElement* node, const std::string& id) const {
    if (keys_.coords.empty() && !keys_.x.empty()) {  // separate x, y[, z] keys
      std::vector<double> c;
      for (const std::string* key : {&keys_.x, &keys_.y, &keys_.z}) {
        const XMLElement* d = dataWithKey(node, *key);
        if (!d) {
          if (key == &keys_.z) break;
          fail(node, "node '" + id + "' has no coordinate data");
        }
        const auto v = parseFiniteNumber(textOf(d));
        if (!v) fail(d, "node '" + id + "': coordinate '" + trimBlanks(textOf(d)) + "' is not a number");
        c.push_back(*v);
      }
      return c;
    }
    const XMLElement* d = keys_.coords.empty() ? node->FirstChildElement("data")
                                               : dataWithKey(node, keys_.coords);
    if (!d) fail(node, "node '" + id + "' has no coordinates (expected <data> \"x,y\" or \"x,y,z\")");
    const std::string text = textOf(d);
    std::vector<double> c;
    size_t from = 0;
    while (true) {
      const size_t comma = text.find(',', from);
      const std::string part = text.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
      const auto v = parseFiniteNumber(part);
      if (!v) fail(d, "node '" + id + "': bad coordinates '" + trimBlanks(text) + "' (expected \"x,y\" or \"x,y,z\")");
      c.push_back(*v);
      if (comma == std::string::npos) break;
      from = comma + 1;
    }
    if (c.size() != 2 && c.size() != 3)
      fail(d, "node '" + id + "': " + std::to_string(c.size()) +
                  " coordinates in '" + trimBlanks(text) + "' (expected 2 or 3)");
    return c;
  }

  void readNodes(const XMLElement* graphEl, Graph& graph) {
    int dimension = 0;
    for (const XMLElement* n = graphEl->FirstChildElement("node"); n; n = n->NextSiblingElement("node")) {
      const char* idAttr = n->Attribute("id");
      if (!idAttr) fail(n, "<node> without an id");
      const std::string id = idAttr;
      if (ids_.count(id)) fail(n, "duplicate node id '" + id + "'");
      const std::vector<double> c = coordinates(n, id);
      if (dimension == 0) dimension = static_cast<int>(c.size());
      if (static_cast<int>(c.size()) != dimension)
        fail(n, "node '" + id + "' has " + std::to_string(c.size()) + " coordinates, earlier nodes " +
                    std::to_string(dimension));
      ids_[id] = graph.addVertex(Point{c[0], c[1], c.size() == 3 ? c[2] : 0.0});
    }
    graph.setDimension(dimension == 3 ? 3 : 2);
  }

  VertexId endpoint(const XMLElement* e, const char* attr) const {
    const char* ref = e->Attribute(attr);
    if (!ref) fail(e, std::string("<edge> without a ") + attr);
    const auto it = ids_.find(ref);
    if (it == ids_.end()) fail(e, std::string("edge ") + attr + " '" + ref + "' is not a node of the graph");
    return it->second;
  }

  void readEdges(const XMLElement* graphEl, Graph& graph, bool undirectedByDefault) {
    for (const XMLElement* e = graphEl->FirstChildElement("edge"); e; e = e->NextSiblingElement("edge")) {
      const VertexId from = endpoint(e, "source");
      const VertexId to = endpoint(e, "target");
      bool undirected = undirectedByDefault;
      if (const char* d = e->Attribute("directed")) undirected = std::string(d) == "false";
      std::optional<double> weight = keys_.weightDefault;
      if (const XMLElement* d = dataWithKey(e, keys_.weight)) {
        weight = parseFiniteNumber(textOf(d));
        if (!weight) fail(d, "edge weight '" + trimBlanks(textOf(d)) + "' is not a number");
      }
      if (weight && *weight < 0) fail(e, "edge weight " + json::formatNumber(*weight) + " is negative");
      if (from == to) continue;  // a self-loop adds nothing: waiting is always allowed
      if (weight && weights_ == EdgeWeights::FromFile) checkLength(e, graph, from, to, *weight);
      const double w = weight && weights_ == EdgeWeights::FromFile ? *weight : graph.distance(from, to);
      graph.addEdge(from, to, w);
      if (undirected) graph.addEdge(to, from, w);
    }
  }

  // A weight taken from the file is the edge's length (model/graph.hpp: edgeWeightRefusal).
  void checkLength(const XMLElement* e, const Graph& graph, VertexId from, VertexId to,
                   double weight) const {
    const std::string why = edgeWeightRefusal(graph, from, to, weight);
    if (!why.empty())
      fail(e, "edge " + std::string(e->Attribute("source")) + " -> " + e->Attribute("target") +
                  ": " + why + "; leave the weight out for the Euclidean length, or read the "
                               "file with Euclidean lengths (\"edge_weights\": \"length\")");
  }

  const std::string& path_;
  EdgeWeights weights_;
  KeyIds keys_;
  std::unordered_map<std::string, VertexId> ids_;
};

}  // namespace

Graph readGraphMl(const std::string& path) { return readGraphMl(path, EdgeWeights::FromFile); }

Graph readGraphMl(const std::string& path, EdgeWeights weights) {
  return GraphMlReader(path, weights).read();
}

void writeGraphMl(const std::string& path, const Graph& graph) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\" "
         "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:schemaLocation=\"http://graphml.graphdrawing.org/xmlns "
         "http://graphml.graphdrawing.org/xmlns/1.0/graphml.xsd\">\n"
         "  <key id=\"key0\" for=\"node\" attr.name=\"coords\" attr.type=\"string\" />\n"
         "  <key id=\"key1\" for=\"edge\" attr.name=\"weight\" attr.type=\"double\" />\n"
         "  <graph id=\"G\" edgedefault=\"directed\" parse.nodeids=\"free\" "
         "parse.edgeids=\"canonical\" parse.order=\"nodesfirst\">\n";
  for (VertexId v = 0; v < graph.numVertices(); ++v) {
    const Point& p = graph.position(v);
    // No spaces in "x,y": Continuous-CBS reads the coordinates as one whitespace-free word.
    out << "    <node id=\"n" << v << "\">\n      <data key=\"key0\">" << json::formatNumber(p.x)
        << ',' << json::formatNumber(p.y);
    if (graph.dimension() == 3) out << ',' << json::formatNumber(p.z);
    out << "</data>\n    </node>\n";
  }
  int edgeId = 0;
  for (VertexId v = 0; v < graph.numVertices(); ++v)
    for (const Edge& e : graph.neighbors(v))
      out << "    <edge id=\"e" << edgeId++ << "\" source=\"n" << v << "\" target=\"n" << e.to
          << "\">\n      <data key=\"key1\">" << json::formatNumber(e.weight)
          << "</data>\n    </edge>\n";
  out << "  </graph>\n</graphml>\n";
  writeOutputFile(path, out.str());
}

}  // namespace mapf
