#pragma once
// What the fuzz targets share. Each target is a function ks::fuzz::NAME(data, size) in
// NAME_fuzzer.cpp, which aborts on a broken promise; KS_FUZZ_ENTRY(NAME) makes it libFuzzer's
// entry point. The normal test suite compiles the same files with KS_FUZZ_TARGET_ONLY and runs
// every seed and regression file through them (tests/fuzz/fuzz_regressions_test.cpp).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ks::fuzz {

/// The fuzz targets, one for each file format the product reads.
void bvh(const std::uint8_t* data, std::size_t size);
void project(const std::uint8_t* data, std::size_t size);
void analysis_cache(const std::uint8_t* data, std::size_t size);
void plan(const std::uint8_t* data, std::size_t size);
void joint_map(const std::uint8_t* data, std::size_t size);
void label_rule(const std::uint8_t* data, std::size_t size);
void label_csv(const std::uint8_t* data, std::size_t size);
void label_distances(const std::uint8_t* data, std::size_t size);
void audio(const std::uint8_t* data, std::size_t size);

/// The fuzzer's bytes as a string.
inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// The lines of `text` (split at '\n', which is not kept).
inline std::vector<std::string> lines_of(std::string_view text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = std::min(text.find('\n', start), text.size());
    lines.emplace_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

}  // namespace ks::fuzz

#ifdef KS_FUZZ_TARGET_ONLY
#define KS_FUZZ_ENTRY(name)
#else
#define KS_FUZZ_ENTRY(name)                                                           \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    ks::fuzz::name(data, size);                                                       \
    return 0;                                                                         \
  }
#endif
