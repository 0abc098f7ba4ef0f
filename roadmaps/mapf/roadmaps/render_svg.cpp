#include <mapf/roadmaps/render_svg.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace mapf::roadmaps {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", std::fabs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

std::string colour(int i) {
  return "hsl(" + std::to_string(static_cast<int>(std::fmod(i * 137.508, 360.0))) + ",70%,45%)";
}

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}

// The x-y projection of a shape's convex core, as a convex polygon (monotone chain).
std::vector<std::array<double, 2>> projectedHull(const geometry::Shape& s) {
  std::vector<std::array<double, 2>> p;
  for (const geometry::Vec3& v : s.core()) p.push_back({v.x(), v.y()});
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  const auto cross = [](const auto& o, const auto& a, const auto& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<std::array<double, 2>> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

/// The shape around the origin (world units) with the given attributes.
std::string shapeElement(const geometry::Shape& s, const std::string& attrs) {
  const auto hull = projectedHull(s);
  if (hull.size() < 3) {  // a point core (disc, sphere, point) or a vertical capsule
    const double r = std::max(s.roundRadius(), 0.05);
    double cx = 0, cy = 0;
    if (!hull.empty()) cx = hull[0][0], cy = hull[0][1];
    return "<circle cx=\"" + num(cx) + "\" cy=\"" + num(cy) + "\" r=\"" + num(r) + "\" " + attrs + "/>";
  }
  std::string pts;
  for (const auto& q : hull) pts += num(q[0]) + "," + num(q[1]) + " ";
  return "<polygon points=\"" + pts + "\" " + attrs + "/>";
}

struct Frame {
  double xmin, xmax, ymin, ymax;
  bool flipY;      // scenes: y up
  double scale;    // pixels per unit
  double margin = 20, header = 28;
  double width() const { return (xmax - xmin) * scale + 2 * margin; }
  double height() const { return (ymax - ymin) * scale + 2 * margin + header; }
  std::string transform() const {
    const double tx = margin - xmin * scale;
    if (flipY) return "translate(" + num(tx) + "," + num(header + margin + ymax * scale) + ") scale(" + num(scale) + "," + num(-scale) + ")";
    return "translate(" + num(tx) + "," + num(header + margin - ymin * scale) + ") scale(" + num(scale) + ")";
  }
};

Frame makeFrame(const RenderInput& in) {
  Frame f{};
  if (in.scene) {
    f = Frame{in.scene->bounds[0][0], in.scene->bounds[0][1], in.scene->bounds[1][0],
              in.scene->bounds[1][1], true, 1};
  } else {
    f = Frame{-0.5, in.map->width() - 0.5, -0.5, in.map->height() - 0.5, false, 1};
  }
  const double span = std::max(f.xmax - f.xmin, f.ymax - f.ymin);
  f.scale = std::clamp(800.0 / span, 4.0, 80.0);
  return f;
}

void drawObstacles(std::ostringstream& o, const RenderInput& in) {
  o << "<g fill=\"#9a9a9a\" stroke=\"#555\" stroke-width=\"0.02\">\n";
  if (in.scene) {
    for (const SceneObstacle& ob : in.scene->obstacles)
      o << "<g transform=\"translate(" << num(ob.at.x) << "," << num(ob.at.y) << ")\">"
        << shapeElement(ob.shape, "") << "</g>\n";
  } else {
    for (int y = 0; y < in.map->height(); ++y)
      for (int x = 0; x < in.map->width(); ++x)
        if (in.map->blocked(x, y))
          o << "<rect x=\"" << x - 0.5 << "\" y=\"" << y - 0.5 << "\" width=\"1\" height=\"1\"/>\n";
  }
  o << "</g>\n";
}

void drawRoadmap(std::ostringstream& o, const Graph& g) {
  o << "<g stroke=\"#c8d0e0\" stroke-width=\"0.02\" fill=\"#aab4c8\">\n";
  for (VertexId u = 0; u < g.numVertices(); ++u)
    for (const Edge& e : g.neighbors(u))
      if (u < e.to || !g.hasEdge(e.to, u)) {
        const Point &a = g.position(u), &b = g.position(e.to);
        o << "<line x1=\"" << num(a.x) << "\" y1=\"" << num(a.y) << "\" x2=\"" << num(b.x)
          << "\" y2=\"" << num(b.y) << "\"/>\n";
      }
  for (VertexId u = 0; u < g.numVertices(); ++u)
    o << "<circle cx=\"" << num(g.position(u).x) << "\" cy=\"" << num(g.position(u).y) << "\" r=\"0.04\" stroke=\"none\"/>\n";
  o << "</g>\n";
}

geometry::Shape agentShape(const RenderInput& in, int i) {
  if (in.scene && i < in.scene->numAgents()) return in.scene->agents[i].shape;
  const double r = i < static_cast<int>(in.radii.size()) ? in.radii[i] : 0.0;
  return r > 0 ? geometry::Shape::disc(r) : geometry::Shape::point(2);
}

void drawPaths(std::ostringstream& o, const RenderInput& in) {
  const Graph& g = *in.planGraph;
  for (std::size_t i = 0; i < in.plan->paths.size(); ++i) {
    const TimedPath& path = in.plan->paths[i];
    if (path.empty()) continue;
    const std::string c = colour(static_cast<int>(i));
    std::string pts;
    for (const Waypoint& w : path) pts += num(g.position(w.v).x) + "," + num(g.position(w.v).y) + " ";
    o << "<polyline points=\"" << pts << "\" fill=\"none\" stroke=\"" << c
      << "\" stroke-width=\"0.06\" stroke-linejoin=\"round\" opacity=\"0.85\"/>\n";
    const Point &s = g.position(path.front().v), &t = g.position(path.back().v);
    o << "<circle cx=\"" << num(s.x) << "\" cy=\"" << num(s.y) << "\" r=\"0.12\" fill=\"" << c << "\"/>\n";
    o << "<rect x=\"" << num(t.x - 0.12) << "\" y=\"" << num(t.y - 0.12)
      << "\" width=\"0.24\" height=\"0.24\" fill=\"none\" stroke=\"" << c << "\" stroke-width=\"0.05\"/>\n";
  }
}

double planEnd(const Plan& plan) {
  double t = 0;
  for (const TimedPath& p : plan.paths)
    if (!p.empty()) t = std::max(t, p.back().t);
  return t;
}

void drawMovingAgents(std::ostringstream& o, const RenderInput& in, double duration) {
  const Graph& g = *in.planGraph;
  for (std::size_t i = 0; i < in.plan->paths.size(); ++i) {
    const TimedPath& path = in.plan->paths[i];
    if (path.empty()) continue;
    std::string values, keys;
    for (const Waypoint& w : path) {
      values += num(g.position(w.v).x) + "," + num(g.position(w.v).y) + ";";
      keys += num(std::min(1.0, w.t / duration)) + ";";
    }
    values += num(g.position(path.back().v).x) + "," + num(g.position(path.back().v).y);
    keys += "1";
    const std::string c = colour(static_cast<int>(i));
    o << "<g>" << shapeElement(agentShape(in, static_cast<int>(i)),
                               "fill=\"" + c + "\" fill-opacity=\"0.75\" stroke=\"black\" stroke-width=\"0.02\"")
      << "<animateMotion dur=\"" << num(duration) << "s\" repeatCount=\"indefinite\" calcMode=\"linear\" values=\""
      << values << "\" keyTimes=\"" << keys << "\"/></g>\n";
  }
}

// One label per step, each visible during its own share of the animation.
void drawTimeLabels(std::ostringstream& o, const Frame& f, double duration) {
  const double step = std::max(0.1, std::ceil(duration / 200 * 10) / 10);
  const int n = static_cast<int>(std::ceil(duration / step));
  for (int k = 0; k < n; ++k) {
    const double a = k * step / duration, b = std::min(1.0, (k + 1) * step / duration);
    o << "<text x=\"" << num(f.width() - f.margin) << "\" y=\"20\" text-anchor=\"end\" font-family=\"monospace\" font-size=\"14\" visibility=\"hidden\">t = "
      << num(k * step) << "<animate attributeName=\"visibility\" dur=\"" << num(duration)
      << "s\" repeatCount=\"indefinite\" calcMode=\"discrete\" values=\"hidden;visible;hidden\" keyTimes=\"0;"
      << num(a) << ";" << num(b) << "\"/></text>\n";
  }
}

}  // namespace

std::string renderSvg(const RenderInput& in) {
  if (!in.scene && !in.map) throw std::invalid_argument("render: a scene or a grid map is needed");
  if (in.plan && !in.planGraph) throw std::invalid_argument("render: the plan needs its graph");
  const Frame f = makeFrame(in);
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(f.width()) << "\" height=\""
    << num(f.height()) << "\" viewBox=\"0 0 " << num(f.width()) << " " << num(f.height()) << "\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  std::string caption = in.title;
  if (in.scene && in.scene->dimension == 3) caption += " (3D scene: x-y projection)";
  o << "<text x=\"" << num(f.margin) << "\" y=\"20\" font-family=\"sans-serif\" font-size=\"14\">"
    << escape(caption) << "</text>\n";
  o << "<g transform=\"" << f.transform() << "\">\n";
  o << "<rect x=\"" << num(f.xmin) << "\" y=\"" << num(f.ymin) << "\" width=\"" << num(f.xmax - f.xmin)
    << "\" height=\"" << num(f.ymax - f.ymin) << "\" fill=\"none\" stroke=\"black\" stroke-width=\"0.04\"/>\n";
  drawObstacles(o, in);
  if (in.roadmap) drawRoadmap(o, *in.roadmap);
  if (in.plan) drawPaths(o, in);
  const double duration = in.plan ? planEnd(*in.plan) + 1 : 0;
  if (in.plan && in.animate) drawMovingAgents(o, in, duration);
  o << "</g>\n";
  if (in.plan && in.animate) drawTimeLabels(o, f, duration);
  o << "</svg>\n";
  return o.str();
}

}  // namespace mapf::roadmaps
