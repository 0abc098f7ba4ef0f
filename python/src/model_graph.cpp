// mapf.Graph (the paper's G = (V, E): vertices with coordinates, directed weighted edges) and
// mapf.Grid (a grid map and its 2^k-neighbour graph).
#include <cmath>
#include <stdexcept>

#include <mapf/model/grid.hpp>

#include "bindings.hpp"

namespace mapf::python {

using namespace pybind11::literals;

std::shared_ptr<Graph> makeGraph(const py::object& points, const py::object& edges,
                                 const py::object& weights, bool directed) {
  const py::array_t<double> p = floatMatrix(points, {2, 3}, "points");
  const int dim = static_cast<int>(p.shape(1));
  auto graph = std::make_shared<Graph>(dim);
  const auto pv = p.unchecked<2>();
  for (py::ssize_t i = 0; i < p.shape(0); ++i)
    graph->addVertex(Point{pv(i, 0), pv(i, 1), dim == 3 ? pv(i, 2) : 0.0});

  const py::array_t<double> e = floatMatrix(edges, {2}, "edges");
  const std::vector<long long> ids = integers(e, "edges");
  std::vector<double> w;
  if (!weights.is_none()) {
    w = numbers(weights, "weights");
    if (w.size() * 2 != ids.size())
      throw std::invalid_argument("weights must have one number per edge (" +
                                  std::to_string(ids.size() / 2) + "), not " +
                                  std::to_string(w.size()));
  }
  for (size_t k = 0; k * 2 < ids.size(); ++k) {
    const long long u = ids[2 * k], v = ids[2 * k + 1];
    const std::string what =
        "edge " + std::to_string(k) + " (" + std::to_string(u) + ", " + std::to_string(v) + ")";
    if (u < 0 || v < 0 || u >= graph->numVertices() || v >= graph->numVertices())
      throw std::invalid_argument(what + ": vertex ids must be in 0.." +
                                  std::to_string(graph->numVertices() - 1));
    if (u == v) throw std::invalid_argument(what + " is a self-loop (waiting is always possible)");
    const double weight = w.empty() ? graph->distance(int(u), int(v)) : w[k];
    if (!w.empty())
      if (const std::string why = edgeWeightRefusal(*graph, int(u), int(v), weight); !why.empty())
        throw std::invalid_argument(what + ": " + why);
    graph->addEdge(int(u), int(v), weight);
    if (!directed) graph->addEdge(int(v), int(u), weight);
  }
  return graph;
}

py::array_t<double> vertexPositions(const Graph& g) {
  py::array_t<double> out(
      std::vector<py::ssize_t>{py::ssize_t(g.numVertices()), py::ssize_t(g.dimension())});
  auto o = out.mutable_unchecked<2>();
  for (VertexId v = 0; v < g.numVertices(); ++v) {
    const Point& p = g.position(v);
    o(v, 0) = p.x;
    o(v, 1) = p.y;
    if (g.dimension() == 3) o(v, 2) = p.z;
  }
  return out;
}

namespace {

py::array_t<long long> edgeArray(const Graph& g) {
  py::array_t<long long> out(std::vector<py::ssize_t>{py::ssize_t(g.numEdges()), py::ssize_t(2)});
  auto o = out.mutable_unchecked<2>();
  py::ssize_t k = 0;
  for (VertexId v = 0; v < g.numVertices(); ++v)
    for (const Edge& e : g.neighbors(v)) {
      o(k, 0) = v;
      o(k, 1) = e.to;
      ++k;
    }
  return out;
}

py::array_t<double> weightArray(const Graph& g) {
  py::array_t<double> out(py::ssize_t(g.numEdges()));
  auto o = out.mutable_unchecked<1>();
  py::ssize_t k = 0;
  for (VertexId v = 0; v < g.numVertices(); ++v)
    for (const Edge& e : g.neighbors(v)) o(k++) = e.weight;
  return out;
}

void checkVertex(const Graph& g, VertexId v) { vertexTuple(g, v); }

// MovingAI rows ('.', 'G', 'S' passable, anything else blocked) or a 2D array, True = blocked.
GridMap gridMapFrom(const py::object& cells) {
  if (py::isinstance<py::str>(cells))
    throw std::invalid_argument(
        "grid must be a 2D bool array or a list of row strings (mapf.load_grid reads .map files)");
  if (py::isinstance<py::sequence>(cells) && !py::isinstance<py::array>(cells) &&
      py::len(cells) > 0 && py::isinstance<py::str>(cells[py::int_(0)])) {
    const auto rows = cells.cast<std::vector<std::string>>();
    GridMap map(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()));
    for (size_t y = 0; y < rows.size(); ++y) {
      if (rows[y].size() != rows[0].size())
        throw std::invalid_argument("grid row " + std::to_string(y) + " has " +
                                    std::to_string(rows[y].size()) + " cells, row 0 has " +
                                    std::to_string(rows[0].size()));
      for (size_t x = 0; x < rows[y].size(); ++x) {
        const char c = rows[y][x];
        map.setBlocked(int(x), int(y), !(c == '.' || c == 'G' || c == 'S'));
      }
    }
    if (map.width() == 0) throw std::invalid_argument("grid rows must not be empty");
    return map;
  }
  using BoolArray = py::array_t<bool, py::array::c_style | py::array::forcecast>;
  const BoolArray a = BoolArray::ensure(cells);
  if (!a || a.ndim() != 2 || a.shape(0) == 0 || a.shape(1) == 0)
    throw std::invalid_argument(
        "grid must be a non-empty 2D bool array (True = blocked, indexed [y, x]) "
        "or a list of row strings");
  GridMap map(static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0)));
  const auto b = a.unchecked<2>();
  for (py::ssize_t y = 0; y < a.shape(0); ++y)
    for (py::ssize_t x = 0; x < a.shape(1); ++x) map.setBlocked(int(x), int(y), b(y, x));
  return map;
}

