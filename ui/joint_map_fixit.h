#pragma once
// The logic behind the joint-map fix-it editor, without any drawing: which of the 16 roles a
// skeleton's joint map misses, which joints are the likely picks for a role (sorted by how much
// their name looks like the role's), and the overrides the user's picks amount to. A file that
// failed to load because of its joint map is read again with core's BVH reader (no GL) to get
// its skeleton.

#include <array>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/motion/joint_map.h"
#include "core/motion/skeleton.h"

namespace ks::ui {

/// A skeleton with the joint chosen for every role, as the editor edits it.
struct JointMapFix {
  /// The file the skeleton was read from.
  std::string path;
  /// The file's skeleton.
  Skeleton skeleton;
  /// What the automatic rules find (with the overrides the file was loaded with).
  JointMap guessed;
  /// The user's current pick per role: a joint index, or -1 for none yet.
  std::array<int, kRoleCount> chosen{};
};

/// Reads the skeleton of a BVH file and the automatic map with `overrides`; chosen starts as
/// that map. Errors are the reader's (file and line).
Result<JointMapFix> make_joint_map_fix(const std::string& path,
                                       const JointMapOverrides& overrides = {});

/// The same from a skeleton in hand (`path` is used in messages only).
JointMapFix joint_map_fix(const std::string& path, Skeleton skeleton,
                          const JointMapOverrides& overrides = {});

/// Roles without a joint in `map`, in role order.
std::vector<Role> missing_roles(const std::array<int, kRoleCount>& joints);

/// Roles whose joint is also picked for an earlier role (a joint may serve one role only).
std::vector<Role> duplicate_roles(const std::array<int, kRoleCount>& joints);

/// How much a joint's name looks like a role's, in [0, 1]: words of the role ("hand", "wrist"
/// for a hand; "upleg", "thigh" for a hip) and, for a sided role, the side ("Left", "L_", "_l",
/// "LHand"); a joint of the other side scores 0.
double role_name_similarity(const std::string& joint_name, Role role);

/// Joint indices of `skeleton` sorted for a role's picker: by role_name_similarity, highest
/// first, then by joint order. Every joint is listed.
std::vector<int> candidate_joints(const Skeleton& skeleton, Role role);

/// True when every role has a joint and no joint serves two roles.
bool joint_map_fix_ready(const JointMapFix& fix);

/// The overrides the picks amount to: role → joint name for every picked role whose joint the
/// automatic rules (without overrides) would not choose. Loading the file with them gives the
/// picked map when joint_map_fix_ready.
JointMapOverrides joint_map_fix_overrides(const JointMapFix& fix);

/// True when the file at `path` can be read as BVH but its joint map is incomplete: the files
/// of the library's failed list the editor can fix.
bool joint_map_fixable(const std::string& path);

}  // namespace ks::ui
