#pragma once
// The frame maps K_j of a mirror (mirror.h): for each joint, the improper orthogonal matrix that
// takes its local frame to its partner's. Rigs write joint frames in different conventions, so
// K_j is chosen per joint among the signed axis permutations of determinant -1 and the world's
// reflection M, by two tests:
// - the skeleton keeps its shape: K_j maps each child's rest translation onto the partner
//   child's (K_j t_c = t_σ(c)), and likewise the End Site; this decides most joints;
// - a limb keeps one convention: a paired joint under a paired joint pays for a K_j other than
//   its parent's (more than any rotation likeness can gain, so that an asymmetric phrase, one
//   arm waving, cannot turn the other arm's frames);
// - for what is still open (the twist of a joint with one child, joints with zero-length
//   children, where a limb leaves the midline), the mirrored local rotations look like the
//   original ones: the mean rotation of r'_j = K_pᵀ r_σ(j) K_j is nearest the mean of r_j,
//   weighted by how steady the joint is.
// Pairs take K_σ(j) = K_jᵀ and midline joints a symmetric K_j, so mirroring twice gives the clip
// back; the choice is exact over the whole tree (dynamic programming over pairs, parents first).

#include <vector>

#include "core/base/result.h"
#include "core/motion/clip.h"

namespace ks {

/// The frame map K_j of every joint of `clip` for the world reflection `world` and the partners
/// `partner` (mirror_partners). Fails, naming the pair, when no candidate maps a joint's children
/// onto its partner's children within 20 degrees (the two sides' frames are not mirror images).
Result<std::vector<Mat3>> mirror_frames(const Clip& clip, const std::vector<int>& partner,
                                        const Mat3& world);

}  // namespace ks