py::array_t<bool> blockedArray(const Grid& grid) {
  const GridMap& map = grid.map();
  py::array_t<bool> out(
      std::vector<py::ssize_t>{py::ssize_t(map.height()), py::ssize_t(map.width())});
  auto o = out.mutable_unchecked<2>();
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x) o(y, x) = map.blocked(x, y);
  return out;
}

}  // namespace

std::shared_ptr<Grid> makeGrid(const py::object& cells, int neighborhood) {
  if (!validNeighborhood(neighborhood))
    throw std::invalid_argument("neighborhood must be 4, 8, 16 or 32");
  return std::make_shared<Grid>(gridMapFrom(cells), neighborhood);
}

namespace {

std::shared_ptr<Graph> gridGraph(const std::shared_ptr<Grid>& grid) {
  // Aliasing: the graph keeps its grid alive.
  return std::shared_ptr<Graph>(grid, const_cast<Graph*>(&grid->graph()));
}

}  // namespace

void bindGraph(py::module_& m) {
  py::class_<Graph, std::shared_ptr<Graph>>(m, "Graph", R"doc(
The graph G = (V, E) of a MAPF problem: vertices with coordinates in 2D or 3D and directed,
weighted edges (an undirected edge is stored once each way). Vertex ids are 0..V-1.

Grids and roadmaps are both graphs: on a grid, vertex v is a passable cell whose centre
(x, y) is its position. Graphs are immutable once built.
)doc")
      .def(py::init(&makeGraph), "points"_a, "edges"_a, "weights"_a = py::none(),
           "directed"_a = false, R"doc(
A roadmap from arrays.

points: (V, 2) or (V, 3) floats, the vertices' coordinates (vertex i is row i).
edges: (E, 2) vertex ids; each edge (u, v) is added both ways unless directed=True.
weights: E numbers, or None for the Euclidean lengths of the edges. A weight is its edge's
length (a move takes length / speed in continuous time): > 0 and at least the Euclidean
distance between the two vertices.
Raises ValueError for ids out of range, self-loops, bad weights or bad shapes.
)doc")
      .def_property_readonly("num_vertices", &Graph::numVertices, "Number of vertices V.")
      .def_property_readonly("num_edges", &Graph::numEdges,
                             "Number of directed edges (an undirected edge counts twice).")
      .def_property_readonly("dimension", &Graph::dimension, "2 or 3.")
      .def_property_readonly("positions", &vertexPositions,
                             "The vertices' coordinates as a (V, dimension) float array.")
      .def_property_readonly("edges", &edgeArray,
                             "The directed edges as an (E, 2) int array of (from, to).")
      .def_property_readonly("weights", &weightArray,
                             "The edges' weights, an (E,) float array in the order of `edges`.")
      .def("position", &vertexTuple, "v"_a, "The coordinates of vertex v: (x, y) or (x, y, z).")
      .def(
          "neighbors",
          [](const Graph& g, VertexId v) {
            checkVertex(g, v);
            std::vector<std::pair<VertexId, double>> out;
            for (const Edge& e : g.neighbors(v)) out.emplace_back(e.to, e.weight);
            return out;
          },
          "v"_a, "The edges leaving v as a list of (to, weight).")
      .def(
          "has_edge",
          [](const Graph& g, VertexId u, VertexId v) {
            checkVertex(g, u);
            checkVertex(g, v);
            return g.hasEdge(u, v);
          },
          "u"_a, "v"_a, "Whether the directed edge u -> v exists.")
      .def(
          "edge_weight",
          [](const Graph& g, VertexId u, VertexId v) {
            checkVertex(g, u);
            checkVertex(g, v);
            return g.edgeWeight(u, v);
          },
          "u"_a, "v"_a, "The weight of edge u -> v, or None when there is no such edge.")
      .def(
          "distance",
          [](const Graph& g, VertexId u, VertexId v) {
            checkVertex(g, u);
            checkVertex(g, v);
            return g.distance(u, v);
          },
          "u"_a, "v"_a, "The Euclidean distance between the coordinates of u and v.")
      .def("__repr__", [](const Graph& g) {
        return "<mapf.Graph " + std::to_string(g.dimension()) + "D, " +
               std::to_string(g.numVertices()) + " vertices, " + std::to_string(g.numEdges()) +
               " directed edges>";
      });

  py::class_<Grid, std::shared_ptr<Grid>>(m, "Grid", R"doc(
A grid map and its 2^k-neighbour graph (4, 8, 16 or 32 neighbours).

Cell (x, y) is column x, row y, as in MovingAI files; its centre is the point (x, y). One
vertex per passable cell. A move is allowed only when the segment between the two cell
centres meets no blocked cell (no corner cutting).
)doc")
      .def(py::init(&makeGrid), "cells"_a, "neighborhood"_a = 4, R"doc(
A grid from a 2D bool array indexed [y, x] (True = blocked) or a list of MovingAI rows
('.', 'G', 'S' passable, any other character blocked), e.g. ["....", ".@@.", "...."].
)doc")
      .def_property_readonly(
          "width", [](const Grid& g) { return g.map().width(); }, "Columns.")
      .def_property_readonly(
          "height", [](const Grid& g) { return g.map().height(); }, "Rows.")
      .def_property_readonly("neighborhood", &Grid::neighborhood, "4, 8, 16 or 32.")
      .def_property_readonly(
          "name", [](const Grid& g) { return g.map().name(); },
          "The map's file name (empty when built in Python).")
      .def_property_readonly(
          "blocked", &blockedArray,
          "The cells as a (height, width) bool array indexed [y, x], True = blocked.")
      .def_property_readonly(
          "num_passable", [](const Grid& g) { return g.map().numPassable(); },
          "Number of passable cells (= vertices).")
      .def_property_readonly("graph", &gridGraph, "The grid's Graph.")
      .def(
          "vertex_at",
          [](const Grid& g, int x, int y) -> std::optional<VertexId> {
            const VertexId v = g.vertexAt(x, y);
            if (v == kNoVertex) return std::nullopt;
            return v;
          },
          "x"_a, "y"_a, "The vertex of cell (x, y), or None when it is blocked or outside.")
      .def(
          "cell",
          [](const Grid& g, VertexId v) {
            checkVertex(g.graph(), v);
            const Cell c = g.cellOf(v);
            return py::make_tuple(c.x, c.y);
          },
          "v"_a, "The cell (x, y) of vertex v.")
      .def("__repr__", [](const Grid& g) {
        return "<mapf.Grid " + std::to_string(g.map().width()) + "x" +
               std::to_string(g.map().height()) + ", " + std::to_string(g.neighborhood()) +
               "-neighbour" + (g.map().name().empty() ? "" : ", " + g.map().name()) + ">";
      });
}

}  // namespace mapf::python
