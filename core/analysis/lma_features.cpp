#include "core/analysis/lma_features.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>

#include "core/analysis/lma_geometry.h"

namespace ks {
namespace {

// Writes the columns of the feature matrix left to right, checking the count at the end.
struct ColumnWriter {
  LmaFeatures& out;
  int rows;
  int column = 0;

  void put(int row, double v) {
    out.values[static_cast<size_t>(row) * kLmaFeatureCount + column] = v;
  }
  void column_from(std::span<const double> per_row) {
    for (int r = 0; r < rows; ++r) put(r, per_row[r]);
    ++column;
  }
  Status stats(const std::vector<double>& series, const char* which, StdEstimator estimator,
               int window) {
    Result<SlidingStats> st = sliding_stats(series, window, estimator);
    if (!st) return st.error();
    for (const char* c = which; *c; ++c) {
      const std::vector<double>& v = *c == 'x'   ? st->max
                                     : *c == 'n' ? st->min
                                     : *c == 's' ? st->stddev
                                                 : st->mean;
      column_from(v);
    }
    return Ok{};
  }
};

double distance(const CanonicalMotion& m, int t, Role a, Role b) {
  return (m.position(t, a) - m.position(t, b)).norm();
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

Status validate_options(const LmaOptions& o) {
  if (o.half_window < 0 || o.half_window > 10000)
    return Error{"window half-width must be 0 (automatic) to 10000 frames"};
  if (!std::isfinite(o.floor_height) || !std::isfinite(o.ankle_height))
    return Error{"floor height must be finite"};
  if (!(o.body_height >= 0.0) || !std::isfinite(o.body_height))
    return Error{"body height must be 0 (off) or positive"};
  if (!std::isfinite(o.deceleration_threshold))
    return Error{"deceleration threshold must be finite"};
  if (!(o.kinematics.path_min_speed >= 0.0) || !std::isfinite(o.kinematics.path_min_speed)) {
    return Error{"path minimum speed must be a finite non-negative number"};
  }
  return Ok{};
}

// Volume joint sets (C-23).
constexpr Role kExtremities[] = {Role::head, Role::l_hand, Role::r_hand, Role::l_foot,
                                 Role::r_foot};
constexpr Role kUpper[] = {Role::pelvis,     Role::chest,      Role::neck,    Role::head,
                           Role::l_shoulder, Role::r_shoulder, Role::l_elbow, Role::r_elbow,
                           Role::l_hand,     Role::r_hand};
constexpr Role kLower[] = {Role::pelvis, Role::l_hip,  Role::r_hip, Role::l_knee,
                           Role::r_knee, Role::l_foot, Role::r_foot};
constexpr Role kLeft[] = {Role::head,   Role::neck,  Role::pelvis, Role::l_shoulder, Role::l_elbow,
                          Role::l_hand, Role::l_hip, Role::l_knee, Role::l_foot};
constexpr Role kRight[] = {Role::head,   Role::neck,  Role::pelvis, Role::r_shoulder, Role::r_elbow,
                           Role::r_hand, Role::r_hip, Role::r_knee, Role::r_foot};

std::vector<double> volume_series(const CanonicalMotion& m, const LmaKinematics& k,
                                  std::span<const Role> roles, VolumeFrame frame) {
  std::vector<double> v(m.frame_count);
  for (int t = 0; t < m.frame_count; ++t) {
    HeadingBox box(frame == VolumeFrame::heading ? k.heading[t] : 0.0);
    for (Role r : roles) box.add(m.position(t, r));
    v[t] = box.volume();
  }
  return v;
}

// What the feature groups of one clip read, and the writer they fill in order. The first
// failed statistic is kept in `status` (later ones are skipped); the groups check it before
// writing a column of their own.
struct FeatureContext {
  const CanonicalMotion& m;
  const LmaKinematics& k;
  const LmaOptions& o;
  int n, h, w, rows;
  double floor;
  ColumnWriter& out;
  Status status = Ok{};

  // v[t] = fn(t) for every frame.
  template <class Fn>
  std::vector<double> series(Fn fn) const {
    std::vector<double> v(n);
    for (int t = 0; t < n; ++t) v[t] = fn(t);
    return v;
  }
  // The norm of role r's vector in per-frame, per-role vectors d.
  std::vector<double> speed(const std::vector<Vec3>& d, Role r) const {
    return series(
        [&](int t) { return d[static_cast<size_t>(t) * kRoleCount + static_cast<int>(r)].norm(); });
  }
  // Writes the window statistics `which` of series x.
  void stats(const std::vector<double>& x, const char* which) {
    if (status) status = out.stats(x, which, o.estimator, w);
  }
};

// The floor height: the given one, or the 1st percentile of the lower foot minus the ankle.
double floor_height(const CanonicalMotion& m, const LmaOptions& o) {
  if (!o.auto_floor) return o.floor_height;
  std::vector<double> lowest(m.frame_count);
  for (int t = 0; t < m.frame_count; ++t) {
    lowest[t] = std::min(m.position(t, Role::l_foot).y(), m.position(t, Role::r_foot).y());
  }
  return percentile(std::move(lowest), 0.01) - o.ankle_height;
}

// BODY f1-f8: distances between joints and heights over the floor.
void body_features(FeatureContext& c) {
  const CanonicalMotion& m = c.m;
  const LmaKinematics& k = c.k;
  const LmaOptions& o = c.o;
  const double floor = c.floor;
  const auto f1l = c.series([&](int t) { return distance(m, t, Role::l_foot, Role::l_hip); });
  const auto f1r = c.series([&](int t) { return distance(m, t, Role::r_foot, Role::r_hip); });
  c.stats(f1l, "xnsm");
  c.stats(f1r, "xnsm");
  c.stats(c.series([&](int t) { return distance(m, t, Role::l_hand, Role::l_shoulder); }), "xnsm");
  c.stats(c.series([&](int t) { return distance(m, t, Role::r_hand, Role::r_shoulder); }), "xnsm");
  c.stats(c.series([&](int t) { return distance(m, t, Role::l_hand, Role::r_hand); }), "xnsm");
  c.stats(c.series([&](int t) { return distance(m, t, Role::l_hand, Role::head); }), "xnsm");
  c.stats(c.series([&](int t) { return distance(m, t, Role::r_hand, Role::head); }), "xnsm");
  const auto f5 = c.series([&](int t) {
    const double y = o.hip_height_from_hip_joints
                         ? 0.5 * (m.position(t, Role::l_hip).y() + m.position(t, Role::r_hip).y())
                         : m.position(t, Role::pelvis).y();
    return y - floor;
  });
  c.stats(f5, "xnsm");
  c.stats(c.series([&](int t) { return f5[t] - 0.5 * (f1l[t] + f1r[t]); }), "xnsm");
  c.stats(c.series([&](int t) { return k.centroid[t].y() - floor; }), "xnsm");
  c.stats(c.series([&](int t) { return (k.centroid[t] - m.position(t, Role::pelvis)).norm(); }),
          "xnsm");
}

// EFFORT f9-f18: gait, head angle, deceleration peaks, speeds, accelerations, jerk.
Status effort_features(FeatureContext& c) {
  const CanonicalMotion& m = c.m;
  const LmaKinematics& k = c.k;
  const LmaOptions& o = c.o;
  const int w = c.w;
  c.stats(c.series([&](int t) {
    Vec3 d = m.position(t, Role::l_foot) - m.position(t, Role::r_foot);
    if (o.horizontal_gait) d.y() = 0.0;
    return d.norm();
  }),
          "xnsm");
  c.stats(k.head_angle, "xnsm");
  if (!c.status) return c.status;
  {
    Result<std::vector<double>> peaks = sliding_sum(k.peak, w);
    if (!peaks) return peaks.error();
    if (o.peaks_per_second) {
      for (double& v : *peaks) v /= w / m.fps;
    }
    c.out.column_from(*peaks);
  }
  c.stats(c.speed(k.velocity, Role::pelvis), "xsm");
  c.stats(c.speed(k.velocity, Role::l_hand), "xsm");
  c.stats(c.speed(k.velocity, Role::r_hand), "xsm");
  c.stats(c.speed(k.velocity, Role::l_foot), "xsm");
  c.stats(c.speed(k.velocity, Role::r_foot), "xsm");
  c.stats(c.speed(k.acceleration, Role::pelvis), "xs");
  c.stats(c.speed(k.acceleration, Role::l_hand), "xs");
  c.stats(c.speed(k.acceleration, Role::r_hand), "xs");
  c.stats(c.speed(k.acceleration, Role::l_foot), "xs");
  c.stats(c.speed(k.acceleration, Role::r_foot), "xs");
  c.stats(k.jerk, "xs");
  return c.status;
}

// SHAPE f19-f25: volumes, torso height, hand levels.
Status shape_features(FeatureContext& c) {
  const CanonicalMotion& m = c.m;
  const LmaKinematics& k = c.k;
  const LmaOptions& o = c.o;
  const int w = c.w;
  c.stats(volume_series(m, k, kExtremities, o.volume_frame), "xnsm");
  c.stats(volume_series(m, k, kUpper, o.volume_frame), "xnsm");
  c.stats(volume_series(m, k, kLower, o.volume_frame), "xnsm");
  c.stats(volume_series(m, k, kLeft, o.volume_frame), "xnsm");
  c.stats(volume_series(m, k, kRight, o.volume_frame), "xnsm");
  c.stats(c.series([&](int t) {
    return o.vertical_torso_height ? m.position(t, Role::head).y() - m.position(t, Role::pelvis).y()
                                   : distance(m, t, Role::head, Role::pelvis);
  }),
          "xnsm");
  if (!c.status) return c.status;
  {
    const bool both = o.hand_levels == HandLevelMode::both_hands;
    const double samples = both ? 2.0 * w : w;
    for (HandLevel level : {HandLevel::upper, HandLevel::middle, HandLevel::low}) {
      const auto hits = c.series([&](int t) {
        if (both) return double(k.left_level[t] == level) + double(k.right_level[t] == level);
        // The higher hand has the smaller level value, since levels are ordered by height.
        return double(std::min(k.left_level[t], k.right_level[t]) == level);
      });
      Result<std::vector<double>> sum = sliding_sum(hits, w);
      if (!sum) return sum.error();
      for (double& v : *sum) v /= samples;
      c.out.column_from(*sum);
    }
  }
  return c.status;
}

// SPACE f26-f29: path length, covered area, total volume, spread about the mean position.
Status space_features(FeatureContext& c) {
  const CanonicalMotion& m = c.m;
  const LmaKinematics& k = c.k;
  const LmaOptions& o = c.o;
  const int n = c.n, w = c.w, h = c.h, rows = c.rows;
  std::vector<FloorPoint> ground(n);
  for (int t = 0; t < n; ++t)
    ground[t] = {m.position(t, Role::pelvis).x(), m.position(t, Role::pelvis).z()};
  {
    std::vector<double> segment(n - 1);
    for (int t = 0; t + 1 < n; ++t)
      segment[t] = std::hypot(ground[t + 1].x - ground[t].x, ground[t + 1].z - ground[t].z);
    Result<std::vector<double>> total = sliding_sum(segment, w - 1);
    if (!total) return total.error();
    c.out.column_from(*total);
  }
  std::vector<double> area(rows), volume(rows);
  std::array<std::vector<double>, 4> f29;
  for (auto& v : f29) v.resize(rows);
  std::vector<double> d(w);
  for (int r = 0; r < rows; ++r) {
    const std::span<const FloorPoint> path(ground.data() + r, w);
    area[r] = o.area == AreaMode::convex_hull ? convex_hull_area(path) : path_polygon_area(path);
    // C-27: one box around all joints of all window frames, in the anchor's heading frame.
    HeadingBox box(o.world_total_volume ? 0.0 : k.heading[r + h]);
    for (int t = r; t < r + w; ++t) {
      for (int j = 0; j < kRoleCount; ++j)
        box.add(m.positions[static_cast<size_t>(t) * kRoleCount + j]);
    }
    volume[r] = box.volume();
    // f29 is relative to the window's own mean ground position, so it is per window by nature.
    double mx = 0.0, mz = 0.0;
    for (const FloorPoint& p : path) mx += p.x, mz += p.z;
    mx /= w;
    mz /= w;
    double sum = 0.0;
    for (int t = 0; t < w; ++t) sum += d[t] = std::hypot(path[t].x - mx, path[t].z - mz);
    const double mean = sum / w;
    double ss = 0.0;
    for (double v : d) ss += (v - mean) * (v - mean);
    f29[0][r] = *std::max_element(d.begin(), d.end());
    f29[1][r] = *std::min_element(d.begin(), d.end());
    f29[2][r] = std::sqrt(ss / (o.estimator == StdEstimator::sample ? w - 1.0 : w));
    f29[3][r] = mean;
  }
  c.out.column_from(area);
  c.out.column_from(volume);
  for (const auto& v : f29) c.out.column_from(v);
  return c.status;
}

}  // namespace

int lma_half_window(const LmaOptions& options, double fps) {
  if (options.half_window > 0) return options.half_window;
  if (std::abs(fps - 30.0) < 1e-9) return kLmaHalfWindow;
  return std::max(1, static_cast<int>(std::lround(kLmaHalfWindow * fps / 30.0)));
}

Result<LmaFeatures> compute_lma_features(const CanonicalMotion& motion, const LmaOptions& options) {
  if (Status s = validate_options(options); !s) return s.error();
  if (Status s = validate_motion(motion, 2); !s) return s.error();
  const int h = lma_half_window(options, motion.fps);
  if (motion.frame_count < 2 * h + 1) {
    return Error{"motion has " + std::to_string(motion.frame_count) + " frames; a " +
                 std::to_string(2 * h + 1) + "-frame LMA window needs at least that many"};
  }
  KinematicsOptions ko = options.kinematics;
  // C-04 without resampling: the pre-smoothing sigma keeps its duration in seconds.
  if (options.half_window == 0) ko.smoothing_sigma *= motion.fps / 30.0;
  if (options.body_height > 0.0) {
    // C-03: lengths in standing heights; the m/s and m/s^2 thresholds then apply to the scaled
    // units.
    CanonicalMotion scaled = motion;
    for (Vec3& p : scaled.positions) p /= options.body_height;
    Result<LmaKinematics> k = compute_kinematics(scaled, ko, options.deceleration_threshold);
    if (!k) return k.error();
    return compute_lma_features(scaled, *k, options);
  }
  Result<LmaKinematics> k = compute_kinematics(motion, ko, options.deceleration_threshold);
  if (!k) return k.error();
  return compute_lma_features(motion, *k, options);
}

Result<LmaFeatures> compute_lma_features(const CanonicalMotion& m, const LmaKinematics& k,
                                         const LmaOptions& o) {
  if (Status s = validate_options(o); !s) return s.error();
  const int h = lma_half_window(o, m.fps);
  const int w = 2 * h + 1;
  if (Status s = validate_motion(m, w); !s) return s.error();
  const int n = m.frame_count;
  if (k.frame_count != n || static_cast<int>(k.heading.size()) != n ||
      k.velocity.size() != static_cast<size_t>(n) * kRoleCount) {
    return Error{"kinematics were computed for a different motion"};
  }
  const int rows = n - w + 1;
  LmaFeatures f;
  f.half_window = h;
  f.fps = m.fps;
  f.anchors.resize(rows);
  for (int r = 0; r < rows; ++r) f.anchors[r] = r + h;
  f.values.assign(static_cast<size_t>(rows) * kLmaFeatureCount, 0.0);
  ColumnWriter out{f, rows};
  FeatureContext c{m, k, o, n, h, w, rows, floor_height(m, o), out};
  body_features(c);
  if (Status s = effort_features(c); !s) return s.error();
  if (Status s = shape_features(c); !s) return s.error();
  if (Status s = space_features(c); !s) return s.error();
  if (out.column != kLmaFeatureCount) {
    return Error{"internal error: wrote " + std::to_string(out.column) + " LMA columns"};
  }
  return f;
}

}  // namespace ks
