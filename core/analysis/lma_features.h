#pragma once
// The 114 LMA measurements phi1..phi114 of every valid 35-frame window of a clip, in the order
// of LMA_SPEC §5 (Aristidou et al. 2017, Table 1).
//
// Sections: options (the C-xx choices), the feature matrix, extraction, names.

#include <string>
#include <vector>

#include "core/analysis/lma_kinematics.h"
#include "core/analysis/sliding_window_stats.h"

namespace ks {

/// Number of measurements per window.
inline constexpr int kLmaFeatureCount = 114;
/// Half-width of the 35-frame window at 30 fps.
inline constexpr int kLmaHalfWindow = 17;

/// Kind of bounding volume for f19-f23 (LMA_SPEC C-22).
enum class VolumeFrame {
  /// Axis-aligned box in the heading frame of each frame (the default; yaw-invariant).
  heading,
  /// Axis-aligned box in world axes (a literal Unity Bounds; not yaw-invariant).
  world,
};

/// How the floor area f27 is measured (LMA_SPEC C-26).
enum class AreaMode {
  /// Convex hull of the pelvis ground projections (the default).
  convex_hull,
  /// Shoelace area of the closed pelvis path.
  path_polygon,
};

/// How the hand-level values phi105-107 are formed (LMA_SPEC C-25).
enum class HandLevelMode {
  /// Fractions over the 2W hand samples of both hands (the default).
  both_hands,
  /// Fractions over the W frames of the level of the higher hand.
  higher_hand,
};

/// Choices of the feature stage; every default is LMA_SPEC's.
struct LmaOptions {
  /// Choices of the per-frame stage (C-06, C-07, C-08, C-16, C-17, C-18, C-19).
  KinematicsOptions kinematics;
  /// Half-width of the window in frames (C-11). 0 means automatic: 17 at 30 fps, and
  /// round(17 fps/30) at other rates (C-04's no-resampling mode, window 2 round(17 fps/30) + 1
  /// frames, which also scales the pre-smoothing sigma by fps/30).
  int half_window = 0;
  /// Floor height y_floor in metres (C-02).
  double floor_height = 0.0;
  /// Estimate the floor per clip as the 1st percentile of the lower ankle height minus
  /// `ankle_height` instead of using `floor_height` (C-02 `auto`).
  bool auto_floor = false;
  /// Rest height of the ankle joint above the sole, for `auto_floor`, in metres.
  double ankle_height = 0.0;
  /// Divide every length by this standing height in metres, areas and volumes by its powers
  /// (C-03); 0 keeps metres.
  double body_height = 0.0;
  /// Standard deviation estimator of the window statistics (C-10).
  StdEstimator estimator = StdEstimator::population;
  /// f5 as the mean height of the two hip joints instead of the pelvis (C-12 alternative).
  bool hip_height_from_hip_joints = false;
  /// f9 as the horizontal foot distance instead of 3D (C-14 alternative).
  bool horizontal_gait = false;
  /// Deceleration threshold tau_dec of a peak, in m/s^2 (C-20).
  double deceleration_threshold = kDefaultDecelerationThreshold;
  /// phi53 as peaks per second instead of a count (C-21 alternative).
  bool peaks_per_second = false;
  /// Bounding-volume frame of f19-f23 (C-22).
  VolumeFrame volume_frame = VolumeFrame::heading;
  /// f24 as the vertical head-pelvis difference instead of the 3D distance (C-24 alternative).
  bool vertical_torso_height = false;
  /// Hand-level fractions (C-25).
  HandLevelMode hand_levels = HandLevelMode::both_hands;
  /// Floor area measure (C-26).
  AreaMode area = AreaMode::convex_hull;
  /// f28 in world axes instead of the anchor's heading frame (C-27 with C-22 `world`).
  bool world_total_volume = false;
};

/// The measurements of every valid window of one clip (C-09 "valid": anchors with a full
/// window), row-major windows x 114. Stored in double: the raw phi span eight orders of
/// magnitude (m^3 volumes to m/s^3 jerks), the CSV export and the tests want them exact, and a
/// 3,600-frame clip takes only 3.3 MB.
struct LmaFeatures {
  /// Anchor frame of each row, ascending and consecutive.
  std::vector<int> anchors;
  /// values[row * kLmaFeatureCount + k] is phi_(k+1) of that window.
  std::vector<double> values;
  /// Half-width of the windows in frames.
  int half_window = kLmaHalfWindow;
  /// Frame rate of the motion the features came from.
  double fps = 30.0;

  /// Number of windows.
  int rows() const { return static_cast<int>(anchors.size()); }
  /// The 114 measurements of row r.
  const double* row(int r) const {
    return values.data() + static_cast<size_t>(r) * kLmaFeatureCount;
  }
  /// phi_(k+1) of row r (k is 0-based).
  double at(int r, int k) const { return row(r)[k]; }
  /// Row of an anchor frame, or -1 when that frame has no valid window.
  int row_of_frame(int frame) const {
    if (anchors.empty() || frame < anchors.front() || frame > anchors.back()) return -1;
    return frame - anchors.front();
  }
};

/// The window half-width the options select for a frame rate.
int lma_half_window(const LmaOptions& options, double fps);

/// Computes phi1..phi114 for every anchor h <= i <= N - 1 - h. Fails on a motion that is too
/// short for one window, has wrong array sizes or non-finite values, or on invalid options.
Result<LmaFeatures> compute_lma_features(const CanonicalMotion& motion,
                                         const LmaOptions& options = {});

/// Same, from kinematics already computed for this motion with options.kinematics.
Result<LmaFeatures> compute_lma_features(const CanonicalMotion& motion,
                                         const LmaKinematics& kinematics,
                                         const LmaOptions& options);

/// "phi1" .. "phi114" for k = 0 .. 113.
std::string lma_feature_name(int k);

/// A short description of phi_(k+1), e.g. "f1 foot-hip distance L max".
std::string lma_feature_description(int k);

}  // namespace ks
