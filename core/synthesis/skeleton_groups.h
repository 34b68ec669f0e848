#pragma once
// Which clips of a library can follow one another in one baked dance: bake_composition blends
// joint by joint, so only clips with the same joint hierarchy and frame rate can be joined. A
// library that mixes skeletons (the default CMU files: 31 and 21 joints) builds its graphs per
// group (MotionGraphBuilder::set_library's clip_group), so every dance a policy walks can be
// played and exported.

#include <cstdint>
#include <span>
#include <vector>

#include "core/motion/clip.h"

namespace ks {

/// True when two clips can be blended: same joint count and parents, same frame rate.
bool blendable(const Clip& a, const Clip& b);

/// A group number per clip, 0, 1, … in order of first appearance; clips share a number when
/// their skeletons have the same joint count and parents and their frame rates are equal.
std::vector<int32_t> skeleton_groups(std::span<const Clip> clips);

}  // namespace ks
