#include "core/analysis/lma_geometry.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ks {
namespace {

double cross(const FloorPoint& o, const FloorPoint& a, const FloorPoint& b) {
  return (a.x - o.x) * (b.z - o.z) - (a.z - o.z) * (b.x - o.x);
}

}  // namespace

double convex_hull_area(std::span<const FloorPoint> points) {
  if (points.size() < 3) return 0.0;
  std::vector<FloorPoint> p(points.begin(), points.end());
  std::sort(p.begin(), p.end(), [](const FloorPoint& a, const FloorPoint& b) {
    return a.x < b.x || (a.x == b.x && a.z < b.z);
  });
  // Andrew's monotone chain; collinear points are dropped (cross <= 0), so a straight path has a
  // two-point hull and an area of exactly 0.
  std::vector<FloorPoint> hull(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  if (k < 4) return 0.0;  // the closing point repeats the first one
  double area2 = 0.0;
  for (size_t i = 0; i + 1 < k; ++i) area2 += hull[i].x * hull[i + 1].z - hull[i + 1].x * hull[i].z;
  return 0.5 * std::abs(area2);
}

double path_polygon_area(std::span<const FloorPoint> points) {
  const size_t n = points.size();
  if (n < 3) return 0.0;
  double area2 = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const FloorPoint& a = points[i];
    const FloorPoint& b = points[(i + 1) % n];
    area2 += a.x * b.z - b.x * a.z;
  }
  return 0.5 * std::abs(area2);
}

HeadingBox::HeadingBox(double heading) : c(std::cos(heading)), s(std::sin(heading)) {}

void HeadingBox::add(const Vec3& p) {
  // Rotation by -psi with the R_y convention of LMA_SPEC §9.2.
  const Vec3 q(p.x() * c - p.z() * s, p.y(), p.x() * s + p.z() * c);
  lo = lo.cwiseMin(q);
  hi = hi.cwiseMax(q);
}

double HeadingBox::volume() const {
  if (!(hi.x() >= lo.x())) return 0.0;
  const Vec3 e = hi - lo;
  return e.x() * e.y() * e.z();
}

}  // namespace ks
