#include "ui/joint_map_fixit.h"

#include <algorithm>
#include <string_view>
#include <utility>

#include "core/base/text.h"
#include "core/motion/bvh.h"

namespace ks::ui {
namespace {

enum class Side { none, left, right };

// Words of each role, the most telling first.
const std::vector<std::string_view>& role_words(Role role) {
  static const std::array<std::vector<std::string_view>, kRoleCount> words = {{
      {"pelvis", "hips", "hip", "root"},            // pelvis
      {"chest", "spine", "torso", "thorax"},        // chest
      {"neck"},                                     // neck
      {"head", "skull"},                            // head
      {"shoulder", "clavicle", "collar", "arm"},    // l_shoulder
      {"shoulder", "clavicle", "collar", "arm"},    // r_shoulder
      {"elbow", "forearm", "lowerarm", "arm"},      // l_elbow
      {"elbow", "forearm", "lowerarm", "arm"},      // r_elbow
      {"hand", "wrist", "palm"},                    // l_hand
      {"hand", "wrist", "palm"},                    // r_hand
      {"upleg", "thigh", "hip", "femur", "leg"},    // l_hip
      {"upleg", "thigh", "hip", "femur", "leg"},    // r_hip
      {"knee", "lowerleg", "shin", "calf", "leg"},  // l_knee
      {"knee", "lowerleg", "shin", "calf", "leg"},  // r_knee
      {"foot", "ankle", "heel"},                    // l_foot
      {"foot", "ankle", "heel"},                    // r_foot
  }};
  return words[static_cast<size_t>(role)];
}

Side role_side(Role role) {
  switch (role) {
    case Role::l_shoulder:
    case Role::l_elbow:
    case Role::l_hand:
    case Role::l_hip:
    case Role::l_knee:
    case Role::l_foot:
      return Side::left;
    case Role::r_shoulder:
    case Role::r_elbow:
    case Role::r_hand:
    case Role::r_hip:
    case Role::r_knee:
    case Role::r_foot:
      return Side::right;
    default:
      return Side::none;
  }
}

// The side a joint name says, by "Left"/"Right", a separated "l"/"r" prefix or suffix
// ("L_Hand", "hand.r"), or a capital L/R before a capital ("LHand", "RThigh").
Side name_side(const std::string& name) {
  const std::string n = lower_case(name);
  if (n.find("left") != std::string::npos) return Side::left;
  if (n.find("right") != std::string::npos) return Side::right;
  auto separator = [](char c) { return c == '_' || c == '.' || c == '-' || c == ' ' || c == ':'; };
  if (n.size() >= 2 && separator(n[1])) {
    if (n[0] == 'l') return Side::left;
    if (n[0] == 'r') return Side::right;
  }
  if (n.size() >= 2 && separator(n[n.size() - 2])) {
    if (n.back() == 'l') return Side::left;
    if (n.back() == 'r') return Side::right;
  }
  if (name.size() >= 2 && std::isupper(static_cast<unsigned char>(name[1]))) {
    if (name[0] == 'L') return Side::left;
    if (name[0] == 'R') return Side::right;
  }
  return Side::none;
}

}  // namespace

JointMapFix joint_map_fix(const std::string& path, Skeleton skeleton,
                          const JointMapOverrides& overrides) {
  JointMapFix fix;
  fix.path = path;
  // Overrides naming joints the skeleton lacks are dropped rather than failing: the editor is
  // where they get corrected.
  JointMapOverrides usable;
  for (const auto& [role, name] : overrides.joints) {
    if (skeleton.find(name) >= 0) usable.joints[role] = name;
  }
  fix.guessed = guess_joint_map(skeleton, usable);
  fix.chosen = fix.guessed.joint;
  fix.skeleton = std::move(skeleton);
  return fix;
}

Result<JointMapFix> make_joint_map_fix(const std::string& path,
                                       const JointMapOverrides& overrides) {
  Result<BvhData> data = read_bvh(path);
  if (!data) return data.error();
  return joint_map_fix(path, std::move(data->skeleton), overrides);
}

std::vector<Role> missing_roles(const std::array<int, kRoleCount>& joints) {
  std::vector<Role> out;
  for (int r = 0; r < kRoleCount; ++r) {
    if (joints[static_cast<size_t>(r)] < 0) out.push_back(static_cast<Role>(r));
  }
  return out;
}

std::vector<Role> duplicate_roles(const std::array<int, kRoleCount>& joints) {
  std::vector<Role> out;
  for (int b = 0; b < kRoleCount; ++b) {
    if (joints[static_cast<size_t>(b)] < 0) continue;
    for (int a = 0; a < b; ++a) {
      if (joints[static_cast<size_t>(a)] == joints[static_cast<size_t>(b)]) {
        out.push_back(static_cast<Role>(b));
        break;
      }
    }
  }
  return out;
}

double role_name_similarity(const std::string& joint_name, Role role) {
  const Side want = role_side(role);
  const Side have = name_side(joint_name);
  if (want != Side::none && have != Side::none && want != have) return 0.0;
  const std::string n = lower_case(joint_name);
  const std::vector<std::string_view>& words = role_words(role);
  double word = 0.0;
  for (size_t i = 0; i < words.size(); ++i) {
    if (n.find(words[i]) != std::string::npos) {
      // The first word counts most; later, vaguer words ("arm", "leg") less.
      word = 1.0 - 0.15 * static_cast<double>(i);
      break;
    }
  }
  // A sided role wants a sided name; an unsided role prefers an unsided one.
  double side = 0.0;
  if (want != Side::none) {
    side = have == want ? 1.0 : 0.3;
  } else {
    side = have == Side::none ? 1.0 : 0.5;
  }
  return std::clamp(0.75 * word + 0.25 * side * (word > 0.0 ? 1.0 : 0.4), 0.0, 1.0);
}

std::vector<int> candidate_joints(const Skeleton& skeleton, Role role) {
  std::vector<std::pair<double, int>> scored;
  for (int j = 0; j < static_cast<int>(skeleton.joints.size()); ++j) {
    scored.emplace_back(role_name_similarity(skeleton.joints[static_cast<size_t>(j)].name, role),
                        j);
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<int> out;
  for (const auto& [score, j] : scored) out.push_back(j);
  return out;
}

bool joint_map_fix_ready(const JointMapFix& fix) {
  return missing_roles(fix.chosen).empty() && duplicate_roles(fix.chosen).empty();
}

JointMapOverrides joint_map_fix_overrides(const JointMapFix& fix) {
  const JointMap automatic = guess_joint_map(fix.skeleton);
  const int joint_count = static_cast<int>(fix.skeleton.joints.size());
  JointMapOverrides out;
  for (int r = 0; r < kRoleCount; ++r) {
    const int j = fix.chosen[static_cast<size_t>(r)];
    if (j < 0 || j >= joint_count || j == automatic.joint[static_cast<size_t>(r)]) continue;
    out.joints[static_cast<Role>(r)] = fix.skeleton.joints[static_cast<size_t>(j)].name;
  }
  // The rules derive some roles from others (an elbow is the hand's parent), so an override can
  // move a role the user left alone; then every pick is written out.
  const JointMap with = guess_joint_map(fix.skeleton, out);
  for (int r = 0; r < kRoleCount; ++r) {
    const int j = fix.chosen[static_cast<size_t>(r)];
    if (j >= 0 && j < joint_count && with.joint[static_cast<size_t>(r)] != j) {
      for (int s = 0; s < kRoleCount; ++s) {
        const int js = fix.chosen[static_cast<size_t>(s)];
        if (js >= 0 && js < joint_count) {
          out.joints[static_cast<Role>(s)] = fix.skeleton.joints[static_cast<size_t>(js)].name;
        }
      }
      break;
    }
  }
  return out;
}

bool joint_map_fixable(const std::string& path) {
  Result<BvhData> data = read_bvh(path);
  return data.ok() && !data->skeleton.joints.empty() && !guess_joint_map(data->skeleton).complete();
}

}  // namespace ks::ui
