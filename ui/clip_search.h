#pragma once
// The search field of a clip dropdown (issue 14, point 13): which of a library's 170 clip names
// match what the user typed.

#include <string_view>

namespace ks::ui {

/// Whether `name` contains every space-separated word of `query`, ignoring case ("bow ang"
/// matches "dataset-1_bow_angry_001"). An empty or blank query matches every name.
bool clip_name_matches(std::string_view name, std::string_view query);

}  // namespace ks::ui
