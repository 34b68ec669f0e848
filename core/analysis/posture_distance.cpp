#include "core/analysis/posture_distance.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ks {

Vec3 apply_alignment(const WindowAlignment& alignment, const Vec3& p) {
  const double c = std::cos(alignment.theta);
  const double s = std::sin(alignment.theta);
  return Vec3(p.x() * c + p.z() * s + alignment.x0, p.y(), -p.x() * s + p.z() * c + alignment.z0);
}

Result<WindowAlignment> align_point_clouds(std::span<const Vec3> a, std::span<const Vec3> b) {
  if (a.empty()) return Error{"posture alignment: the point clouds are empty"};
  if (a.size() != b.size()) {
    return Error{"posture alignment: clouds of " + std::to_string(a.size()) + " and " +
                 std::to_string(b.size()) + " points cannot be matched"};
  }
  const double n = static_cast<double>(a.size());
  double ax = 0, az = 0, bx = 0, bz = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    if (!a[k].allFinite() || !b[k].allFinite()) {
      return Error{"posture alignment: point " + std::to_string(k) + " is not finite"};
    }
    ax += a[k].x();
    az += a[k].z();
    bx += b[k].x();
    bz += b[k].z();
  }
  ax /= n;
  az /= n;
  bx /= n;
  bz /= n;

  // Sums over the clouds centred on their own horizontal means: the closed form of LMA_SPEC
  // §9.2 with the Σx̄x̄′/W corrections already applied, and no cancellation between large terms.
  double dot = 0, cross = 0, spread_a = 0, spread_b = 0, vertical = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    const double xa = a[k].x() - ax, za = a[k].z() - az;
    const double xb = b[k].x() - bx, zb = b[k].z() - bz;
    const double dy = a[k].y() - b[k].y();
    dot += xa * xb + za * zb;
    cross += xa * zb - xb * za;
    spread_a += xa * xa + za * za;
    spread_b += xb * xb + zb * zb;
    vertical += dy * dy;
  }
  WindowAlignment out;
  out.theta = std::atan2(cross, dot);
  if (out.theta <= -std::numbers::pi) out.theta += 2.0 * std::numbers::pi;
  const double c = std::cos(out.theta);
  const double s = std::sin(out.theta);
  out.x0 = ax - (bx * c + bz * s);
  out.z0 = az - (-bx * s + bz * c);
  out.distance = std::max(0.0, spread_a + spread_b + vertical - 2.0 * std::hypot(dot, cross));
  return out;
}

Status validate_posture_motion(const CanonicalMotion& motion, const std::string& label) {
  if (std::abs(motion.fps - kPostureFps) > 1e-9) {
    return Error{label + ": posture windows need 30 fps, the clip has " +
                 std::to_string(motion.fps) + " fps"};
  }
  if (motion.frame_count < kWindowLength) {
    return Error{label + ": " + std::to_string(motion.frame_count) +
                 " frames, a posture window needs at least " + std::to_string(kWindowLength)};
  }
  if (motion.positions.size() != static_cast<size_t>(motion.frame_count) * kRoleCount) {
    return Error{label + ": " + std::to_string(motion.positions.size()) + " positions for " +
                 std::to_string(motion.frame_count) + " frames of " + std::to_string(kRoleCount) +
                 " joints"};
  }
  for (size_t k = 0; k < motion.positions.size(); ++k) {
    if (!motion.positions[k].allFinite()) {
      return Error{label + ": frame " + std::to_string(k / kRoleCount) +
                   " has a non-finite joint position"};
    }
  }
  return Ok{};
}

std::span<const Vec3> window_points(const CanonicalMotion& motion, int anchor) {
  const size_t begin = static_cast<size_t>(anchor - kWindowHalfWidth) * kRoleCount;
  return std::span<const Vec3>(motion.positions.data() + begin,
                               static_cast<size_t>(kWindowLength) * kRoleCount);
}

namespace {

bool valid_anchor(const CanonicalMotion& m, int anchor) {
  return anchor >= first_anchor() && anchor < first_anchor() + anchor_count(m.frame_count);
}

}  // namespace

Result<WindowAlignment> window_distance(const CanonicalMotion& a, int i, const CanonicalMotion& b,
                                        int j) {
  if (Status s = validate_posture_motion(a, "clip A"); !s) return s.error();
  if (Status s = validate_posture_motion(b, "clip B"); !s) return s.error();
  if (!valid_anchor(a, i) || !valid_anchor(b, j)) {
    return Error{"posture window: anchor pair (" + std::to_string(i) + ", " + std::to_string(j) +
                 ") has no full 35-frame window"};
  }
  return align_point_clouds(window_points(a, i), window_points(b, j));
}

Result<WindowDistanceMatrix> brute_force_window_distances(const CanonicalMotion& a,
                                                          const CanonicalMotion& b, bool same_clip,
                                                          ThreadPool* pool) {
  if (Status s = validate_posture_motion(a, "clip A"); !s) return s.error();
  if (Status s = validate_posture_motion(b, "clip B"); !s) return s.error();
  if (same_clip && a.frame_count != b.frame_count) {
    return Error{"posture reference: a clip compared with itself must have one frame count"};
  }
  WindowDistanceMatrix m;
  m.rows = anchor_count(a.frame_count);
  m.cols = anchor_count(b.frame_count);
  const size_t cells = static_cast<size_t>(m.rows) * m.cols;
  const double nan = std::nan("");
  m.distance.assign(cells, nan);
  m.theta.assign(cells, nan);
  m.x0.assign(cells, nan);
  m.z0.assign(cells, nan);
  auto row = [&](int64_t r, int) {
    for (int c = 0; c < m.cols; ++c) {
      if (same_clip && std::abs(static_cast<int>(r) - c) < kSameClipBand) continue;
      // Both clips were validated, so the clouds are equal-sized and finite.
      const WindowAlignment w =
          align_point_clouds(window_points(a, first_anchor() + static_cast<int>(r)),
                             window_points(b, first_anchor() + c))
              .value();
      const size_t k = m.index(static_cast<int>(r), c);
      m.distance[k] = w.distance;
      m.theta[k] = w.theta;
      m.x0[k] = w.x0;
      m.z0[k] = w.z0;
    }
  };
  if (pool != nullptr) {
    pool->parallel_for(m.rows, row);
  } else {
    for (int r = 0; r < m.rows; ++r) row(r, 0);
  }
  return m;
}

}  // namespace ks
