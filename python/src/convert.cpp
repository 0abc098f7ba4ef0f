// Conversions from Python's numbers, sequences and numpy arrays, shared by the bindings.
#include <cmath>
#include <stdexcept>

#include "bindings.hpp"

namespace mapf::python {

namespace {

using FloatArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

FloatArray asFloatArray(const py::handle& obj, const std::string& what) {
  FloatArray a = FloatArray::ensure(obj);
  if (!a) throw std::invalid_argument(what + " must be an array of numbers");
  const double* p = a.data();
  for (py::ssize_t i = 0; i < a.size(); ++i)
    if (!std::isfinite(p[i])) throw std::invalid_argument(what + " must hold finite numbers");
  return a;
}

std::string columns(const std::vector<int>& allowed) {
  std::string s;
  for (size_t i = 0; i < allowed.size(); ++i)
    s += (i == 0 ? "" : i + 1 == allowed.size() ? " or " : ", ") + std::to_string(allowed[i]);
  return s;
}

}  // namespace

py::tuple vertexTuple(const Graph& graph, VertexId v) {
  if (!graph.valid(v))
    throw py::index_error("vertex " + std::to_string(v) + " is not in the graph (0.." +
                          std::to_string(graph.numVertices() - 1) + ")");
  const Point& p = graph.position(v);
  if (graph.dimension() == 3) return py::make_tuple(p.x, p.y, p.z);
  return py::make_tuple(p.x, p.y);
}

Point toPoint(const py::handle& seq, const std::string& what) {
  const FloatArray a = asFloatArray(seq, what);
  if (a.ndim() != 1 || (a.size() != 2 && a.size() != 3))
    throw std::invalid_argument(what + " must be (x, y) or (x, y, z)");
  return Point{a.data()[0], a.data()[1], a.size() == 3 ? a.data()[2] : 0.0};
}

py::array_t<double> floatMatrix(const py::handle& obj, const std::vector<int>& allowedCols,
                                const std::string& what) {
  FloatArray a = asFloatArray(obj, what);
  if (a.size() == 0)
    return py::array_t<double>(
        std::vector<py::ssize_t>{py::ssize_t(0), py::ssize_t(allowedCols.front())});
  bool fits = a.ndim() == 2;
  if (fits) {
    fits = false;
    for (int c : allowedCols) fits = fits || a.shape(1) == c;
  }
  if (!fits)
    throw std::invalid_argument(what + " must be an (n, " + columns(allowedCols) + ") array");
  return a;
}

std::vector<double> numbers(const py::handle& obj, const std::string& what) {
  const FloatArray a = asFloatArray(obj, what);
  return std::vector<double>(a.data(), a.data() + a.size());
}

std::vector<long long> integers(const py::handle& obj, const std::string& what) {
  const FloatArray a = asFloatArray(obj, what);
  std::vector<long long> out;
  out.reserve(static_cast<size_t>(a.size()));
  const double* p = a.data();
  for (py::ssize_t i = 0; i < a.size(); ++i) {
    if (p[i] != std::floor(p[i]) || std::fabs(p[i]) > 2e9)
      throw std::invalid_argument(what + " must hold integers");
    out.push_back(static_cast<long long>(p[i]));
  }
  return out;
}

int agentCount(const std::optional<int>& agents) {
  if (!agents) return -1;
  if (*agents < 1) throw std::invalid_argument("agents must be at least 1 (or None for all)");
  return *agents;
}

}  // namespace mapf::python
