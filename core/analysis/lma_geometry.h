#pragma once
// Small planar and box geometry used by the SHAPE and SPACE features (LMA_SPEC §4.3, §4.4).

#include <span>

#include "core/motion/math_types.h"

namespace ks {

/// A point on the floor plane (x, z).
struct FloorPoint {
  /// World x in metres.
  double x = 0.0;
  /// World z in metres.
  double z = 0.0;
};

/// Area of the 2D convex hull of the points (C-26); 0 for fewer than 3 non-collinear points.
double convex_hull_area(std::span<const FloorPoint> points);

/// Absolute shoelace area of the closed polygon through the points in order (the C-26
/// `path_polygon` alternative); self-intersecting paths partly cancel, as the formula does.
double path_polygon_area(std::span<const FloorPoint> points);

/// Axis-aligned box of a point set, grown one point at a time, in a frame rotated by -heading
/// about the vertical axis (so the facing direction maps to +z, LMA_SPEC §2.3).
struct HeadingBox {
  /// cos(heading) of the frame.
  double c = 1.0;
  /// sin(heading) of the frame.
  double s = 0.0;
  /// Lowest corner seen so far, heading-frame coordinates.
  Vec3 lo = Vec3::Constant(1e300);
  /// Highest corner seen so far, heading-frame coordinates.
  Vec3 hi = Vec3::Constant(-1e300);

  /// A box in the heading frame of angle `heading` (radians); use 0 for the world frame.
  explicit HeadingBox(double heading);
  /// Adds a world point.
  void add(const Vec3& p);
  /// Product of the three extents in m^3 (0 while empty).
  double volume() const;
};

}  // namespace ks
