#pragma once
// Reading the text that the CLI and the tools it is checked against print.

#include <sstream>
#include <string>
#include <vector>

namespace ks::test {

/// The cells of one line of separated values.
inline std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, sep);) out.push_back(cell);
  return out;
}

/// The number on the line "label: N" of `assimp info` output, or -1 without one.
inline int assimp_count(const std::string& text, const std::string& label) {
  std::stringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(label + ":", 0) != 0) continue;
    const size_t digit = line.find_first_of("0123456789", label.size() + 1);
    return digit == std::string::npos ? -1 : std::stoi(line.substr(digit));
  }
  return -1;
}

}  // namespace ks::test
