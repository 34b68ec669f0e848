#pragma once
// Kovar window distance (LMA_SPEC §9): the residual of the best rotation about the vertical axis
// plus floor translation that maps one 35-frame window of 16 joints onto another, in closed form,
// and a straightforward double-precision reference over every window pair of two clips.
//
// Conventions (LMA_SPEC §9.2): T(θ, x0, z0) maps p' = (x', y', z') to
//   (x' cos θ + z' sin θ + x0,  y',  −x' sin θ + z' cos θ + z0),
// and D = min Σ ‖p − T p'‖² over θ, x0, z0 with uniform weights, p in window i of clip A and
// p' the matching point of window j of clip B. So T maps B's window onto A's.

#include <span>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/jobs/thread_pool.h"
#include "core/motion/canonical_motion.h"

namespace ks {

/// Half width of a posture window: anchor i covers frames i − 17 … i + 17 (LMA_SPEC §3.1).
inline constexpr int kWindowHalfWidth = 17;
/// Frames in a posture window.
inline constexpr int kWindowLength = 2 * kWindowHalfWidth + 1;
/// Within one clip, window pairs with |i − j| below this are not compared (LMA_SPEC C-38).
inline constexpr int kSameClipBand = 35;
/// Frame rate the posture windows are defined at.
inline constexpr double kPostureFps = 30.0;

/// First anchor frame of a clip with a full window (C-09 "valid").
inline constexpr int first_anchor() {
  return kWindowHalfWidth;
}
/// Number of valid anchors 17 ≤ i ≤ N − 18 of a clip of `frame_count` frames.
inline constexpr int anchor_count(int frame_count) {
  return frame_count >= kWindowLength ? frame_count - kWindowLength + 1 : 0;
}

/// The best alignment of one point cloud onto another and what remains after it.
struct WindowAlignment {
  /// Residual D = Σ ‖p − T p'‖² at the optimum, in squared metres (never negative).
  double distance = 0.0;
  /// Rotation about +y in radians, in (−π, π], as in LMA_SPEC §9.2.
  double theta = 0.0;
  /// Translation along x after the rotation, in metres.
  double x0 = 0.0;
  /// Translation along z after the rotation, in metres.
  double z0 = 0.0;
};

/// Applies T(θ, x0, z0) of `alignment` to the point `p` (maps B's coordinates into A's).
Vec3 apply_alignment(const WindowAlignment& alignment, const Vec3& p);

/// Kovar closed form for two clouds of equal size (uniform weights): the T that maps `b` onto
/// `a` and the residual. Rejects empty or differently sized clouds and non-finite points.
Result<WindowAlignment> align_point_clouds(std::span<const Vec3> a, std::span<const Vec3> b);

/// Checks that a clip can enter the posture analysis: 30 fps, at least one full window (35
/// frames), positions for every frame and role, all finite. `label` names the clip in the error.
Status validate_posture_motion(const CanonicalMotion& motion, const std::string& label);

/// The 560 points (35 frames × 16 roles, frame-major) of the window anchored at `anchor`.
/// Only valid for first_anchor() ≤ anchor < first_anchor() + anchor_count(frame_count).
std::span<const Vec3> window_points(const CanonicalMotion& motion, int anchor);

/// D and the alignment for window `i` of `a` against window `j` of `b` (anchor frame indices).
/// Rejects invalid clips and anchors without a full window.
Result<WindowAlignment> window_distance(const CanonicalMotion& a, int i, const CanonicalMotion& b,
                                        int j);

/// D and the alignment of every window pair of two clips, row-major by anchor of A.
struct WindowDistanceMatrix {
  /// Valid anchors of A (rows); row r is anchor frame first_anchor() + r.
  int rows = 0;
  /// Valid anchors of B (columns); column c is anchor frame first_anchor() + c.
  int cols = 0;
  /// D per pair, m² (NaN inside the same-clip band when the matrix compares a clip with itself).
  std::vector<double> distance;
  /// θ per pair, radians (NaN where distance is NaN).
  std::vector<double> theta;
  /// x0 per pair, metres (NaN where distance is NaN).
  std::vector<double> x0;
  /// z0 per pair, metres (NaN where distance is NaN).
  std::vector<double> z0;

  /// Index of the pair (row r, column c) in the arrays.
  size_t index(int r, int c) const { return static_cast<size_t>(r) * cols + c; }
};

/// Reference implementation: the closed form on the window clouds for every pair of windows, in
/// double. O(rows·cols·560): meant for tests and pairs of clips, not libraries. With `same_clip`
/// the two clips are one clip compared with itself and pairs with |i − j| < 35 are left NaN.
/// With a `pool` the rows are shared out over its threads (the result is the same).
Result<WindowDistanceMatrix> brute_force_window_distances(const CanonicalMotion& a,
                                                          const CanonicalMotion& b, bool same_clip,
                                                          ThreadPool* pool = nullptr);

}  // namespace ks
