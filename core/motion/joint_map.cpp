#include "core/motion/joint_map.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "core/base/read_file.h"
#include "core/motion/joint_names.h"

namespace ks {

namespace {

constexpr const char* kRoleNames[kRoleCount] = {
    "pelvis", "chest",  "neck",  "head",  "l_shoulder", "r_shoulder", "l_elbow", "r_elbow",
    "l_hand", "r_hand", "l_hip", "r_hip", "l_knee",     "r_knee",     "l_foot",  "r_foot"};

enum class Side { none, left, right };

bool has_word(const std::vector<std::string>& w, std::initializer_list<const char*> any) {
  for (const std::string& x : w)
    for (const char* a : any)
      if (x == a) return true;
  return false;
}

Side side_of(const std::vector<std::string>& w) {
  if (has_word(w, {"left", "l", "lft"})) return Side::left;
  if (has_word(w, {"right", "r", "rgt"})) return Side::right;
  return Side::none;
}

// Twist, roll and helper joints sit between the real ones in some rigs; chains skip them.
bool is_helper(const std::vector<std::string>& w) {
  return has_word(w, {"twist", "roll", "helper", "nub", "end"});
}

struct Named {
  const Skeleton& skeleton;
  std::vector<std::vector<std::string>> w;

  explicit Named(const Skeleton& s) : skeleton(s) {
    for (const Joint& j : s.joints) w.push_back(lower_case_words(j.name));
  }

  // The shallowest joint on `side` whose name has one of `any` and is not a helper; with
  // `above` >= 0, only ancestors of that joint count.
  int shallowest(Side side, std::initializer_list<const char*> any, int above = -1) const {
    int best = -1;
    for (int j = 0; j < static_cast<int>(w.size()); ++j) {
      if (!has_word(w[j], any) || is_helper(w[j])) continue;
      if (side != Side::none && side_of(w[j]) != side) continue;
      if (above >= 0 && !is_ancestor(j, above)) continue;
      if (best < 0 || skeleton.depth(j) < skeleton.depth(best)) best = j;
    }
    return best;
  }

  // The nearest ancestor of j that is not a helper joint.
  int real_parent(int j) const {
    if (j < 0) return -1;
    int p = skeleton.joints[j].parent;
    while (p >= 0 && is_helper(w[p])) p = skeleton.joints[p].parent;
    return p;
  }

