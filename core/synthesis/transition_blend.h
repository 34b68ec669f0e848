#pragma once
// Baking a composition into one clip (for export and the viewport): each segment is placed by
// the accumulated alignment of the transitions before it, and each cut is blended (Kovar et al.
// 2002): over the k frames after the cut, joint rotations are slerped and the root position is
// lerped from the source clip's continuation to the destination clip with the C¹ weight
// α(p) = 2((p+1)/k)³ − 3((p+1)/k)² + 1.
//
// At cut k, segment k ends at frame i of clip A and segment k + 1 starts at frame j + 1 of clip
// B. Dance frame p of the blend (p = 0 … k − 1, the first k frames of segment k + 1) mixes A's
// frame i + 1 + p, placed like segment k, with weight α(p), and B's frame j + 1 + p, placed like
// segment k + 1, with weight 1 − α(p). α(−1) = 1 continues A exactly; α(k − 1) = 0 hands over to
// B exactly, so the root never jumps or spins at a cut. The window shrinks where segment k + 1
// or clip A is shorter, so blends never overlap.

#include <cstdint>
#include <span>
#include <vector>

#include "core/base/result.h"
#include "core/motion/clip.h"
#include "core/synthesis/composition.h"

namespace ks {

/// The blend window of one cut, where it differs from the dance's.
struct CutBlend {
  /// The cut: index of its transition in the composition (0 is the first cut).
  int32_t cut = 0;
  /// Blend window of that cut in frames, in [1, 60].
  int window = 10;
  /// Whether both say the same.
  bool operator==(const CutBlend&) const = default;
};

/// How cuts are blended.
struct BlendOptions {
  /// Blend window k in frames, in [1, 60]; 1 means a plain cut (aligned, not blended).
  int window = 10;
  /// Windows of single cuts that replace `window` there (each cut at most once; a cut the dance
  /// does not have is unused).
  std::vector<CutBlend> cuts = {};

  /// The blend window of cut `cut`.
  int window_of(int32_t cut) const {
    for (const CutBlend& c : cuts)
      if (c.cut == cut) return c.window;
    return window;
  }
};

/// Checks the options: windows in [1, 60], cuts ≥ 0 and each at most once.
Status validate_blend_options(const BlendOptions& options);

/// Kovar's weight of the source motion at blend frame p of a k-frame window (1 before the
/// window, 0 from its last frame on).
double blend_weight(int p, int k);

/// A rigid motion of the floor plane: rotation about +y by `theta`, then translation (x, 0, z).
struct FloorTransform {
  /// Rotation about +y, radians.
  double theta = 0.0;
  /// Translation along x, metres.
  double x = 0.0;
  /// Translation along z, metres.
  double z = 0.0;
};

/// `p` moved by `t`: rotated about +y by θ, then translated along the floor.
Vec3 place(const FloorTransform& t, const Vec3& p);

/// The transform that places each segment: identity for the first, then the previous one
/// composed with each transition's alignment (θ, x0, z0).
std::vector<FloorTransform> segment_placements(const Composition& composition);

/// Bakes a composition into one clip at the clips' frame rate. `clips` is the library (index =
/// clip id); every clip used must have the same joint hierarchy (joint count and parents) and
/// frame rate. The result uses the first segment's skeleton and is named `name`.
Result<Clip> bake_composition(const Composition& composition, std::span<const Clip> clips,
                              const BlendOptions& options = {},
                              const std::string& name = "composition");

}  // namespace ks
