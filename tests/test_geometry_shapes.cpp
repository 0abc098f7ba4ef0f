#include <gtest/gtest.h>

#include <cmath>

#include <mapf/io/json.hpp>
#include <mapf/geometry/shape.hpp>
#include <mapf/util/input_error.hpp>

using namespace mapf;
using namespace mapf::geometry;

namespace {

void expectShapeError(const std::string& spec, const std::string& fragment) {
  try {
    parseShapeSpec(spec);
    ADD_FAILURE() << spec << " was accepted";
  } catch (const ShapeError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
        << spec << ": " << e.what() << " (expected to mention " << fragment << ")";
  }
}

Shape fromJson(const std::string& text) {
  const json::Value v = json::parse(text, "inst.json");
  return shapeFromJson(v, json::Source{"inst.json"}, "agent 0: shape");
}

}  // namespace

TEST(GeometryShapes, ParsesEveryCommandLineForm) {
  EXPECT_EQ(parseShapeSpec("disc:0.4").kind(), ShapeKind::Disc);
  EXPECT_DOUBLE_EQ(parseShapeSpec("disc:0.4").boundingRadius(), 0.4);
  const Shape box = parseShapeSpec("box:0.8x0.5");
  EXPECT_EQ(box.kind(), ShapeKind::Rectangle);
  EXPECT_EQ(box.dimension(), 2);
  EXPECT_NEAR(box.boundingRadius(), std::hypot(0.4, 0.25), 1e-12);
  const Shape yawed = parseShapeSpec("box:0.8x0.5@0.3");
  EXPECT_DOUBLE_EQ(yawed.yaw(), 0.3);
  EXPECT_NEAR(yawed.core()[1].x(), 0.4 * std::cos(0.3) + 0.25 * std::sin(0.3), 1e-12);
  EXPECT_EQ(parseShapeSpec("box:1x2x3").kind(), ShapeKind::Box);
  EXPECT_EQ(parseShapeSpec("box:1x2x3").dimension(), 3);
  EXPECT_EQ(parseShapeSpec("sphere:0.3").kind(), ShapeKind::Sphere);
  const Shape capsule = parseShapeSpec("capsule:0.2x1.0");
  EXPECT_EQ(capsule.kind(), ShapeKind::Capsule);
  EXPECT_DOUBLE_EQ(capsule.boundingRadius(), 0.7);  // half the length plus the radius
  const Shape poly = parseShapeSpec("polygon:0,0;1,0;0,1");
  EXPECT_EQ(poly.kind(), ShapeKind::Polygon);
  EXPECT_EQ(poly.core().size(), 3u);
  EXPECT_EQ(parseShapeSpec("mesh:0,0,0;1,0,0;0,1,0;0,0,1").kind(), ShapeKind::ConvexMesh);
}

TEST(GeometryShapes, DescribeRoundTrips) {
  for (const std::string spec : {"disc:0.4", "box:0.8x0.5", "box:0.8x0.5@0.3", "box:1x2x3@-1.5",
                                 "sphere:0.3", "capsule:0.2x1", "polygon:0,0;1,0;0,1",
                                 "mesh:0,0,0;1,0,0;0,1,0;0,0,1"}) {
    EXPECT_EQ(parseShapeSpec(spec).describe(), spec);
    EXPECT_EQ(parseShapeSpec(parseShapeSpec(spec).describe()), parseShapeSpec(spec));
  }
}

TEST(GeometryShapes, PolygonIsStoredCounterClockwise) {
  const Shape cw = Shape::polygon({Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0), Vec3(1, 0, 0)});
  const auto& p = cw.core();
  double area2 = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec3 &a = p[i], &b = p[(i + 1) % p.size()];
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  EXPECT_NEAR(area2, 2.0, 1e-12);  // positive: counter-clockwise
}

TEST(GeometryShapes, RejectsBadCommandLineForms) {
  expectShapeError("disc", "TYPE:VALUES");
  expectShapeError("disc:abc", "not a number");
  expectShapeError("disc:-1", "positive");
  expectShapeError("box:0.8", "box:WxH");
  expectShapeError("box:0.8x0.5x1x2", "box:WxH");
  expectShapeError("box:0.8x0.5@", "not a number");
  expectShapeError("capsule:0.2", "capsule:RADIUSxLENGTH");
  expectShapeError("capsule:0.2x-1", "length");
  expectShapeError("polygon:0,0;1,0", "at least 3");
  expectShapeError("polygon:0,0;2,0;1,0.1;2,2;0,2", "not convex");
  expectShapeError("polygon:0,0;1,0;2,0;0,1", "collinear");
  // A pentagram: every turn goes the same way, but it winds around twice.
  std::string star = "polygon:";
  for (int k = 0; k < 5; ++k) {
    const double a = 2 * 3.14159265358979 * (2 * k) / 5;
    star += (k ? ";" : "") + std::to_string(std::cos(a)) + "," + std::to_string(std::sin(a));
  }
  expectShapeError(star, "not simple");
  expectShapeError("polygon:0,0,0;1,0,0;0,1,0", "2 coordinates");
  expectShapeError("mesh:0,0,0;1,0,0;0,1,0;1,1,0", "coplanar");
  expectShapeError("cube:1", "unknown shape type");
}

TEST(GeometryShapes, ReadsInstanceFileObjects) {
  EXPECT_EQ(fromJson(R"({"type": "disc", "radius": 0.4})").describe(), "disc:0.4");
  EXPECT_EQ(fromJson(R"({"type": "box", "size": [0.8, 0.5], "yaw": 0.3})").describe(),
            "box:0.8x0.5@0.3");
  EXPECT_EQ(fromJson(R"({"type": "polygon", "points": [[0, 0], [1, 0], [0, 1]]})").describe(),
            "polygon:0,0;1,0;0,1");
  EXPECT_EQ(fromJson(R"({"type": "sphere", "radius": 1})").describe(), "sphere:1");
  EXPECT_EQ(fromJson(R"({"type": "box", "size": [1, 2, 3]})").describe(), "box:1x2x3");
  EXPECT_EQ(fromJson(R"({"type": "capsule", "radius": 0.2, "length": 1})").describe(),
            "capsule:0.2x1");
}

TEST(GeometryShapes, InstanceFileErrorsNameTheLine) {
  const auto expectError = [](const std::string& text, const std::string& where,
                              const std::string& fragment) {
    try {
      fromJson(text);
      ADD_FAILURE() << text << " was accepted";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(where, 0), 0u) << msg;
      EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
    }
  };
  expectError("{\n\"type\": \"disc\"}", "inst.json:1:", "needs \"radius\"");
  expectError("{\"type\": \"disc\", \"radius\": 1, \"size\": [1, 2]}", "inst.json:1:", "has no \"size\"");
  expectError("{\"type\": \"box\",\n \"size\": [1]}", "inst.json:1:", "size");
  expectError("{\"type\": \"disc\",\n \"radius\": \"big\"}", "inst.json:2:", "radius");
  expectError("{\"type\": \"disc\", \"radius\": 1, \"colour\": 2}", "inst.json:1:", "colour");
  expectError("[1]", "inst.json:1:", "object");
}
