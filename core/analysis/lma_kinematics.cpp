#include "core/analysis/lma_kinematics.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace ks {
namespace {

constexpr int kPelvis = static_cast<int>(Role::pelvis);
constexpr double kTiny = 1e-12;

int role_index(Role r) {
  return static_cast<int>(r);
}

Vec3 horizontal_unit_or_zero(const Vec3& v) {
  Vec3 h(v.x(), 0.0, v.z());
  const double n = h.norm();
  return n > kTiny ? Vec3(h / n) : Vec3::Zero();
}

// Horizontal part of up x d for up = +y, normalised; zero when d is vertical or tiny.
Vec3 facing_from_right_vector(const Vec3& d) {
  return horizontal_unit_or_zero(Vec3(d.z(), 0.0, -d.x()));
}

// Replaces zero (undefined) directions by the nearest earlier defined one, leading ones by the
// first defined one, and everything by +z when no frame defines a direction.
void fill_undefined_directions(std::vector<Vec3>& dirs) {
  int first = -1;
  for (size_t t = 0; t < dirs.size(); ++t) {
    if (dirs[t].squaredNorm() > 0.5) {
      first = static_cast<int>(t);
      break;
    }
  }
  const Vec3 fallback = first >= 0 ? dirs[first] : Vec3(0.0, 0.0, 1.0);
  Vec3 last = fallback;
  for (Vec3& d : dirs) {
    if (d.squaredNorm() > 0.5) {
      last = d;
    } else {
      d = last;
    }
  }
}

Vec3 signed_axis(int index) {
  Vec3 a = Vec3::Zero();
  a[index % 3] = index < 3 ? 1.0 : -1.0;
  return a;
}

// The signed principal axis (+x,+y,+z,-x,-y,-z) of a joint's local frame whose world image,
// summed over the clip, points most along the reference horizontal directions. The unnormalised
// dot product is used on purpose: an axis that points mostly up has a short, noisy horizontal
// part and must not win by normalisation.
int best_signed_axis(const std::vector<Quat>& rotations, const std::vector<Vec3>& reference) {
  int best = 2;
  double best_score = -1e300;
  for (int a = 0; a < 6; ++a) {
    const Vec3 axis = signed_axis(a);
    double score = 0.0;
    for (size_t t = 0; t < rotations.size(); ++t) score += (rotations[t] * axis).dot(reference[t]);
    if (score > best_score) {
      best_score = score;
      best = a;
    }
  }
  return best;
}

}  // namespace

Status validate_motion(const CanonicalMotion& m, int min_frames) {
  if (m.frame_count < min_frames) {
    return Error{"motion has " + std::to_string(m.frame_count) +
                 " frames; the analysis needs at least " + std::to_string(min_frames)};
  }
  if (!(m.fps > 0.0) || !std::isfinite(m.fps)) {
    return Error{"motion frame rate " + std::to_string(m.fps) + " is not a positive number"};
  }
  const size_t n = static_cast<size_t>(m.frame_count);
  if (m.positions.size() != n * kRoleCount) {
    return Error{"motion has " + std::to_string(m.positions.size()) +
                 " joint positions; expected " + std::to_string(n * kRoleCount) +
                 " (16 per frame)"};
  }
  if (!m.head_rotations.empty() && m.head_rotations.size() != n) {
    return Error{"motion has " + std::to_string(m.head_rotations.size()) +
                 " head rotations; expected none or one per frame"};
  }
  if (!m.pelvis_rotations.empty() && m.pelvis_rotations.size() != n) {
    return Error{"motion has " + std::to_string(m.pelvis_rotations.size()) +
                 " pelvis rotations; expected none or one per frame"};
  }
  for (size_t k = 0; k < m.positions.size(); ++k) {
    if (!m.positions[k].allFinite()) {
      return Error{"joint position of frame " + std::to_string(k / kRoleCount) + ", role " +
                   std::to_string(k % kRoleCount) + " is not finite"};
    }
  }
  for (const auto* rots : {&m.head_rotations, &m.pelvis_rotations}) {
    for (size_t t = 0; t < rots->size(); ++t) {
      if (!(*rots)[t].coeffs().allFinite() || (*rots)[t].norm() < 1e-6) {
        return Error{"rotation of frame " + std::to_string(t) + " is not a finite rotation"};
      }
    }
  }
  return Ok{};
}

