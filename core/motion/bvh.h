#pragma once
// BVH (Biovision hierarchy) reading and writing.
//
// Reading accepts what real exporters write: any rotation order per joint, 3 or 6 (or
// position-only) channels on any joint, End Sites, tabs, CRLF, repeated spaces, any frame rate,
// and a header frame count that disagrees with the data lines (the data wins, with a warning).
// Anything else is an Error naming the file and line.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"
#include "core/motion/clip.h"

namespace ks {

/// Limits that keep a hostile file from exhausting the machine.
struct BvhLimits {
  /// Deepest joint nesting accepted.
  int max_depth = 64;
  /// Most joints accepted.
  int max_joints = 1024;
  /// Most frames accepted (10 hours at 120 fps).
  int max_frames = 4'320'000;
  /// Most joint samples (frames x joints) accepted: each costs 56 bytes as a clip, and joints
  /// without channels cost nothing in the file, so the file size alone does not bound memory.
  std::int64_t max_samples = 40'000'000;
  /// Largest file read from disk (the whole file is held in memory while parsing).
  std::uintmax_t max_file_bytes = std::uintmax_t{1} << 30;
};

/// A parsed BVH file: hierarchy and raw channel values, in the file's own units.
struct BvhData {
  /// The hierarchy with OFFSETs in file units.
  Skeleton skeleton;
  /// Seconds per frame, as written after "Frame Time:".
  double frame_time = 0.0;
  /// Frame count written after "Frames:" (may disagree with the data).
  int declared_frames = 0;
  /// Frames actually present in the data.
  int frame_count = 0;
  /// Channel values, frame-major: values[frame * channel_count + channel]; rotations in degrees.
  std::vector<double> values;
  /// Non-fatal findings, each a one-line message naming file and line.
  std::vector<std::string> warnings;

  /// Frames per second: 1 / frame_time, snapped to the nearest integer rate when within 1e-4
  /// relative (files write "0.0333333" for 30 fps).
  double fps() const;
};

/// Parses BVH text. `file_name` is used in messages only.
Result<BvhData> parse_bvh(std::string_view text, const std::string& file_name,
                          const BvhLimits& limits = {});

/// Reads and parses a BVH file from disk.
Result<BvhData> read_bvh(const std::string& path, const BvhLimits& limits = {});

/// Turns parsed channel values into a clip (still in file units; see clip_loader.h for metres).
Clip clip_from_bvh(const BvhData& data, const std::string& path);

/// Options for writing BVH.
struct BvhWriteOptions {
  /// File units per metre of the clip (100 writes centimetres). The clip itself is in metres.
  double units_per_metre = 1.0;
};

/// Writes a clip as BVH text. Every joint keeps its rotation order when it has three rotation
/// channels (else ZXY is used); joints whose translation changes over time get position channels.
/// Fails for an invalid skeleton (validate_skeleton) or a non-positive unit.
Result<std::string> write_bvh(const Clip& clip, const BvhWriteOptions& options = {});

/// Writes a clip to a BVH file atomically (temporary file, then rename).
Status save_bvh(const Clip& clip, const std::string& path, const BvhWriteOptions& options = {});

}  // namespace ks
