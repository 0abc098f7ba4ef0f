#pragma once
// The geometry module of mapf: large agents with shapes (the paper's "MAPF with large
// agents"). One include for users; each header holds one idea:
//
//   shape.hpp           Shape (disc, box, polygon, sphere, box 3D, capsule, convex mesh, point),
//                       built from the descriptions of lib/io/shape_spec.hpp,
//                       makeShape / parseShapeSpec (--shape) / shapeFromJson ("shape": {...})
//   timed_pair.hpp      Motion, ShapePair::overlapInterval: the exact time interval in which two
//                       agents on straight constant-velocity motions overlap; ShapePairCache
//   conflict_kinds.hpp  vertex-vertex / edge-vertex / edge-edge, findConflict,
//                       unsafeStartTimes (CCBS), sweptVolumesIntersect
//   conflict_table.hpp  ConflictTable: which vertex/edge pairs of a roadmap can ever conflict
//                       (FCL broad phase + exact narrow phase), cached on disk
//   fcl_shape.hpp       a Shape as an FCL collision geometry (broad phase, test oracle)
//   convex_region.hpp   the rounded convex polytope behind every query (Minkowski difference)
//   convex_hull.hpp     2D and 3D convex hulls
//   shaped_validation.hpp  validateShapedPlan: the continuous validator with exact shapes
//                       (mapf validate, when an agent has a shape)
//
// Conventions (timed_pair.hpp): touching is not a collision; a collision needs penetration
// depth > 1e-9 (kOverlapTolerance); intervals are exact up to rounding.
#include <mapf/geometry/conflict_kinds.hpp>
#include <mapf/geometry/conflict_table.hpp>
#include <mapf/geometry/fcl_shape.hpp>
#include <mapf/geometry/shape.hpp>
#include <mapf/geometry/shaped_validation.hpp>
#include <mapf/geometry/timed_pair.hpp>
