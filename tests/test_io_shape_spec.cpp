// Shape descriptions in lib/ (no geometry library): the compact form, the bounding radius,
// and agreement with geometry's Shape built from the same text.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <mapf/io/shape_spec.hpp>
#include <mapf/geometry/shape.hpp>

using namespace mapf;

namespace {

std::string specError(const std::string& text) {
  try {
    parseShapeSpecText(text);
  } catch (const ShapeSpecError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(IoShapeSpec, EachTypeGivesItsDimensionBoundingRadiusAndText) {
  struct Case {
    std::string text;
    int dimension;
    double boundingRadius;
    std::string normal;  // the compact text as stored in Agent::shape
  };
  const Case cases[] = {
      {"disc:0.4", 2, 0.4, "disc:0.4"},
      {"box:0.8x0.6", 2, 0.5, "box:0.8x0.6"},
      {"box:0.8x0.6@0.3", 2, 0.5, "box:0.8x0.6@0.3"},
      {"box:0.8x0.6@0", 2, 0.5, "box:0.8x0.6"},
      {"polygon:0,0;0,1;2,0", 2, 2, "polygon:2,0;0,1;0,0"},  // clockwise: stored reversed
      {"polygon:-1,-1;1,-1;0,3", 2, 3, "polygon:-1,-1;1,-1;0,3"},
      {"sphere:1.5", 3, 1.5, "sphere:1.5"},
      {"box:2x3x6", 3, 3.5, "box:2x3x6"},
      {"capsule:0.2x1", 3, 0.7, "capsule:0.2x1"},
      {"mesh:0,0,0;1,0,0;0,1,0;0,0,2", 3, 2, "mesh:0,0,0;1,0,0;0,1,0;0,0,2"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const ShapeSpec s = parseShapeSpecText(c.text);
    EXPECT_EQ(s.dimension, c.dimension);
    EXPECT_NEAR(s.boundingRadius, c.boundingRadius, 1e-12);
    EXPECT_EQ(s.text, c.normal);
    // geometry builds the same shape from the text, with the same description and radius.
    const geometry::Shape shape = geometry::parseShapeSpec(s.text);
    EXPECT_EQ(shape.describe(), s.text);
    EXPECT_EQ(shape.dimension(), s.dimension);
    EXPECT_NEAR(shape.boundingRadius(), s.boundingRadius, 1e-12);
  }
}

TEST(IoShapeSpec, MalformedTextSaysWhatIsWrong) {
  const std::pair<std::string, std::string> cases[] = {
      {"disc", "expected TYPE:VALUES"},
      {"disc:", "is not a number"},
      {"disc:0", "disc radius must be a positive number"},
      {"box:1", "box:WxH[@YAW]"},
      {"box:1x0", "box height must be a positive number"},
      {"box:1x1@x", "\"x\" is not a number"},
      {"capsule:1", "capsule:RADIUSxLENGTH"},
      {"capsule:1x-2", "capsule length must be a number >= 0"},
      {"polygon:0,0;1,1", "at least 3 points"},
      {"polygon:0,0;1,0;1", "polygon point 2 must have 2 coordinates"},
      {"polygon:0,0;2,0;1,1;2,2;0,2", "not convex"},
      {"mesh:0,0,0;1,0,0;0,1,0", "at least 4 points"},
      {"mesh:0,0,0;1,0,0;0,1,0;1,1,0", "coplanar"},
      // Found by fuzzing: flat to rounding, which an exact test on the coordinates took for a
      // volume and geometry's hull for flat; and points whose coordinate sums overflow (now
      // refused sooner: coordinates beyond kMaxShapeLength are too large for the geometry).
      {"mesh:0,0,0;0,0,0;1,1,0;0,0,0;0.2,0x2,0.2", "coplanar"},
      {"mesh:1e308,0,0;0,1e308,0;0,0,1e308;-1e308,-1e308,-1e308", "is too large"},
      {"polygon:1e308,1e308;-1e308,1e308;0,-1e308", "is too large"},
      // Found by fuzzing: products of the coordinates overflowed, and the convexity test
      // passed in the given order and failed in the written (counter-clockwise) one.
      {"polygon:1306,1e307;-1e308,1e308;0,1e308", "is too large"},
      {"cube:1", "unknown shape type \"cube\""},
  };
  for (const auto& [text, fragment] : cases) {
    const std::string msg = specError(text);
    EXPECT_NE(msg.find(fragment), std::string::npos) << text << ": \"" << msg << "\"";
    EXPECT_EQ(msg.rfind("\"" + text + "\"", 0), 0u) << "the message names the text: " << msg;
  }
}
