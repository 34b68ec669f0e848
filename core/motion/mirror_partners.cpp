// Left/right partners of a skeleton's joints, for the mirror (mirror.h).

#include <utility>

#include "core/motion/joint_names.h"
#include "core/motion/mirror.h"

namespace ks {

namespace {

constexpr std::pair<Role, Role> kSidePairs[] = {
    {Role::l_shoulder, Role::r_shoulder}, {Role::l_elbow, Role::r_elbow},
    {Role::l_hand, Role::r_hand},         {Role::l_hip, Role::r_hip},
    {Role::l_knee, Role::r_knee},         {Role::l_foot, Role::r_foot}};

// Partners found so far (-1: none yet), refusing a joint claimed by two partners.
class Pairing {
 public:
  explicit Pairing(const Skeleton& s) : skeleton_(s), partner_(s.joints.size(), -1) {}

  Status pair(int a, int b, const char* by) {
    if (partner_[a] == b) return Ok{};
    for (auto [j, other] : {std::pair{a, b}, std::pair{b, a}}) {
      if (partner_[j] >= 0)
        return Error{"asymmetric pairing: '" + name(j) + "' pairs with '" + name(partner_[j]) +
                     "' and, by " + by + ", with '" + name(other) + "'"};
    }
    partner_[a] = b;
    partner_[b] = a;
    return Ok{};
  }

  // Pairs the children of a pair that have no partner yet, in order, when both have as many.
  void pair_children() {
    const int n = static_cast<int>(partner_.size());
    for (int a = 0; a < n; ++a) {
      const int b = partner_[a];
      if (b <= a) continue;
      std::vector<int> ca = free_children(a), cb = free_children(b);
      if (ca.size() != cb.size()) continue;
      for (size_t k = 0; k < ca.size(); ++k) {
        partner_[ca[k]] = cb[k];
        partner_[cb[k]] = ca[k];
      }
    }
  }

  std::vector<int> finish() {
    for (size_t j = 0; j < partner_.size(); ++j)
      if (partner_[j] < 0) partner_[j] = static_cast<int>(j);
    return partner_;
  }

  const std::string& name(int j) const { return skeleton_.joints[j].name; }

 private:
  std::vector<int> free_children(int p) const {
    std::vector<int> out;
    for (size_t j = 0; j < partner_.size(); ++j)
      if (skeleton_.joints[j].parent == p && partner_[j] < 0) out.push_back(static_cast<int>(j));
    return out;
  }

  const Skeleton& skeleton_;
  std::vector<int> partner_;
};

// The pairing must keep the hierarchy: the root stays itself and a pair's parents are a pair.
Status check_hierarchy(const Skeleton& s, const std::vector<int>& partner) {
  if (partner[0] != 0)
    return Error{"asymmetric pairing: the root '" + s.joints[0].name + "' pairs with '" +
                 s.joints[partner[0]].name + "'"};
  for (size_t j = 1; j < partner.size(); ++j) {
    const int p = s.joints[j].parent, q = s.joints[partner[j]].parent;
    if (partner[p] == q) continue;
    const std::string& self = s.joints[j].name;
    if (partner[j] == static_cast<int>(j))
      return Error{"asymmetric pairing: '" + self + "' has no partner under '" +
                   s.joints[partner[p]].name + "' to mirror '" + s.joints[p].name + "''s child"};
    return Error{"asymmetric pairing: '" + self + "' pairs with '" + s.joints[partner[j]].name +
                 "', but their parents '" + s.joints[p].name + "' and '" + s.joints[q].name +
                 "' are not a left/right pair"};
  }
  return Ok{};
}

}  // namespace

Result<std::vector<int>> mirror_partners(const Skeleton& skeleton, const JointMap& map) {
  if (Status valid = validate_skeleton(skeleton); !valid) return valid.error();
  Pairing pairing(skeleton);
  bool any = false;
  for (auto [left, right] : kSidePairs) {
    const int a = map[left], b = map[right];
    if (a < 0 || b < 0 || a == b) continue;
    if (Status s = pairing.pair(a, b, "the joint map"); !s) return s.error();
    any = true;
  }
  for (size_t j = 0; j < skeleton.joints.size(); ++j) {
    const int k = skeleton.find(side_swapped_name(skeleton.joints[j].name));
    if (k < 0 || k == static_cast<int>(j)) continue;
    if (Status s = pairing.pair(static_cast<int>(j), k, "name"); !s) return s.error();
    any = true;
  }
  if (!any)
    return Error{
        "no left/right sides found (no l_/r_ roles in the joint map, no Left/Right "
        "joint names)"};
  pairing.pair_children();
  std::vector<int> partner = pairing.finish();
  if (Status s = check_hierarchy(skeleton, partner); !s) return s.error();
  return partner;
}

}  // namespace ks
