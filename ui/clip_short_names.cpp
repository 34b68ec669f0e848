#include "ui/clip_short_names.h"

#include <algorithm>
#include <string_view>

namespace ks::ui {

namespace {

bool is_name_separator(char c) {
  return c == '_' || c == '-' || c == ' ' || c == '.' || c == '/';
}

}  // namespace

size_t common_name_prefix(std::span<const std::string> names) {
  if (names.size() < 2) return 0;
  size_t shared = names[0].size();
  for (const std::string& n : names) {
    const auto [a, b] =
        std::mismatch(names[0].begin(), names[0].begin() + shared, n.begin(), n.end());
    shared = static_cast<size_t>(a - names[0].begin());
  }
  // Back to just after the last separator inside the shared part.
  while (shared > 0 && !is_name_separator(names[0][shared - 1])) --shared;
  return shared;
}

std::vector<std::string> distinguishing_names(std::span<const std::string> names) {
  const size_t cut = common_name_prefix(names);
  std::vector<std::string> out;
  out.reserve(names.size());
  for (const std::string& n : names) out.push_back(n.size() > cut ? n.substr(cut) : n);
  return out;
}

}  // namespace ks::ui
