#pragma once
// Mirrored copies of clips: the same performance with left and right swapped, as a mirror shows
// it. Choreographers perform phrases to both sides, so a library gains a second side of every
// phrase.
//
// The maths. M = I - 2 n nᵀ reflects the world in the vertical plane through the origin with
// horizontal normal n, the body's left-right axis. Joint j takes the motion of its partner σ(j)
// (left and right swapped; σ(j) = j on the midline), so that every world position becomes
// P'_j = M P_σ(j). Each joint's local frame maps onto its partner's by a fixed improper orthogonal
// matrix K_j (K_σ(j) = K_jᵀ): local rotation r'_j = K_pᵀ r_σ(j) K_j and translation
// t'_j = K_pᵀ t_σ(j), with p the parent (the root uses M in place of K_pᵀ), and the offsets
// likewise. Then world rotations are R'_j = M R_σ(j) K_j, each r'_j is a rotation, and mirroring
// twice gives the clip back (up to rounding). Rigs whose rest pose is a symmetric T-pose have
// K_j = M for every joint, that is r ↦ M r M and o ↦ M o; rigs that mirror their right side's
// joint frames (as Maya's "behaviour" mirroring does) have K_j = -I on the limbs. K_j is chosen
// per joint (see mirror_frames.h) so that the skeleton keeps its shape: the mirrored clip has the
// original's skeleton, up to the rig's own left/right asymmetry, and blends with it.
//
// Each joint keeps its name and channels, so a BVH export writes it in its own Euler order.

#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/motion/clip.h"
#include "core/motion/clip_loader.h"
#include "core/motion/joint_map.h"

namespace ks {

/// How one skeleton's clips are mirrored.
struct MirrorPlan {
  /// partner[j]: the joint whose motion joint j takes (j itself on the midline).
  std::vector<int> partner;
  /// Unit normal of the world's mirror plane (horizontal, through the origin).
  Vec3 normal = Vec3::UnitX();
  /// frame[j]: K_j, the improper orthogonal matrix from joint j's local frame to its partner's.
  std::vector<Mat3> frame;
};

/// Pairs every joint with its left/right partner: the joint map's l_/r_ roles, then names (Left
/// and Right, L and R, Lft and Rgt as words: side_swapped_name), then the children of a pair in
/// order when their names carry no side. Fails, naming the joints, when no pair is found, when
/// the pairing is asymmetric (a joint claimed by two partners, the root paired, or a pair whose
/// parents are not a pair), so that every mirrored joint keeps the hierarchy.
Result<std::vector<int>> mirror_partners(const Skeleton& skeleton, const JointMap& map);

/// Plans the mirror of a clip: its partners, the world's left-right axis n (the joint map's left
/// minus right hip, else shoulder, in the rest pose; when that axis is not horizontal, as in rigs
/// whose rest pose lies flat, in the first frame where it is; snapped to x or z within 5 degrees)
/// and each joint's frame map. Errors start with the clip's file (its name when it has none) and
/// say what cannot be mirrored.
Result<MirrorPlan> plan_mirror(const Clip& clip, const JointMap& map);

/// The mirror of `clip` by `plan` (made for this clip's skeleton), named as the clip.
Clip apply_mirror(const Clip& clip, const MirrorPlan& plan);

/// The name of a clip's mirrored copy: "NAME (mirror)".
std::string mirrored_clip_name(const std::string& name);

/// The mirrored copy of a clip: plan_mirror, apply_mirror, and the name "NAME (mirror)". The
/// path stays the source file's.
Result<Clip> mirror_clip(const Clip& clip, const JointMap& map);

/// A loaded clip's mirrored copy, with the same joint map (joints keep their names) and the
/// source's file facts and warnings.
Result<LoadedClip> mirror_loaded_clip(const LoadedClip& loaded);

}  // namespace ks
