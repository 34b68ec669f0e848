#pragma once
// Resampling a clip to a new frame rate (LMA_SPEC §1.3).

#include "core/motion/clip.h"

namespace ks {

/// Resamples to `fps` at times t_k = k / fps within the clip's duration: rotations are slerped
/// and translations lerped between the two nearest source frames. When the rate drops by more
/// than 2.5x the source is first low-passed by a Gaussian of sigma = 0.5 output frames (taps
/// +-ceil(3 sigma), ends by point reflection). A clip already at `fps` is returned unchanged.
Clip resample(const Clip& clip, double fps = 30.0);

/// Number of frames resample(clip, fps) returns (check it against a memory budget first).
int resampled_frame_count(const Clip& clip, double fps);

}  // namespace ks
