#pragma once
// Canonical joint map: the 16 joint roles every analysis uses (LMA_SPEC §1.1), found from the
// skeleton's joint names and structure, with optional user overrides.

#include <array>
#include <map>
#include <string>

#include "core/base/result.h"
#include "core/motion/skeleton.h"

namespace ks {

/// The 16 canonical roles, in the order of LMA_SPEC §1.1 (analysis arrays use this order).
enum class Role : int {
  pelvis,
  chest,
  neck,
  head,
  l_shoulder,
  r_shoulder,
  l_elbow,
  r_elbow,
  l_hand,
  r_hand,
  l_hip,
  r_hip,
  l_knee,
  r_knee,
  l_foot,
  r_foot,
};
inline constexpr int kRoleCount = 16;

/// The role's name as used in files and JSON ("pelvis", "l_hand", ...).
const char* role_name(Role role);
/// Parses a role name; returns false if unknown.
bool parse_role(const std::string& name, Role& out);

/// Joint index for every role (-1 where not found).
struct JointMap {
  /// joint[role] is an index into Skeleton::joints, or -1.
  std::array<int, kRoleCount> joint;
  JointMap() { joint.fill(-1); }

  int operator[](Role r) const { return joint[static_cast<int>(r)]; }
  /// True when every role has a joint.
  bool complete() const;
};

/// User corrections: role name -> joint name, applied on top of the automatic rules.
struct JointMapOverrides {
  /// Role -> exact joint name.
  std::map<Role, std::string> joints;
};

/// Reads overrides from JSON text of the form {"l_hand": "LeftWrist", ...}.
Result<JointMapOverrides> parse_joint_map_overrides(const std::string& json_text,
                                                    const std::string& file_name);
/// Reads an overrides file from disk.
Result<JointMapOverrides> read_joint_map_overrides(const std::string& path);

/// Finds the roles that the name and structure rules can find; missing ones stay -1.
/// Rules: hands ("hand"/"wrist"), feet ("foot"/"ankle") and head by name, the shallowest match
/// per side; elbow and shoulder are the hand's parent and grandparent, knee and hip the foot's
/// (twist/roll helpers skipped); pelvis is where the two legs meet; neck is the shallowest
/// "neck" above the head; chest is the neck's parent.
JointMap guess_joint_map(const Skeleton& skeleton, const JointMapOverrides& overrides = {});

/// Like guess_joint_map, but an Error listing every role that could not be found.
Result<JointMap> map_joints(const Skeleton& skeleton, const JointMapOverrides& overrides = {});

}  // namespace ks