std::vector<Vec3> gradient(const std::vector<Vec3>& x, int stride, double fps) {
  const int n = static_cast<int>(x.size()) / stride;
  std::vector<Vec3> g(x.size(), Vec3::Zero());
  if (n < 2) return g;
  auto at = [&](int t, int r) -> const Vec3& { return x[static_cast<size_t>(t) * stride + r]; };
  for (int r = 0; r < stride; ++r) {
    g[r] = (at(1, r) - at(0, r)) * fps;
    g[static_cast<size_t>(n - 1) * stride + r] = (at(n - 1, r) - at(n - 2, r)) * fps;
    for (int t = 1; t < n - 1; ++t) {
      g[static_cast<size_t>(t) * stride + r] = (at(t + 1, r) - at(t - 1, r)) * (0.5 * fps);
    }
  }
  return g;
}

std::vector<Vec3> smooth_point_reflected(const std::vector<Vec3>& x, int stride, double sigma) {
  const int n = static_cast<int>(x.size()) / stride;
  if (!(sigma > 0.0) || n < 2) return x;
  const int radius = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<double> w(2 * radius + 1);
  double total = 0.0;
  for (int k = -radius; k <= radius; ++k)
    total += w[k + radius] = std::exp(-0.5 * k * k / (sigma * sigma));
  for (double& v : w) v /= total;
  auto at = [&](int t, int r) -> const Vec3& { return x[static_cast<size_t>(t) * stride + r]; };
  // Point reflection about an end; a clip shorter than the kernel reflects into itself again,
  // so the mirrored index is clamped rather than read out of range.
  auto value = [&](int t, int r) -> Vec3 {
    if (t < 0) return 2.0 * at(0, r) - at(std::min(-t, n - 1), r);
    if (t > n - 1) return 2.0 * at(n - 1, r) - at(std::max(2 * (n - 1) - t, 0), r);
    return at(t, r);
  };
  std::vector<Vec3> out(x.size());
  for (int t = 0; t < n; ++t) {
    for (int r = 0; r < stride; ++r) {
      Vec3 s = Vec3::Zero();
      for (int k = -radius; k <= radius; ++k) s += w[k + radius] * value(t + k, r);
      out[static_cast<size_t>(t) * stride + r] = s;
    }
  }
  return out;
}

