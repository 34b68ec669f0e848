#pragma once
// Reading JSON files whose every field is checked (the project file, the plan file): parsing with
// a nesting limit and a line and column on syntax errors, JSON pointers of fields (RFC 6901), and
// typed readers whose errors name the field.
//
// Sections: parsing, pointers, fields.
//
// Messages leave out the file's name (the caller puts it first) and start with the field's
// pointer: "/schedule/0/seconds: expected a number > 0, got -1"; the whole document is "/".

#include <cstdint>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <string_view>

#include "core/base/result.h"

namespace ks {

// ---- Parsing ----------------------------------------------------------------------------------

/// The deepest nesting of arrays and objects a checked file may have. nlohmann's parser recurses
/// once per level, so a deeper text is refused before it is parsed.
inline constexpr int kMaxJsonDepth = 64;

/// Parses `text`. Errors: "not valid JSON (truncated or corrupt?) at line L:C" (or "at end of
/// file"), "nested deeper than 64 levels at line L:C", "POINTER: a number too large to read"
/// for a number beyond the range of a double (which nlohmann throws without a position), and
/// "POINTER: expected a number, got NaN (not a number JSON can hold) at line L:C" for NaN or an
/// infinity written as a word, as some programs do.
Result<nlohmann::json> parse_checked_json(std::string_view text);

// ---- Pointers ---------------------------------------------------------------------------------

/// The pointer of member `key` of the value at `pointer` ("~" is written "~0", "/" "~1").
std::string json_child(const std::string& pointer, const std::string& key);

/// The pointer of element `index` of the array at `pointer`.
std::string json_child(const std::string& pointer, size_t index);

/// The error "POINTER: WHAT" of a field (an empty pointer is written "/", the document).
Error field_error(const std::string& pointer, const std::string& what);

// ---- Fields -----------------------------------------------------------------------------------

/// The JSON type of `j` for messages ("number", "string", "nothing" for a discarded value).
const char* json_type_name(const nlohmann::json& j);

/// A number as the shortest text that reads back to it ("0", "1", "1e+09").
std::string shortest_number(double v);

/// Checks that `j` is an object whose keys are all among `keys` (an unknown key is an error at
/// its own pointer).
Status check_json_object(const nlohmann::json& j, const std::string& pointer,
                         const std::set<std::string>& keys);

/// Checks that `j` is an array.
Status check_json_array(const nlohmann::json& j, const std::string& pointer);

/// A finite number in [lo, hi]; `hi` = the largest double means no upper bound.
Result<double> read_json_number(const nlohmann::json& j, const std::string& pointer, double lo,
                                double hi);

/// A finite number in (0, hi].
Result<double> read_json_positive(const nlohmann::json& j, const std::string& pointer, double hi);

/// An integer in [lo, hi] (10.0 is not an integer; nor is a number too large for 64 bits).
Result<int64_t> read_json_integer(const nlohmann::json& j, const std::string& pointer, int64_t lo,
                                  int64_t hi);

/// A non-negative integer of up to 64 bits (a seed).
Result<uint64_t> read_json_unsigned(const nlohmann::json& j, const std::string& pointer);

/// A string.
Result<std::string> read_json_string(const nlohmann::json& j, const std::string& pointer);

}  // namespace ks
