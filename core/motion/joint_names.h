#pragma once
// Words of joint names, as rigs spell them ("mixamorig:LeftUpLeg", "Hand_L", "LHipJoint"), and
// the name of a joint's left/right partner. Shared by the joint map's rules and the mirror.

#include <string>
#include <string_view>
#include <vector>

namespace ks {

/// One word of a joint name: a run of letters, as a span of the name.
struct NameWord {
  /// Index of the word's first character in the name.
  size_t start = 0;
  /// Number of characters.
  size_t size = 0;
};

/// Splits a joint name into words: runs of letters, split before a capital that follows a small
/// letter or that starts a capitalised word after capitals ("LHipJoint" is L, Hip, Joint;
/// "Hand_L" is Hand, L; "RightHandIndex1" is Right, Hand, Index).
std::vector<NameWord> name_words(std::string_view name);

/// The words of a joint name in lower case ("mixamorig:LeftUpLeg" gives mixamorig, left, up, leg).
std::vector<std::string> lower_case_words(std::string_view name);

/// The name with its side words swapped, keeping their case: Left and Right, L and R, Lft and Rgt
/// as whole words ("LeftArm" and "RightArm", "Hand_L" and "Hand_R", "LHipJoint" and
/// "RHipJoint"). Empty when the name has no side word.
std::string side_swapped_name(std::string_view name);

}  // namespace ks