namespace {

// Derivatives (C-05) of raw and, where C-06 asks for it, pre-smoothed positions: k's velocity
// and acceleration, and the smoothed velocity and jerk the peaks and jerk read.
void derivatives(const CanonicalMotion& m, const KinematicsOptions& o, LmaKinematics& k,
                 std::vector<Vec3>& v_smooth, std::vector<Vec3>& j_smooth) {
  const double fps = m.fps;
  const bool any_smoothing = o.smoothing != PreSmoothing::none;
  const std::vector<Vec3> smoothed =
      any_smoothing ? smooth_point_reflected(m.positions, kRoleCount, o.smoothing_sigma)
                    : m.positions;
  v_smooth = gradient(smoothed, kRoleCount, fps);
  const std::vector<Vec3> a_smooth = gradient(v_smooth, kRoleCount, fps);
  j_smooth = gradient(a_smooth, kRoleCount, fps);
  if (o.smoothing == PreSmoothing::all) {
    k.velocity = v_smooth;
    k.acceleration = a_smooth;
  } else {
    k.velocity = gradient(m.positions, kRoleCount, fps);
    k.acceleration = gradient(k.velocity, kRoleCount, fps);
  }
}

// Deceleration peaks (C-20), detected once on the whole clip; the end frames never count.
void deceleration_peaks(const std::vector<Vec3>& v_smooth, double fps, double threshold,
                        LmaKinematics& k) {
  const int n = k.frame_count;
  k.peak_speed.resize(n);
  for (int t = 0; t < n; ++t)
    k.peak_speed[t] = v_smooth[static_cast<size_t>(t) * kRoleCount + kPelvis].norm();
  k.deceleration.resize(n);
  for (int t = 0; t < n; ++t) {
    const int lo = std::max(t - 1, 0), hi = std::min(t + 1, n - 1);
    k.deceleration[t] = -(k.peak_speed[hi] - k.peak_speed[lo]) / (hi - lo) * fps;
  }
  k.peak.assign(n, 0.0);
  for (int t = 1; t + 1 < n; ++t) {
    const double d = k.deceleration[t];
    if (d > threshold && d > k.deceleration[t - 1] && d >= k.deceleration[t + 1]) {
      k.peak[t] = 1.0;
    }
  }
}

// Jerk (C-16), then the root-relative limb velocities (C-17 alternative), which come after the
// jerk because it stays world.
void jerk_and_relative_velocity(const std::vector<Vec3>& j_smooth, const KinematicsOptions& o,
                                LmaKinematics& k) {
  const int n = k.frame_count;
  k.jerk.resize(n);
  const Role jerk_roles[] = {Role::pelvis, Role::l_hand, Role::r_hand, Role::l_foot, Role::r_foot};
  const int jerk_count = o.jerk == JerkSource::pelvis ? 1 : 5;
  for (int t = 0; t < n; ++t) {
    double s = 0.0;
    for (int r = 0; r < jerk_count; ++r) {
      s += j_smooth[static_cast<size_t>(t) * kRoleCount + role_index(jerk_roles[r])].norm();
    }
    k.jerk[t] = s / jerk_count;
  }
  if (o.root_relative_velocity) {
    for (int t = 0; t < n; ++t) {
      const size_t base = static_cast<size_t>(t) * kRoleCount;
      const Vec3 vp = k.velocity[base + kPelvis], ap = k.acceleration[base + kPelvis];
      for (int r = 1; r < kRoleCount; ++r) {
        k.velocity[base + r] -= vp;
        k.acceleration[base + r] -= ap;
      }
    }
  }
}

// Centroid (C-07).
void centroids(const CanonicalMotion& m, const KinematicsOptions& o, LmaKinematics& k) {
  const int n = k.frame_count;
  k.centroid.resize(n);
  for (int t = 0; t < n; ++t) {
    Vec3 c = Vec3::Zero();
    if (o.centroid == CentroidJoints::all) {
      for (int r = 0; r < kRoleCount; ++r)
        c += m.positions[static_cast<size_t>(t) * kRoleCount + r];
      c /= kRoleCount;
    } else {
      c = (m.position(t, Role::l_shoulder) + m.position(t, Role::r_shoulder) +
           m.position(t, Role::l_hip) + m.position(t, Role::r_hip)) /
          4.0;
    }
    k.centroid[t] = c;
  }
}

// Heading (C-08): the hip line, or the pelvis rotation's best axis. Returns the hip line's
// forward, which the head's axis is always chosen against (f10), whatever C-08 picks.
std::vector<Vec3> headings(const CanonicalMotion& m, const KinematicsOptions& o, LmaKinematics& k) {
  const int n = k.frame_count;
  k.forward.resize(n);
  for (int t = 0; t < n; ++t) {
    k.forward[t] =
        facing_from_right_vector(m.position(t, Role::r_hip) - m.position(t, Role::l_hip));
  }
  fill_undefined_directions(k.forward);
  const std::vector<Vec3> hip_forward = k.forward;
  if (o.heading == HeadingSource::pelvis_rotation && !m.pelvis_rotations.empty()) {
    const Vec3 axis = signed_axis(best_signed_axis(m.pelvis_rotations, k.forward));
    std::vector<Vec3> rot_forward(n);
    for (int t = 0; t < n; ++t) {
      rot_forward[t] = horizontal_unit_or_zero(m.pelvis_rotations[t] * axis);
      if (rot_forward[t].squaredNorm() < 0.5) rot_forward[t] = k.forward[t];
    }
    k.forward = std::move(rot_forward);
  }
  k.heading.resize(n);
  for (int t = 0; t < n; ++t) k.heading[t] = std::atan2(k.forward[t].x(), k.forward[t].z());
  return hip_forward;
}

// Head facing (f10): the signed principal axis of the head's local frame that best matches the
// pelvis forward; without rotations, the shoulder line.
void head_facing(const CanonicalMotion& m, const KinematicsOptions& o,
                 const std::vector<Vec3>& hip_forward, LmaKinematics& k) {
  const int n = k.frame_count;
  k.head_forward.resize(n);
  if (!m.head_rotations.empty()) {
    k.head_axis = best_signed_axis(m.head_rotations, hip_forward);
    const Vec3 axis = signed_axis(k.head_axis);
    for (int t = 0; t < n; ++t) {
      const Vec3 world = m.head_rotations[t].normalized() * axis;
      Vec3 h = o.head_angle_3d ? Vec3(world.normalized()) : horizontal_unit_or_zero(world);
      // A head looking straight up or down has no yaw; judge it by the pelvis facing.
      if (h.squaredNorm() < 0.5) h = k.forward[t];
      k.head_forward[t] = h;
    }
  } else {
    k.head_axis = -1;
    for (int t = 0; t < n; ++t) {
      Vec3 h = facing_from_right_vector(m.position(t, Role::r_shoulder) -
                                        m.position(t, Role::l_shoulder));
      if (h.squaredNorm() < 0.5) h = k.forward[t];
      k.head_forward[t] = h;
    }
  }
}

// Body path (C-18) and head angle, and hand levels (f25) in world vertical (the floor height
// cancels).
void path_and_levels(const CanonicalMotion& m, const KinematicsOptions& o, LmaKinematics& k) {
  const int n = k.frame_count;
  k.path.resize(n);
  k.head_angle.resize(n);
  for (int t = 0; t < n; ++t) {
    const Vec3& v = k.velocity[static_cast<size_t>(t) * kRoleCount + kPelvis];
    const Vec3 vh(v.x(), 0.0, v.z());
    k.path[t] =
        vh.norm() >= o.path_min_speed && vh.norm() > kTiny ? Vec3(vh.normalized()) : k.forward[t];
    k.head_angle[t] = std::acos(std::clamp(k.head_forward[t].dot(k.path[t]), -1.0, 1.0));
  }
  k.left_level.resize(n);
  k.right_level.resize(n);
  for (int t = 0; t < n; ++t) {
    const double head = m.position(t, Role::head).y(), chest = m.position(t, Role::chest).y();
    auto level = [&](double y) {
      return y > head ? HandLevel::upper : (y >= chest ? HandLevel::middle : HandLevel::low);
    };
    k.left_level[t] = level(m.position(t, Role::l_hand).y());
    k.right_level[t] = level(m.position(t, Role::r_hand).y());
  }
}

}  // namespace

Result<LmaKinematics> compute_kinematics(const CanonicalMotion& m, const KinematicsOptions& o,
                                         double deceleration_threshold) {
  if (Status s = validate_motion(m, 2); !s) return s.error();
  if (!(o.smoothing_sigma >= 0.0) || !std::isfinite(o.smoothing_sigma) ||
      o.smoothing_sigma > 100.0) {
    return Error{"pre-smoothing sigma must be between 0 and 100 frames"};
  }
  if (!(o.path_min_speed >= 0.0) || !std::isfinite(o.path_min_speed)) {
    return Error{"path minimum speed must be a finite non-negative number"};
  }
  LmaKinematics k;
  k.frame_count = m.frame_count;
  k.fps = m.fps;
  std::vector<Vec3> v_smooth, j_smooth;
  derivatives(m, o, k, v_smooth, j_smooth);
  deceleration_peaks(v_smooth, m.fps, deceleration_threshold, k);
  jerk_and_relative_velocity(j_smooth, o, k);
  centroids(m, o, k);
  const std::vector<Vec3> hip_forward = headings(m, o, k);
  head_facing(m, o, hip_forward, k);
  path_and_levels(m, o, k);
  return k;
}

}  // namespace ks
