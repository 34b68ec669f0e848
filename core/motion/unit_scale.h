#pragma once
// Automatic length unit: metres per file unit, chosen from the skeleton's rest height.

#include "core/motion/clip.h"
#include "core/motion/joint_map.h"
#include "core/motion/skeleton.h"

namespace ks {

/// Rest height of a skeleton in file units: the summed bone lengths on the path from a foot
/// over the pelvis up to the head (independent of the rest pose's orientation). Falls back to the
/// largest root-to-joint path length when the map is incomplete. Returns 0 for a degenerate
/// skeleton.
/// With `rest_translations` (one per joint), those lengths are used instead of the OFFSETs: a
/// position channel replaces the OFFSET it covers, so frame 0's translations are the truth.
double rest_height(const Skeleton& skeleton, const JointMap& map,
                   const Vec3* rest_translations = nullptr);

/// Picks the unit that makes `height` closest to a human's foot-to-head-joint length (1.45 m):
/// metres (1), centimetres (0.01), millimetres (0.001), inches (0.0254) or the CMU unit
/// (0.0254 / 0.45). Returns 1 for a zero height.
double detect_scale(double height);

/// detect_scale of the rest height of a clip still in file units, measured on its first frame.
double automatic_scale(const Clip& clip, const JointMap& map);

}  // namespace ks
