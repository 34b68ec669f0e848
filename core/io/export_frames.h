#pragma once
// Choosing what part of a clip an export writes: a frame range and an output frame rate.

#include "core/base/result.h"
#include "core/motion/clip.h"

namespace ks {

/// The frames of a clip that an export writes, and at which rate.
struct FrameSelection {
  /// First frame of the clip to write (0-based, in the clip's own frame numbering).
  int first = 0;
  /// Last frame of the clip to write, inclusive; -1 means the clip's last frame.
  int last = -1;
  /// Output frame rate; 0 keeps the clip's rate, anything else resamples (core/motion/resample.h).
  double fps = 0.0;
};

/// Checks that a clip is complete and consistent: at least one joint and one frame, a positive
/// frame rate, one translation and rotation per joint and frame, finite values, parents first.
/// `what` names the clip in the message (a file name, or "clip").
Status validate_clip(const Clip& clip, const std::string& what);

/// Returns frames `first..last` of the clip, resampled to `fps` when it is given. Errors (an
/// invalid clip, a range outside the clip, a bad rate) name `what`.
Result<Clip> select_frames(const Clip& clip, const FrameSelection& selection,
                           const std::string& what);

}  // namespace ks
