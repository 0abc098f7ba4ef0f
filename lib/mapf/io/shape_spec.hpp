#pragma once
// Shape descriptions of large agents, read and checked without any geometry library: the
// instance file's "shape" object and the command line's compact form (--shape) both become a
// ShapeSpec, whose `text` goes into Agent::shape and whose bounding radius into Agent::radius.
// geometry/shape.hpp builds the actual Shape from the same text (parseShapeSpec), so the two
// always agree; this file is the one place that parses shape descriptions.
//
// Compact form:  disc:R | box:WxH[@YAW] | polygon:X1,Y1;X2,Y2;... (2D)
//                sphere:R | box:WxHxD[@YAW] | capsule:RxL | mesh:X1,Y1,Z1;... (3D)
// Instance file: {"type": "disc", "radius": R}   {"type": "box", "size": [W, H], "yaw": A}
//                {"type": "polygon", "points": [[x, y], ...]}   {"type": "sphere", "radius": R}
//                {"type": "box", "size": [W, H, D]}   {"type": "capsule", "radius": R, "length": L}
//                {"type": "mesh", "points": [[x, y, z], ...]}
// Points are relative to the agent's reference point (its position on the graph); a box's
// yaw (radians, counter-clockwise about z) is fixed: shapes translate without rotating.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <mapf/io/json.hpp>

namespace mapf {

/// The largest size, radius, length or point coordinate of a shape: the exact geometry
/// multiplies up to four lengths (a squared cross product), whose products must stay within
/// the range of double (1e308; 3D boxes of 1e80 already gave wrong answers).
constexpr double kMaxShapeLength = 1e50;

/// A shape description that is not valid; the message says what is wrong.
struct ShapeSpecError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// The parsed members of a shape description (all optional; shapeSpec checks which ones
/// the type needs and rejects the others).
struct ShapeParams {
  std::optional<double> radius;  ///< disc, sphere, capsule
  std::optional<double> length;  ///< capsule
  std::optional<double> yaw;     ///< box (radians)
  std::vector<double> size;                  ///< box: [w, h] or [w, h, d]
  std::vector<std::vector<double>> points;  ///< polygon, mesh: [[x, y], ...] or [[x, y, z], ...]
};

/// A checked shape description.
struct ShapeSpec {
  std::string type;   ///< disc, box, polygon, sphere, capsule, mesh
  ShapeParams params;  ///< the members, checked
  int dimension = 2;  ///< 2 (disc, box [w, h], polygon) or 3
  /// The largest distance of a point of the shape from the reference point.
  double boundingRadius = 0;
  /// The compact form with every number printed exactly (as geometry's Shape::describe):
  /// equal shapes give equal text; a polygon's points are listed counter-clockwise.
  std::string text;
};

/// Checks a description (positive sizes, finite numbers up to kMaxShapeLength, a strictly
/// convex simple polygon, a mesh with volume, no member the type does not take); throws
/// ShapeSpecError.
ShapeSpec shapeSpec(const std::string& type, const ShapeParams& params);

/// The compact form, e.g. "box:0.8x0.5@0.3"; throws ShapeSpecError naming the text.
ShapeSpec parseShapeSpecText(const std::string& text);

/// The "shape" object of an instance file; errors are InputError(src.file, line of the
/// offending value, "<what>: ...").
ShapeSpec readShapeSpecJson(const json::Value& v, const json::Source& src, const std::string& what);

}  // namespace mapf
