#pragma once
// Loading a clip the way every part of Kinesphere sees it: BVH -> metres, y up -> joint map
// -> resampled to 30 fps.

#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/motion/bvh.h"
#include "core/motion/clip.h"
#include "core/motion/joint_map.h"

namespace ks {

/// Which axis of the file points up.
enum class UpAxis { y, z };

/// How to load a clip.
struct LoadOptions {
  /// Metres per file unit; 0 picks it from the skeleton's rest height (unit_scale.h).
  double scale = 0.0;
  /// Up axis of the file; z-up files are rotated to y-up.
  UpAxis up = UpAxis::y;
  /// Target frame rate; 0 keeps the file's rate.
  double fps = 30.0;
  /// User corrections of the joint map.
  JointMapOverrides overrides;
  /// Parser limits.
  BvhLimits limits;
};

/// A loaded clip with what was learned while loading it.
struct LoadedClip {
  /// The clip in metres, y up, at the requested frame rate.
  Clip clip;
  /// The canonical joint map (complete, or loading fails).
  JointMap map;
  /// Frames in the file's data, before resampling.
  int source_frames = 0;
  /// Frame rate of the file.
  double source_fps = 0.0;
  /// Channels per frame in the file.
  int channel_count = 0;
  /// Non-fatal findings (e.g. header frame count disagreeing with the data).
  std::vector<std::string> warnings;
};

/// Loads one BVH file. Errors name the file (and line for parse errors).
Result<LoadedClip> load_clip(const std::string& path, const LoadOptions& options = {});

/// Expands files and folders (searched recursively for *.bvh, case-insensitive, sorted) into
/// a list of BVH paths. A missing input is reported in `errors` and skipped.
std::vector<std::string> find_bvh_files(const std::vector<std::string>& inputs,
                                        std::vector<std::string>& errors);

}  // namespace ks
