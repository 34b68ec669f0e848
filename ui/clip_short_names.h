#pragma once
// Clip names as the timeline's blocks show them: the distinguishing part, without the prefix
// every clip of the library shares ("dataset-1_" in Bandai's "dataset-1_bow_active_001"), so a
// narrow block spends its width on what tells it apart (issue 14, point 14). The full name stays
// in the block's tooltip.

#include <span>
#include <string>
#include <vector>

namespace ks::ui {

/// The length of the prefix every name shares, cut back to just after its last separator ('_',
/// '-', ' ', '.', '/'), so no word is cut in half; 0 for fewer than two names.
size_t common_name_prefix(std::span<const std::string> names);

/// Each name without the common prefix (common_name_prefix); a name that would be left empty
/// keeps its full text.
std::vector<std::string> distinguishing_names(std::span<const std::string> names);

}  // namespace ks::ui
