#include <mapf/io/shape_spec.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <utility>

namespace mapf {

namespace {

constexpr double kPi = 3.14159265358979323846;
using P3 = std::array<double, 3>;

std::string num(double v) { return json::formatNumber(v); }

// Sizes and coordinates beyond kMaxShapeLength are refused: the exact geometry multiplies up
// to four lengths, and the products must stay within the range of double (about 1e308).
void requireWithinReach(double v, const std::string& what) {
  if (std::fabs(v) > kMaxShapeLength)
    throw ShapeSpecError(what + " " + num(v) + " is too large: shapes reach at most " +
                         num(kMaxShapeLength) + " from the agent");
}

void requirePositive(double v, const std::string& what) {
  if (!(std::isfinite(v) && v > 0))
    throw ShapeSpecError(what + " must be a positive number, not " + num(v));
  requireWithinReach(v, what);
}

void requireFinite(double v, const std::string& what) {
  if (!std::isfinite(v)) throw ShapeSpecError(what + " must be a finite number");
}

void rejectExtra(const std::string& type, bool present, const char* member) {
  if (present) throw ShapeSpecError("a " + type + " shape has no \"" + member + "\"");
}

double norm(const P3& p) { return std::hypot(p[0], p[1], p[2]); }  // no overflow of the squares
P3 sub(const P3& a, const P3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
P3 cross(const P3& a, const P3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const P3& a, const P3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

std::vector<P3> toPoints(const std::vector<std::vector<double>>& pts, size_t dim,
                         const std::string& type) {
  std::vector<P3> out;
  for (size_t i = 0; i < pts.size(); ++i) {
    if (pts[i].size() != dim)
      throw ShapeSpecError(type + " point " + std::to_string(i) + " must have " +
                           std::to_string(dim) + " coordinates");
    double sum = 0;
    for (double c : pts[i]) {
      requireFinite(c, "a " + type + " point");
      requireWithinReach(c, "a " + type + " point's coordinate");
      sum += c;
    }
    // geometry's Shape checks the sum (which overflows for coordinates near the largest double)
    requireFinite(sum, "a " + type + " point");
    out.push_back({pts[i][0], pts[i][1], dim == 3 ? pts[i][2] : 0});
  }
  return out;
}

std::string joinPoints(const std::vector<P3>& pts, int dim) {
  std::string out;
  for (size_t i = 0; i < pts.size(); ++i) {
    if (i) out += ";";
    out += num(pts[i][0]) + "," + num(pts[i][1]);
    if (dim == 3) out += "," + num(pts[i][2]);
  }
  return out;
}

double maxNorm(const std::vector<P3>& pts) {
  double r = 0;
  for (const P3& p : pts) r = std::max(r, norm(p));
  return r;
}

/// Checks that the polygon is strictly convex and simple; returns its points
/// counter-clockwise.
std::vector<P3> convexPolygon(std::vector<P3> pts) {
  const int n = static_cast<int>(pts.size());
  if (n < 3) throw ShapeSpecError("a polygon needs at least 3 points");
  // Every turn has the same sign, and the turns add up to one full revolution (a star
  // polygon turns the same way but winds more than once).
  double sign = 0, turning = 0;
  for (int i = 0; i < n; ++i) {
    const P3 u = sub(pts[(i + 1) % n], pts[i]), v = sub(pts[(i + 2) % n], pts[(i + 1) % n]);
    const double cr = u[0] * v[1] - u[1] * v[0];
    if (cr == 0)
      throw ShapeSpecError("polygon point " + std::to_string((i + 1) % n) +
                           " is collinear with its neighbours or repeated");
    if (sign == 0) sign = cr;
    if ((cr > 0) != (sign > 0))
      throw ShapeSpecError("the polygon is not convex at point " + std::to_string((i + 1) % n));
    turning += std::atan2(cr, u[0] * v[0] + u[1] * v[1]);
  }
  if (std::abs(std::abs(turning) - 2 * kPi) > 1e-6)
    throw ShapeSpecError("the polygon is not simple (it winds around more than once)");
  if (sign < 0) std::reverse(pts.begin(), pts.end());
  return pts;
}

/// Whether the points span a volume. geometry's convex hull (convexHull3) takes a set for flat
/// when no point is farther than 1e-12 of its extent (at least 1) from the plane through the
/// first point along the directions of largest spread; the same measure is taken here with a
/// margin of 100 times that, so that a mesh accepted here is a solid there despite rounding
/// (an exact test on the coordinates accepted nearly flat sets that the hull called flat).
bool hasVolume(const std::vector<P3>& pts) {
  const P3& p0 = pts[0];
  // The point that is farthest by `measure`, and its measure.
  const auto farthest = [&](auto measure) {
    size_t best = 0;
    double dist = -1;
    for (size_t i = 0; i < pts.size(); ++i) {
      const double d = measure(sub(pts[i], p0));
      if (d > dist) dist = d, best = i;
    }
    return std::pair<size_t, double>(best, dist);
  };
  const auto scaled = [](const P3& a, double k) { return P3{a[0] * k, a[1] * k, a[2] * k}; };
  const auto [i1, d1] = farthest([](const P3& q) { return norm(q); });
  const double eps = 100 * 1e-12 * std::max(1.0, d1);
  if (!(d1 > eps)) return false;  // also when the extent overflows
  const P3 u = scaled(sub(pts[i1], p0), 1 / d1);
  const auto offLine = [&](const P3& q) { return sub(q, scaled(u, dot(q, u))); };
  const auto [i2, d2] = farthest([&](const P3& q) { return norm(offLine(q)); });
  if (!(d2 > eps)) return false;
  const P3 w = offLine(sub(pts[i2], p0));
  const P3 n = cross(u, scaled(w, 1 / norm(w)));
  const double d3 = farthest([&](const P3& q) { return std::abs(dot(q, n)); }).second;
  return d3 > eps;
}

}  // namespace

ShapeSpec shapeSpec(const std::string& type, const ShapeParams& p) {
  const auto need = [&](const std::optional<double>& v, const char* member) {
    if (!v) throw ShapeSpecError("a " + type + " shape needs \"" + member + "\"");
    return *v;
  };
  ShapeSpec s;
  s.type = type;
  s.params = p;
  if (type == "disc" || type == "sphere") {
    rejectExtra(type, p.length.has_value(), "length");
    rejectExtra(type, p.yaw.has_value(), "yaw");
    rejectExtra(type, !p.size.empty(), "size");
    rejectExtra(type, !p.points.empty(), "points");
    const double r = need(p.radius, "radius");
    requirePositive(r, type + " radius");
    s.dimension = type == "disc" ? 2 : 3;
    s.boundingRadius = r;
    s.text = type + ":" + num(r);
  } else if (type == "box") {
    rejectExtra(type, p.radius.has_value(), "radius");
    rejectExtra(type, p.length.has_value(), "length");
    rejectExtra(type, !p.points.empty(), "points");
    if (p.size.size() != 2 && p.size.size() != 3)
      throw ShapeSpecError("a box shape needs \"size\": [w, h] or [w, h, d]");
    const char* names[] = {"box width", "box height", "box depth"};
    P3 corner{0, 0, 0};
    s.text = "box:";
    for (size_t k = 0; k < p.size.size(); ++k) {
      requirePositive(p.size[k], names[k]);
      corner[k] = p.size[k] / 2;
      s.text += (k ? "x" : "") + num(p.size[k]);
    }
    const double yaw = p.yaw.value_or(0);
    requireFinite(yaw, "box yaw");
    if (yaw != 0) s.text += "@" + num(yaw);
    s.dimension = static_cast<int>(p.size.size());
    s.boundingRadius = norm(corner);  // a corner (the yaw does not change it)
  } else if (type == "capsule") {
    rejectExtra(type, p.yaw.has_value(), "yaw");
    rejectExtra(type, !p.size.empty(), "size");
    rejectExtra(type, !p.points.empty(), "points");
    const double r = need(p.radius, "radius"), l = need(p.length, "length");
    requirePositive(r, "capsule radius");
    if (!(std::isfinite(l) && l >= 0)) throw ShapeSpecError("capsule length must be a number >= 0");
    requireWithinReach(l, "capsule length");
    s.dimension = 3;
    s.boundingRadius = r + l / 2;
    s.text = "capsule:" + num(r) + "x" + num(l);
  } else if (type == "polygon" || type == "mesh") {
    rejectExtra(type, p.radius.has_value(), "radius");
    rejectExtra(type, p.length.has_value(), "length");
    rejectExtra(type, p.yaw.has_value(), "yaw");
    rejectExtra(type, !p.size.empty(), "size");
    if (type == "polygon") {
      const std::vector<P3> pts = convexPolygon(toPoints(p.points, 2, type));
      s.dimension = 2;
      s.boundingRadius = maxNorm(pts);
      s.text = "polygon:" + joinPoints(pts, 2);
    } else {
      if (p.points.size() < 4) throw ShapeSpecError("a convex mesh needs at least 4 points");
      const std::vector<P3> pts = toPoints(p.points, 3, type);
      if (!hasVolume(pts)) throw ShapeSpecError("the mesh points are coplanar (no volume)");
      s.dimension = 3;
      s.boundingRadius = maxNorm(pts);  // the farthest point is a hull vertex
      s.text = "mesh:" + joinPoints(pts, 3);
    }
  } else {
    throw ShapeSpecError("unknown shape type \"" + type +
                         "\" (disc, box, polygon, sphere, capsule, mesh)");
  }
  return s;
}

namespace {

double parseNumber(const std::string& text, const std::string& spec) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || !std::isfinite(v))
    throw ShapeSpecError("\"" + spec + "\": \"" + text + "\" is not a number");
  return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  size_t start = 0;
  for (size_t i = 0; i <= s.size(); ++i)
    if (i == s.size() || s[i] == sep) {
      out.push_back(s.substr(start, i - start));
      start = i + 1;
    }
  return out;
}

}  // namespace

ShapeSpec parseShapeSpecText(const std::string& spec) {
  const size_t colon = spec.find(':');
  if (colon == std::string::npos)
    throw ShapeSpecError("\"" + spec + "\": expected TYPE:VALUES, e.g. disc:0.4 or box:0.8x0.5");
  const std::string type = spec.substr(0, colon);
  std::string body = spec.substr(colon + 1);
  ShapeParams p;
  const auto numbers = [&](const std::string& text, char sep) {
    std::vector<double> out;
    for (const std::string& part : split(text, sep)) out.push_back(parseNumber(part, spec));
    return out;
  };
  const auto wrongCount = [&](const char* form) {
    return ShapeSpecError("\"" + spec + "\": expected " + form);
  };
  if (type == "disc" || type == "sphere") {
    p.radius = parseNumber(body, spec);
  } else if (type == "box") {
    const size_t at = body.find('@');
    if (at != std::string::npos) {
      p.yaw = parseNumber(body.substr(at + 1), spec);
      body = body.substr(0, at);
    }
    p.size = numbers(body, 'x');
    if (p.size.size() != 2 && p.size.size() != 3)
      throw wrongCount("box:WxH[@YAW] or box:WxHxD[@YAW]");
  } else if (type == "capsule") {
    const std::vector<double> v = numbers(body, 'x');
    if (v.size() != 2) throw wrongCount("capsule:RADIUSxLENGTH");
    p.radius = v[0];
    p.length = v[1];
  } else if (type == "polygon" || type == "mesh") {
    for (const std::string& point : split(body, ';')) p.points.push_back(numbers(point, ','));
  }
  try {
    return shapeSpec(type, p);
  } catch (const ShapeSpecError& e) {
    if (std::string(e.what()).rfind("\"" + spec + "\"", 0) == 0) throw;
    throw ShapeSpecError("\"" + spec + "\": " + e.what());
  }
}

ShapeSpec readShapeSpecJson(const json::Value& v, const json::Source& src, const std::string& what) {
  src.expect(v, json::Type::Object, what);
  json::ObjectReader reader(src, v, what);
  const std::string type = src.string(reader.required("type"), what + ": type");
  ShapeParams p;
  if (const json::Value* r = reader.optional("radius")) p.radius = src.number(*r, what + ": radius");
  if (const json::Value* l = reader.optional("length")) p.length = src.number(*l, what + ": length");
  if (const json::Value* y = reader.optional("yaw")) p.yaw = src.number(*y, what + ": yaw");
  if (const json::Value* s = reader.optional("size")) {
    src.expect(*s, json::Type::Array, what + ": size");
    for (const json::Value& x : s->items()) p.size.push_back(src.number(x, what + ": size"));
  }
  if (const json::Value* pts = reader.optional("points")) {
    src.expect(*pts, json::Type::Array, what + ": points");
    for (const json::Value& pt : pts->items()) {
      src.expect(pt, json::Type::Array, what + ": a point");
      std::vector<double> coords;
      for (const json::Value& x : pt.items()) coords.push_back(src.number(x, what + ": a point"));
      p.points.push_back(std::move(coords));
    }
  }
  reader.finish();
  try {
    return shapeSpec(type, p);
  } catch (const ShapeSpecError& e) {
    src.fail(v, what + ": " + e.what());
  }
}

}  // namespace mapf
