#include "ui/clip_search.h"

#include <algorithm>
#include <cctype>

namespace ks::ui {

namespace {

bool same_letter(char a, char b) {
  return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
}

bool contains_word(std::string_view name, std::string_view word) {
  return std::search(name.begin(), name.end(), word.begin(), word.end(), same_letter) != name.end();
}

}  // namespace

bool clip_name_matches(std::string_view name, std::string_view query) {
  size_t at = 0;
  while (at < query.size()) {
    if (query[at] == ' ') {
      ++at;
      continue;
    }
    const size_t end = std::min(query.find(' ', at), query.size());
    if (!contains_word(name, query.substr(at, end - at))) return false;
    at = end;
  }
  return true;
}

}  // namespace ks::ui