  // True when joint a lies on the path from joint j to the root (a != j).
  bool is_ancestor(int a, int j) const {
    for (int p = skeleton.joints[j].parent; p >= 0; p = skeleton.joints[p].parent)
      if (p == a) return true;
    return false;
  }
};

int common_ancestor(const Skeleton& s, int a, int b) {
  if (a < 0 || b < 0) return -1;
  std::vector<int> chain;
  for (int p = a; p >= 0; p = s.joints[p].parent) chain.push_back(p);
  for (int p = b; p >= 0; p = s.joints[p].parent)
    if (std::find(chain.begin(), chain.end(), p) != chain.end()) return p;
  return -1;
}

void set(JointMap& m, Role r, int j) {
  m.joint[static_cast<int>(r)] = j;
}

}  // namespace

const char* role_name(Role role) {
  return kRoleNames[static_cast<int>(role)];
}

bool parse_role(const std::string& name, Role& out) {
  for (int i = 0; i < kRoleCount; ++i) {
    if (name == kRoleNames[i]) {
      out = static_cast<Role>(i);
      return true;
    }
  }
  return false;
}

bool JointMap::complete() const {
  return std::all_of(joint.begin(), joint.end(), [](int j) { return j >= 0; });
}

Result<JointMapOverrides> parse_joint_map_overrides(const std::string& json_text,
                                                    const std::string& file_name) {
  nlohmann::json j = nlohmann::json::parse(json_text, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    return Error{file_name +
                 ": a joint map must be a JSON object like {\"l_hand\": \"LeftWrist\"}"};
  JointMapOverrides out;
  for (auto it = j.begin(); it != j.end(); ++it) {
    Role role;
    if (!parse_role(it.key(), role))
      return Error{file_name + ": unknown role '" + it.key() +
                   "' (roles: pelvis, chest, neck, head, "
                   "l_/r_shoulder, l_/r_elbow, l_/r_hand, l_/r_hip, l_/r_knee, l_/r_foot)"};
    if (!it.value().is_string())
      return Error{file_name + ": the joint for role '" + it.key() + "' must be a string"};
    out.joints[role] = it.value().get<std::string>();
  }
  return out;
}

Result<JointMapOverrides> read_joint_map_overrides(const std::string& path) {
  Result<std::string> text = read_file(path, 1 << 20);
  if (!text) return text.error();
  return parse_joint_map_overrides(*text, path);
}

JointMap guess_joint_map(const Skeleton& skeleton, const JointMapOverrides& overrides) {
  JointMap m;
  if (skeleton.joints.empty()) return m;
  Named n(skeleton);
  auto fixed = [&](Role r) -> int {
    auto it = overrides.joints.find(r);
    return it == overrides.joints.end() ? -2 : skeleton.find(it->second);
  };
  // Each role: the override if given, else the rule.
  auto pick = [&](Role r, auto rule) {
    int f = fixed(r);
    set(m, r, f != -2 ? f : rule());
  };

  for (Side side : {Side::left, Side::right}) {
    const bool l = side == Side::left;
    pick(l ? Role::l_hand : Role::r_hand, [&] { return n.shallowest(side, {"hand", "wrist"}); });
    pick(l ? Role::l_elbow : Role::r_elbow,
         [&] { return n.real_parent(m[l ? Role::l_hand : Role::r_hand]); });
    pick(l ? Role::l_shoulder : Role::r_shoulder,
         [&] { return n.real_parent(m[l ? Role::l_elbow : Role::r_elbow]); });
    pick(l ? Role::l_foot : Role::r_foot, [&] { return n.shallowest(side, {"foot", "ankle"}); });
    pick(l ? Role::l_knee : Role::r_knee,
         [&] { return n.real_parent(m[l ? Role::l_foot : Role::r_foot]); });
    pick(l ? Role::l_hip : Role::r_hip,
         [&] { return n.real_parent(m[l ? Role::l_knee : Role::r_knee]); });
  }
  pick(Role::pelvis, [&] { return common_ancestor(skeleton, m[Role::l_hip], m[Role::r_hip]); });
  pick(Role::head, [&] { return n.shallowest(Side::none, {"head"}); });
  pick(Role::neck, [&] {
    const int head = m[Role::head];
    if (head < 0) return -1;
    const int neck = n.shallowest(Side::none, {"neck"}, head);
    return neck >= 0 ? neck : n.real_parent(head);
  });
  pick(Role::chest, [&] { return n.real_parent(m[Role::neck]); });

  // A role may not reuse a joint already given to another (e.g. a chain too short).
  for (int a = 0; a < kRoleCount; ++a)
    for (int b = a + 1; b < kRoleCount; ++b)
      if (m.joint[a] >= 0 && m.joint[a] == m.joint[b] &&
          !overrides.joints.count(static_cast<Role>(b)))
        m.joint[b] = -1;
  return m;
}

Result<JointMap> map_joints(const Skeleton& skeleton, const JointMapOverrides& overrides) {
  for (const auto& [role, name] : overrides.joints)
    if (skeleton.find(name) < 0)
      return Error{std::string("joint map: role ") + role_name(role) + " is set to '" + name +
                   "', which is not a joint of this skeleton"};
  JointMap m = guess_joint_map(skeleton, overrides);
  if (m.complete()) return m;
  std::string missing;
  for (int r = 0; r < kRoleCount; ++r)
    if (m.joint[r] < 0) missing += (missing.empty() ? "" : ", ") + std::string(kRoleNames[r]);
  return Error{"joint map: could not find roles " + missing +
               " (set them in a joint map file, e.g. {\"l_hand\": \"LeftWrist\"})"};
}

}  // namespace ks
