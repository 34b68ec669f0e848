#pragma once
// Per-frame kinematics of a canonical motion, computed once per clip before windowing
// (LMA_SPEC §2): derivatives, centroid, heading, head facing and hand levels.

#include <cstdint>
#include <vector>

#include "core/base/result.h"
#include "core/motion/canonical_motion.h"

namespace ks {

/// Which derivatives use Gaussian pre-smoothed positions (LMA_SPEC C-06).
enum class PreSmoothing {
  /// No derivative is smoothed.
  none,
  /// Only the deceleration peaks (f11) and the jerk (f18) are smoothed (the default).
  peaks_and_jerk,
  /// Every velocity, acceleration and jerk is smoothed.
  all,
};

/// How the pelvis facing (heading) is found (LMA_SPEC C-08).
enum class HeadingSource {
  /// Horizontal part of up x (r_hip - l_hip) (the default).
  hip_line,
  /// The pelvis world rotation applied to its signed principal axis that best matches the hip
  /// line over the clip; falls back to the hip line when rotations are absent.
  pelvis_rotation,
};

/// Which points the centroid averages (LMA_SPEC C-07).
enum class CentroidJoints {
  /// All 16 canonical joints (the default).
  all,
  /// The two shoulders and the two hips.
  torso,
};

/// Which joint the jerk (f18) describes (LMA_SPEC C-16).
enum class JerkSource {
  /// The pelvis (the default).
  pelvis,
  /// Mean of the jerk magnitudes of pelvis, both hands and both feet.
  end_effectors,
};

/// Choices of the per-frame stage, defaults as in LMA_SPEC.
struct KinematicsOptions {
  /// Which derivatives use pre-smoothed positions (C-06).
  PreSmoothing smoothing = PreSmoothing::peaks_and_jerk;
  /// Gaussian sigma of the pre-smoothing in frames (C-06); taps reach +-ceil(3 sigma).
  double smoothing_sigma = 1.0;
  /// How the heading is found (C-08).
  HeadingSource heading = HeadingSource::hip_line;
  /// Which joints the centroid averages (C-07).
  CentroidJoints centroid = CentroidJoints::all;
  /// Which joint the jerk describes (C-16).
  JerkSource jerk = JerkSource::pelvis;
  /// Hand and foot velocities relative to the pelvis instead of world (C-17, off by default).
  bool root_relative_velocity = false;
  /// Horizontal pelvis speed below which the body path falls back to the pelvis facing (C-18).
  double path_min_speed = 0.1;
  /// Head angle in 3D (including head pitch) instead of yaw only (C-19, off by default).
  bool head_angle_3d = false;
};

/// Hand level of one frame (LMA_SPEC f25).
enum class HandLevel : std::uint8_t {
  /// Above the head.
  upper = 0,
  /// Between chest and head, inclusive.
  middle = 1,
  /// Below the chest.
  low = 2,
};

/// Per-frame kinematics of one clip; every array has one entry per frame unless noted.
struct LmaKinematics {
  /// Number of frames.
  int frame_count = 0;
  /// Frames per second the derivatives were scaled by.
  double fps = 30.0;
  /// Velocity of every role in m/s, [frame * kRoleCount + role] (smoothed only under
  /// PreSmoothing::all; hands and feet relative to the pelvis under root_relative_velocity).
  std::vector<Vec3> velocity;
  /// Acceleration of every role in m/s^2, same layout and rules as `velocity`.
  std::vector<Vec3> acceleration;
  /// Pelvis speed from pre-smoothed positions (unless PreSmoothing::none), in m/s.
  std::vector<double> peak_speed;
  /// Deceleration -d|v|/dt of `peak_speed`, in m/s^2.
  std::vector<double> deceleration;
  /// 1 where a deceleration peak was detected (C-20), else 0.
  std::vector<double> peak;
  /// Jerk magnitude of the jerk source (C-16), in m/s^3.
  std::vector<double> jerk;
  /// Centroid of the joints (C-07), world metres.
  std::vector<Vec3> centroid;
  /// Horizontal unit pelvis forward f_pel (C-08).
  std::vector<Vec3> forward;
  /// Heading angle psi = atan2(f_pel.x, f_pel.z) in radians.
  std::vector<double> heading;
  /// Unit head facing used by f10 (horizontal unless head_angle_3d).
  std::vector<Vec3> head_forward;
  /// Index of the head's local forward axis: 0..2 for +x,+y,+z, 3..5 for -x,-y,-z, or -1 when
  /// the shoulder-line fallback was used because head rotations are absent.
  int head_axis = -1;
  /// Unit body-path direction u(t) (C-18).
  std::vector<Vec3> path;
  /// Head orientation angle theta_h in radians, in [0, pi] (f10).
  std::vector<double> head_angle;
  /// Level of the left hand.
  std::vector<HandLevel> left_level;
  /// Level of the right hand.
  std::vector<HandLevel> right_level;
};

/// Deceleration threshold of a peak, in m/s^2 (C-20 default).
inline constexpr double kDefaultDecelerationThreshold = 1.0;

/// Checks that a motion can be analysed: at least `min_frames` frames, a positive finite frame
/// rate, 16 finite positions per frame, and rotation arrays that are empty or one per frame.
Status validate_motion(const CanonicalMotion& motion, int min_frames);

/// numpy.gradient with edge_order = 1 (C-05), multiplied by `fps`, of a frame-major array with
/// `stride` values per frame.
std::vector<Vec3> gradient(const std::vector<Vec3>& x, int stride, double fps);

/// Gaussian smoothing along time (C-06) of a frame-major array with `stride` values per frame;
/// past the ends the track is extended by point reflection, x[-k] = 2 x[0] - x[k], so constant
/// and linear motion stay exact.
std::vector<Vec3> smooth_point_reflected(const std::vector<Vec3>& x, int stride, double sigma);

/// Computes every per-frame quantity of LMA_SPEC §2 for a valid motion (at least 2 frames).
/// `deceleration_threshold` is C-20's tau_dec.
Result<LmaKinematics> compute_kinematics(
    const CanonicalMotion& motion, const KinematicsOptions& options = {},
    double deceleration_threshold = kDefaultDecelerationThreshold);

}  // namespace ks
