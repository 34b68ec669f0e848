#include "ui/plain_words.h"

namespace ks::ui {

std::string count_of(int64_t n, std::string_view noun) {
  std::string text = std::to_string(n) + " ";
  text += noun;
  if (n != 1) text += "s";
  return text;
}

}  // namespace ks::ui
