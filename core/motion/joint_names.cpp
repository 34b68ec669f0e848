#include "core/motion/joint_names.h"

#include <cctype>

namespace ks {

namespace {

bool is_upper(char c) {
  return std::isupper(static_cast<unsigned char>(c)) != 0;
}

bool is_lower(char c) {
  return std::islower(static_cast<unsigned char>(c)) != 0;
}

char lower(char c) {
  return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
}

// `replacement` (lower case) in the case pattern of `word`: all capitals, capitalised or small.
std::string in_case_of(std::string_view word, std::string_view replacement) {
  std::string out(replacement);
  const bool all_upper = word.size() > 1 && is_upper(word[0]) && is_upper(word[1]);
  for (size_t i = 0; i < out.size(); ++i) {
    if (all_upper || (i == 0 && is_upper(word[0])))
      out[i] = static_cast<char>(std::toupper(static_cast<unsigned char>(out[i])));
  }
  return out;
}

// The other side's word for a lower-case side word, or empty.
std::string_view other_side(const std::string& word) {
  static constexpr std::string_view kPairs[][2] = {{"left", "right"}, {"l", "r"}, {"lft", "rgt"}};
  for (const auto& pair : kPairs) {
    if (word == pair[0]) return pair[1];
    if (word == pair[1]) return pair[0];
  }
  return {};
}

}  // namespace

std::vector<NameWord> name_words(std::string_view name) {
  std::vector<NameWord> out;
  size_t start = 0;
  bool open = false;
  auto flush = [&](size_t end) {
    if (open && end > start) out.push_back({start, end - start});
    open = false;
  };
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (!std::isalpha(static_cast<unsigned char>(c))) {
      flush(i);
      continue;
    }
    const bool next_lower = i + 1 < name.size() && is_lower(name[i + 1]);
    const bool prev_lower = i > 0 && is_lower(name[i - 1]);
    const bool prev_upper = i > 0 && is_upper(name[i - 1]);
    if (is_upper(c) && (prev_lower || (prev_upper && next_lower))) flush(i);
    if (!open) {
      start = i;
      open = true;
    }
  }
  flush(name.size());
  return out;
}

std::vector<std::string> lower_case_words(std::string_view name) {
  std::vector<std::string> out;
  for (const NameWord& w : name_words(name)) {
    std::string word(name.substr(w.start, w.size));
    for (char& c : word) c = lower(c);
    out.push_back(std::move(word));
  }
  return out;
}

std::string side_swapped_name(std::string_view name) {
  std::string out;
  size_t copied = 0;
  bool swapped = false;
  for (const NameWord& w : name_words(name)) {
    const std::string_view word = name.substr(w.start, w.size);
    std::string low(word);
    for (char& c : low) c = lower(c);
    const std::string_view other = other_side(low);
    if (other.empty()) continue;
    out.append(name.substr(copied, w.start - copied));
    out += in_case_of(word, other);
    copied = w.start + w.size;
    swapped = true;
  }
  if (!swapped) return {};
  out.append(name.substr(copied));
  return out;
}

}  // namespace ks
