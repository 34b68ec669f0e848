#pragma once
// Small text helpers shared by the parsers and the file lists.

#include <string>
#include <string_view>

namespace ks {

/// `s` with ASCII letters in lower case (other bytes unchanged), for case-insensitive matching.
std::string lower_case(std::string_view s);

}  // namespace ks
