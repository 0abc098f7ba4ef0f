#pragma once
// The shape of a large agent (the paper's "MAPF with large agents"): a convex body that
// translates with the agent's reference point and never rotates (fixed orientation).
//
// 2D (in the plane z = 0): disc, rectangle (box [w, h] with a fixed yaw), convex polygon.
// 3D: sphere, box [w, h, d] (with a fixed yaw about z), capsule (axis along z), convex mesh.
// Every shape is stored as a convex core (points relative to the reference point, already
// rotated by the yaw) grown by a radius: a disc or sphere is a point grown by r, a capsule a
// segment grown by r, the others polytopes with radius 0. The timed queries work on that form.
//
// Instance files:  "shape": {"type": "disc", "radius": 0.4}
//   {"type": "box", "size": [w, h], "yaw": 0.3}      {"type": "polygon", "points": [[x, y], ...]}
//   {"type": "sphere", "radius": r}                   {"type": "box", "size": [w, h, d], "yaw": 0}
//   {"type": "capsule", "radius": r, "length": l}     {"type": "mesh", "points": [[x, y, z], ...]}
// The command line (--shape) uses the compact form of parseShapeSpec.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <mapf/io/json.hpp>
#include <mapf/io/shape_spec.hpp>
#include <mapf/geometry/vec.hpp>

namespace mapf::geometry {

/// A shape description that is not valid; the message says what is wrong. Shape
/// descriptions are parsed and checked in lib/io/shape_spec.hpp (no geometry library needed),
/// so the instance reader and the command line share the parser with this module.
using ShapeError = mapf::ShapeSpecError;
/// The already-parsed members of a shape description (lib/io/shape_spec.hpp).
using ShapeParams = mapf::ShapeParams;

/// What a Shape is (Rectangle is the 2D box, Box the 3D one).
enum class ShapeKind { Point, Disc, Rectangle, Polygon, Sphere, Box, Capsule, ConvexMesh };

/// A convex shape that translates with an agent's reference point and never rotates.
class Shape {
 public:
  /// An agent without a shape (a point) in a plan with shaped agents: it collides with a
  /// shape that it enters, never with another point (no volume; the validator's rule for two
  /// point agents, coinciding positions, stays in lib/validate).
  static Shape point(int dimension);
  /// A disc of `radius` centred at the reference point.
  static Shape disc(double radius);
  /// A width x height rectangle centred at the reference point, turned by `yaw` (radians).
  static Shape rectangle(double width, double height, double yaw = 0);
  /// A convex polygon, vertices relative to the reference point in either orientation (stored
  /// counter-clockwise); throws ShapeError if not strictly convex and simple.
  static Shape polygon(const std::vector<Vec3>& points);
  /// A sphere of `radius` centred at the reference point.
  static Shape sphere(double radius);
  /// A width x height x depth box centred at the reference point, turned by `yaw` about z.
  static Shape box(double width, double height, double depth, double yaw = 0);
  /// A capsule: the segment from (0, 0, -length/2) to (0, 0, length/2) grown by `radius`.
  static Shape capsule(double radius, double length);
  /// The convex hull of `points` (at least 4, not coplanar).
  static Shape convexMesh(const std::vector<Vec3>& points);

  ShapeKind kind() const { return kind_; }  ///< what it is
  int dimension() const;                     ///< 2 or 3
  /// "point", "disc", "box", "polygon", "sphere", "capsule", "mesh".
  const char* typeName() const;
  /// The convex core, relative to the reference point, in world orientation.
  const std::vector<Vec3>& core() const { return core_; }
  /// The radius the core is grown by (discs, spheres, capsules; 0 for polytopes).
  double roundRadius() const { return roundRadius_; }
  /// max distance of a point of the shape from the reference point.
  double boundingRadius() const;
  /// Lowest and highest corner of the shape's axis-aligned bounding box (relative).
  Vec3 aabbMin() const;
  Vec3 aabbMax() const;  ///< see aabbMin()

  // The parameters as given.
  double radius() const { return radius_; }                    ///< disc, sphere, capsule
  double length() const { return length_; }                    ///< capsule
  double yaw() const { return yaw_; }                          ///< rectangle, box
  const Vec3& size() const { return size_; }                   ///< rectangle, box
  const std::vector<Vec3>& points() const { return points_; }  ///< polygon, mesh

  /// The compact text of parseShapeSpec, with every number printed exactly:
  /// "disc:0.4", "box:0.8x0.5@0.3", "polygon:0,0;1,0;0,1" ("point:2" / "point:3" for points,
  /// which parseShapeSpec does not accept). Equal shapes give equal text.
  std::string describe() const;
  bool operator==(const Shape& o) const { return describe() == o.describe(); }  ///< same text

 private:
  Shape() = default;
  ShapeKind kind_ = ShapeKind::Disc;
  int dimension_ = 2;
  double radius_ = 0, length_ = 0, yaw_ = 0;
  Vec3 size_ = Vec3::Zero();
  std::vector<Vec3> points_;
  std::vector<Vec3> core_;
  double roundRadius_ = 0;
};

/// A shape from its type name and parsed members; throws ShapeError.
/// "radius" without a type is not handled here (the instance reader maps it to a disc).
Shape makeShape(const std::string& type, const ShapeParams& params);
/// A shape from a checked description (mapf::ShapeSpec).
Shape makeShape(const ShapeSpec& spec);

/// The command-line form: `disc:R | box:WxH | box:WxH@YAW | box:WxHxD[@YAW] | sphere:R |
/// capsule:RxL | polygon:X1,Y1;X2,Y2;... | mesh:X1,Y1,Z1;...`; throws ShapeError.
Shape parseShapeSpec(const std::string& spec);

/// The "shape" object of an instance file; errors are InputError(src.file, line, ...).
Shape shapeFromJson(const json::Value& v, const json::Source& src, const std::string& what);

}  // namespace mapf::geometry
