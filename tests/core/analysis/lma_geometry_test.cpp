#include "core/analysis/lma_geometry.h"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace ks;

TEST_CASE("degenerate point sets have no area") {
  CHECK(convex_hull_area(std::vector<FloorPoint>{}) == 0.0);
  CHECK(convex_hull_area(std::vector<FloorPoint>{{0, 0}, {1, 1}}) == 0.0);
  // Collinear, repeated and unsorted.
  CHECK(convex_hull_area(std::vector<FloorPoint>{{2, 2}, {0, 0}, {1, 1}, {1, 1}, {3, 3}}) == 0.0);
  CHECK(path_polygon_area(std::vector<FloorPoint>{{0, 0}, {1, 0}}) == 0.0);
  HeadingBox empty(0.3);
  CHECK(empty.volume() == 0.0);
}

TEST_CASE("hull and shoelace areas of an L shape") {
  // L of a 2 x 2 square missing its upper-right 1 x 1 quarter: polygon area 3, hull area 3.5
  // (the hull cuts the notch with the diagonal from (2,1) to (1,2)).
  const std::vector<FloorPoint> l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  CHECK(path_polygon_area(l) == doctest::Approx(3.0));
  CHECK(convex_hull_area(l) == doctest::Approx(3.5));
  // Interior points do not change the hull.
  std::vector<FloorPoint> more = l;
  more.push_back({0.5, 0.5});
  more.push_back({1.0, 0.0});
  CHECK(convex_hull_area(more) == doctest::Approx(3.5));
}

TEST_CASE("heading box measures extents in the heading frame") {
  // A 1 x 2 x 3 box (x, y, z) rotated by 30 degrees about y keeps its volume in its own
  // heading frame; in the world frame the footprint grows to (cos30 + 3 sin30)(sin30 + 3 cos30).
  const double a = M_PI / 6;
  const Eigen::AngleAxisd r(a, Vec3::UnitY());
  HeadingBox own(a), world(0.0);
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner((i & 1) * 1.0, (i >> 1 & 1) * 2.0, (i >> 2 & 1) * 3.0);
    own.add(r * corner + Vec3(5, 0, -2));
    world.add(r * corner);
  }
  CHECK(own.volume() == doctest::Approx(6.0));
  const double fx = std::cos(a) + 3 * std::sin(a), fz = std::sin(a) + 3 * std::cos(a);
  CHECK(world.volume() == doctest::Approx(fx * 2.0 * fz));
}
