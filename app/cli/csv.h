#pragma once
// Writing CSV cells: numbers in their shortest round-trip form, text quoted when it must be.

#include <charconv>
#include <cmath>
#include <string>
#include <string_view>

namespace ks::cli {

/// Appends a number in its shortest round-trip form; NaN (not computed) gives an empty cell.
template <class T>
void append_number(std::string& out, T value) {
  if (std::isnan(value)) return;
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, r.ptr);
}

/// Appends a text cell, quoted (RFC 4180) when it holds a comma, a quote or a line break.
inline void append_text(std::string& out, std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) {
    out.append(text);
    return;
  }
  out += '"';
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

}  // namespace ks::cli
