#include <mapf/roadmaps/scene.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <mapf/io/input_file.hpp>
#include <mapf/util/input_error.hpp>

namespace mapf::roadmaps {

using geometry::Shape;
using geometry::ShapeError;
using geometry::Vec3;

double Scene::maxBoundingRadius() const {
  double r = 0;
  for (const SceneAgent& a : agents) r = std::max(r, a.shape.boundingRadius());
  return r;
}

namespace {

// Reads YAML nodes with errors at the node's line (yaml-cpp's marks are 0-based).
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& msg) const {
    const YAML::Mark m = at.Mark();
    throw InputError(file_, m.line >= 0 ? m.line + 1 : 0, msg);
  }
  const std::string& file() const { return file_; }

  double number(const YAML::Node& v, const std::string& what) const {
    if (!v.IsScalar()) fail(v, what + " must be a number");
    const std::string& s = v.Scalar();
    char* end = nullptr;
    const double d = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(d))
      fail(v, what + " must be a finite number, not '" + s + "'");
    return d;
  }
  int integer(const YAML::Node& v, const std::string& what) const {
    const double d = number(v, what);
    if (d != std::floor(d) || std::fabs(d) > 1e9) fail(v, what + " must be an integer");
    return static_cast<int>(d);
  }
  std::string string(const YAML::Node& v, const std::string& what) const {
    if (!v.IsScalar()) fail(v, what + " must be a string");
    return v.Scalar();
  }
  const YAML::Node& sequence(const YAML::Node& v, const std::string& what) const {
    if (!v.IsSequence()) fail(v, what + " must be a list");
    return v;
  }
  std::vector<double> numbers(const YAML::Node& v, const std::string& what) const {
    sequence(v, what);
    std::vector<double> out;
    for (std::size_t i = 0; i < v.size(); ++i)
      out.push_back(number(v[i], what + "[" + std::to_string(i) + "]"));
    return out;
  }
  /// A point with exactly `dimension` coordinates.
  Point point(const YAML::Node& v, int dimension, const std::string& what) const {
    const std::vector<double> c = numbers(v, what);
    if (static_cast<int>(c.size()) != dimension)
      fail(v, what + " must have " + std::to_string(dimension) + " coordinates, not " +
                  std::to_string(c.size()));
    return Point{c[0], c[1], dimension == 3 ? c[2] : 0.0};
  }
  /// Fails on a key given twice in the map `v` (YAML parsers keep either one).
  void uniqueKeys(const YAML::Node& v, const std::string& what) const {
    std::map<std::string, int> seen;  // key -> line
    for (const auto& kv : v) {
      const YAML::Mark m = kv.first.Mark();
      const auto [it, first] = seen.emplace(kv.first.Scalar(), m.line + 1);
      if (!first)
        fail(kv.first, what + ": key '" + kv.first.Scalar() + "' is given twice (also on line " +
                           std::to_string(it->second) + ")");
    }
  }
  /// Fails on a key of the map `v` that is not in `allowed`, or given twice.
  void onlyKeys(const YAML::Node& v, const std::set<std::string>& allowed,
                const std::string& what) const {
    if (!v.IsMap()) fail(v, what + " must be a map (key: value)");
    uniqueKeys(v, what);
    for (const auto& kv : v) {
      const std::string key = kv.first.Scalar();
      if (!allowed.count(key)) {
        std::string list;
        for (const std::string& k : allowed) list += (list.empty() ? "" : ", ") + k;
        fail(kv.first, what + ": unknown key '" + key + "' (expected " + list + ")");
      }
    }
  }
  const YAML::Node required(const YAML::Node& v, const std::string& key,
                            const std::string& what) const {
    const YAML::Node n = v[key];
    if (!n) fail(v, what + ": missing key '" + key + "'");
    return n;
  }

 private:
  std::string file_;
};

// The shape of an agent: geometry's instance syntax, members read from YAML.
Shape readShape(const Reader& r, const YAML::Node& v, const std::string& what) {
  r.onlyKeys(v, {"type", "radius", "length", "yaw", "size", "points"}, what);
  geometry::ShapeParams params;
  if (v["radius"]) params.radius = r.number(v["radius"], what + ": radius");
  if (v["length"]) params.length = r.number(v["length"], what + ": length");
  if (v["yaw"]) params.yaw = r.number(v["yaw"], what + ": yaw");
  if (v["size"]) params.size = r.numbers(v["size"], what + ": size");
  if (v["points"]) {
    const YAML::Node pts = r.sequence(v["points"], what + ": points");
    for (std::size_t i = 0; i < pts.size(); ++i)
      params.points.push_back(r.numbers(pts[i], what + ": points[" + std::to_string(i) + "]"));
  }
  const std::string type = v["type"] ? r.string(v["type"], what + ": type")
                                     : (params.radius ? "disc" : "");
  if (type.empty()) r.fail(v, what + ": missing key 'type'");
  try {
    return geometry::makeShape(type, params);
  } catch (const ShapeError& e) {
    r.fail(v, what + ": " + e.what());
  }
}

