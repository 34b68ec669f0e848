#pragma once
// Preparation of the library posture analysis (used by posture_tiles.cpp and the tile kernel):
// all clips laid end to end as one frame sequence, per-anchor window sums in double, and per
// block of anchors the float coordinate matrices the tile GEMMs multiply.
//
// Precision: D is a small difference of large sums, so the float products must see small
// coordinates. Horizontal coordinates are centred per clip (in double) and again per block and
// clip before conversion to float (a rigid alignment does not care about a per-window
// translation, so each block may use its own origin; the origin is added back into x0/z0).
// Heights are centred by one library-wide constant (D is not invariant to vertical shifts).

#include <cstdint>
#include <span>
#include <vector>

#include "core/motion/canonical_motion.h"

namespace ks::posture_detail {

/// Number of points in one window cloud (35 frames × 16 joints), the W of the closed form.
inline constexpr double kWindowPoints = 35.0 * 16.0;

/// One block of consecutive anchors and the frames their windows (plus one halo anchor on each
/// side) touch, packed for the GEMMs.
struct PostureBlock {
  /// First anchor (global frame index) of the block.
  int64_t anchor_begin = 0;
  /// One past the last anchor of the block.
  int64_t anchor_end = 0;
  /// First packed frame (global index).
  int64_t frame_begin = 0;
  /// One past the last packed frame.
  int64_t frame_end = 0;
  /// Packed frames × 48 floats, column-major (column c starts at c · packed frames): x of the
  /// 16 joints, then z, then y, in block coordinates.
  std::vector<float> coords;
  /// 2·packed frames × 32 floats, column-major: rows [x z] of every frame, then rows [z −x], so
  /// one GEMM of coords' first 32 columns with it gives Σ xx′+zz′ and Σ xz′−zx′ side by side.
  std::vector<float> partners;
  /// Per packed frame as an anchor: window sum of x in block coordinates (0 if invalid).
  std::vector<double> sum_x;
  /// Per packed frame as an anchor: window sum of z in block coordinates (0 if invalid).
  std::vector<double> sum_z;
  /// Per packed frame: world x of the block origin used for that frame's clip.
  std::vector<double> origin_x;
  /// Per packed frame: world z of the block origin used for that frame's clip.
  std::vector<double> origin_z;
};

/// The library laid end to end.
struct PostureLibrary {
  /// Total frames over all clips.
  int64_t frame_count = 0;
  /// Clip index of every global frame.
  std::vector<int32_t> clip_of_frame;
  /// Global index of every clip's first frame, plus the total at the end.
  std::vector<int64_t> clip_begin;
  /// Per global anchor: Σ|p − p̄|² over the window (horizontal spread about the window mean plus
  /// squared heights); +inf for anchors without a valid window, so D becomes +inf there.
  std::vector<double> spread;
  /// Anchors per block (the tile side).
  int block_anchors = 0;
  /// The blocks, in anchor order.
  std::vector<PostureBlock> blocks;
};

/// Builds the layout; clips must have been validated (validate_posture_motion).
PostureLibrary prepare_posture_library(std::span<const CanonicalMotion> clips, int block_anchors);

}  // namespace ks::posture_detail
