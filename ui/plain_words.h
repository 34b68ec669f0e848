#pragma once
// Counts in words, as the panels print them: "1 frame", "2 frames", "0 clips".

#include <cstdint>
#include <string>
#include <string_view>

namespace ks::ui {

/// `n` and the noun, with an "s" unless n is 1: count_of(1, "frame") is "1 frame".
std::string count_of(int64_t n, std::string_view noun);

}  // namespace ks::ui