std::string joinPath(const std::string& dir, const std::string& file) {
  if (file.empty() || file[0] == '/' || dir.empty()) return file;
  return dir + "/" + file;
}

Vec3 centroid(const std::vector<Vec3>& pts) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& p : pts) c += p;
  return c / static_cast<double>(pts.size());
}

SceneObstacle readObstacle(const Reader& r, const YAML::Node& v, int dim, const std::string& baseDir,
                           const std::string& what) {
  if (!v.IsMap()) r.fail(v, what + " must be a map (key: value)");
  r.uniqueKeys(v, what);
  const std::string type = r.string(r.required(v, "type", what), what + ": type");
  const int line = v.Mark().line + 1;
  try {
    if (type == "box") {
      r.onlyKeys(v, {"type", "center", "size", "yaw"}, what);
      const Point c = r.point(r.required(v, "center", what), dim, what + ": center");
      const std::vector<double> s = r.numbers(r.required(v, "size", what), what + ": size");
      if (static_cast<int>(s.size()) != dim)
        r.fail(v["size"], what + ": size must have " + std::to_string(dim) + " numbers");
      const double yaw = v["yaw"] ? r.number(v["yaw"], what + ": yaw") : 0.0;
      Shape sh = dim == 2 ? Shape::rectangle(s[0], s[1], yaw) : Shape::box(s[0], s[1], s[2], yaw);
      return SceneObstacle{type, sh, c, line};
    }
    if (type == "circle" || type == "sphere") {
      if ((type == "circle") != (dim == 2))
        r.fail(v, what + ": a " + type + " belongs in a " + (dim == 2 ? "3D" : "2D") + " scene");
      r.onlyKeys(v, {"type", "center", "radius"}, what);
      const Point c = r.point(r.required(v, "center", what), dim, what + ": center");
      const double rad = r.number(r.required(v, "radius", what), what + ": radius");
      return SceneObstacle{type, dim == 2 ? Shape::disc(rad) : Shape::sphere(rad), c, line};
    }
    if (type == "polygon") {
      if (dim != 2) r.fail(v, what + ": a polygon belongs in a 2D scene (use mesh or box in 3D)");
      r.onlyKeys(v, {"type", "points"}, what);
      const YAML::Node pts = r.sequence(r.required(v, "points", what), what + ": points");
      std::vector<Vec3> p;
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const Point q = r.point(pts[i], 2, what + ": points[" + std::to_string(i) + "]");
        p.emplace_back(q.x, q.y, 0);
      }
      if (p.size() < 3) r.fail(pts, what + ": a polygon needs at least 3 points");
      const Vec3 c = centroid(p);
      for (Vec3& q : p) q -= c;
      return SceneObstacle{type, Shape::polygon(p), geometry::toPoint(c), line};
    }
    if (type == "mesh") {
      if (dim != 3) r.fail(v, what + ": a mesh belongs in a 3D scene");
      r.onlyKeys(v, {"type", "file"}, what);
      const std::string file = joinPath(baseDir, r.string(r.required(v, "file", what), what + ": file"));
      if (!std::ifstream(file)) r.fail(v["file"], what + ": cannot open mesh file " + file);
      std::vector<Vec3> p = readObjVertices(file);
      if (p.size() < 4) throw InputError(file, 0, "a mesh obstacle needs at least 4 vertices");
      const Vec3 c = centroid(p);
      for (Vec3& q : p) q -= c;
      return SceneObstacle{type, Shape::convexMesh(p), geometry::toPoint(c), line};
    }
  } catch (const ShapeError& e) {
    r.fail(v, what + ": " + e.what());
  }
  r.fail(v["type"], what + ": unknown obstacle type '" + type + "' (expected box, " +
                        (dim == 2 ? "circle or polygon)" : "sphere or mesh)"));
}

bool insideBounds(const Scene& s, const Point& p) {
  const double c[3] = {p.x, p.y, p.z};
  for (int a = 0; a < s.dimension; ++a)
    if (c[a] < s.bounds[a][0] || c[a] > s.bounds[a][1]) return false;
  return true;
}

SceneAgent readAgent(const Reader& r, const YAML::Node& v, const Scene& s, const std::string& what) {
  r.onlyKeys(v, {"start", "goal", "shape", "radius", "speed"}, what);
  const Point start = r.point(r.required(v, "start", what), s.dimension, what + ": start");
  const Point goal = r.point(r.required(v, "goal", what), s.dimension, what + ": goal");
  if (!insideBounds(s, start)) r.fail(v["start"], what + ": start is outside the bounds");
  if (!insideBounds(s, goal)) r.fail(v["goal"], what + ": goal is outside the bounds");
  if (v["shape"] && v["radius"]) r.fail(v, what + ": give either shape or radius, not both");
  std::optional<Shape> shape;
  if (v["shape"]) {
    shape = readShape(r, v["shape"], what + ": shape");
  } else if (v["radius"]) {
    const double rad = r.number(v["radius"], what + ": radius");
    try {
      shape = s.dimension == 2 ? Shape::disc(rad) : Shape::sphere(rad);
    } catch (const ShapeError& e) {
      r.fail(v["radius"], what + ": " + e.what());
    }
  } else {
    r.fail(v, what + ": missing key 'shape' (or 'radius')");
  }
  if (shape->dimension() != s.dimension)
    r.fail(v["shape"], what + ": a " + std::to_string(shape->dimension()) + "D shape in a " +
                           std::to_string(s.dimension) + "D scene");
  double speed = 1;
  if (v["speed"]) {
    speed = r.number(v["speed"], what + ": speed");
    if (!(speed > 0)) r.fail(v["speed"], what + ": speed must be > 0");
  }
  return SceneAgent{start, goal, *shape, speed, v.Mark().line + 1};
}

void readBounds(const Reader& r, const YAML::Node& v, Scene& s) {
  r.sequence(v, "bounds");
  if (static_cast<int>(v.size()) != s.dimension)
    r.fail(v, "bounds must have " + std::to_string(s.dimension) + " [min, max] pairs");
  for (int a = 0; a < s.dimension; ++a) {
    const std::string what = std::string("bounds[") + "xyz"[a] + "]";
    const std::vector<double> mm = r.numbers(v[a], what);
    if (mm.size() != 2 || !(mm[0] < mm[1])) r.fail(v[a], what + " must be [min, max] with min < max");
    s.bounds[a] = {mm[0], mm[1]};
  }
}

}  // namespace

Scene parseScene(const std::string& text, const std::string& file, const std::string& baseDir) {
  const Reader r(file);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.msg);
  }
  if (!root.IsMap()) throw InputError(file, 1, "a scene is a map with bounds, obstacles and agents");
  r.onlyKeys(root, {"dimension", "bounds", "obstacles", "agents"}, "scene");
  Scene s;
  s.file = file;
  if (root["dimension"]) {
    s.dimension = r.integer(root["dimension"], "dimension");
    if (s.dimension != 2 && s.dimension != 3) r.fail(root["dimension"], "dimension must be 2 or 3");
  }
  readBounds(r, r.required(root, "bounds", "scene"), s);
  if (root["obstacles"]) {
    const YAML::Node obs = r.sequence(root["obstacles"], "obstacles");
    for (std::size_t i = 0; i < obs.size(); ++i)
      s.obstacles.push_back(readObstacle(r, obs[i], s.dimension, baseDir, "obstacle " + std::to_string(i)));
  }
  const YAML::Node agents = r.sequence(r.required(root, "agents", "scene"), "agents");
  if (agents.size() == 0) r.fail(agents, "agents: the scene needs at least one agent");
  for (std::size_t i = 0; i < agents.size(); ++i)
    s.agents.push_back(readAgent(r, agents[i], s, "agent " + std::to_string(i)));
  return s;
}

Scene readScene(const std::string& path) {
  const std::string text = readInputFile(path);
  const auto slash = path.find_last_of('/');
  return parseScene(text, path, slash == std::string::npos ? "" : path.substr(0, slash));
}

std::vector<Vec3> readObjVertices(const std::string& path) {
  std::istringstream in(readInputFile(path));
  std::vector<Vec3> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    std::istringstream ls(line);
    std::string tag;
    if (!(ls >> tag) || tag != "v") continue;
    double x, y, z;
    if (!(ls >> x >> y >> z) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw InputError(path, n, "a vertex line needs three finite numbers: v X Y Z");
    out.emplace_back(x, y, z);
  }
  return out;
}

}  // namespace mapf::roadmaps
