#include "core/io/json_fields.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

namespace ks {

using json = nlohmann::json;

namespace {

// Line and column of a byte offset, for parse errors.
std::string line_of(std::string_view text, size_t byte) {
  byte = std::min(byte, text.size());
  size_t line = 1, column = 1;
  for (size_t i = 0; i < byte; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

// The offset of the first bracket that opens level kMaxJsonDepth + 1, or npos. Brackets inside
// strings do not count; the text need not be valid JSON (the parser says what else is wrong).
size_t too_deep_at(std::string_view text) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::string_view::npos;
}

// The pointer of the value the parser reads next, kept from its callback's events. nlohmann
// reports a number too large for a double (error 406) without a position, so its pointer names
// it instead.
class ParsePointer {
 public:
  bool event(json::parse_event_t e, const json& parsed) {
    switch (e) {
      case json::parse_event_t::object_start:
        levels_.push_back({false, 0, {}});
        break;
      case json::parse_event_t::array_start:
        levels_.push_back({true, 0, {}});
        break;
      case json::parse_event_t::key:
        levels_.back().key = parsed.get<std::string>();
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        levels_.pop_back();
        next();
        break;
      case json::parse_event_t::value:
        next();
        break;
    }
    return true;
  }

  std::string pointer() const {
    std::string out;
    for (const Level& l : levels_)
      out = l.array ? json_child(out, l.index) : json_child(out, l.key);
    return out;
  }

 private:
  struct Level {
    bool array;
    size_t index;
    std::string key;
  };
  void next() {
    if (!levels_.empty() && levels_.back().array) ++levels_.back().index;
  }
  std::vector<Level> levels_;
};

// The pointer of the value at which parsing `text` fails (a number that overflows, a word that
// is no JSON value), found by parsing it again with a callback (about ten times slower than a
// plain parse, so only once a parse has failed).
std::string failure_pointer(std::string_view text) {
  ParsePointer at;
  auto track = [&at](int, json::parse_event_t e, json& parsed) { return at.event(e, parsed); };
  try {
    [[maybe_unused]] const json again = json::parse(text, track);
  } catch (const json::exception&) {
    // Expected: the same value fails again, with `at` on it.
  }
  return at.pointer();
}

// A word JSON cannot hold that other programs write for a number (NaN, an infinity).
struct NonFiniteWord {
  std::string word;  // as written, empty when the text there is something else
  size_t first = 0;  // offset of its first character
};

// The word around byte `at` of `text` when it spells NaN or an infinity ("NaN", "-Infinity",
// "inf", in any case).
NonFiniteWord non_finite_word(std::string_view text, size_t at) {
  auto part = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '+';
  };
  size_t first = std::min(at, text.size());
  while (first > 0 && part(text[first - 1])) --first;
  size_t last = first;
  while (last < text.size() && part(text[last])) ++last;
  std::string bare;
  for (char c : text.substr(first, last - first))
    if (c != '-' && c != '+')
      bare += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (bare != "nan" && bare != "inf" && bare != "infinity") return {};
  return {std::string(text.substr(first, last - first)), first};
}

}  // namespace

Result<json> parse_checked_json(std::string_view text) {
  if (const size_t deep = too_deep_at(text); deep != std::string_view::npos) {
    return Error{"nested deeper than " + std::to_string(kMaxJsonDepth) + " levels at line " +
                 line_of(text, deep)};
  }
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    const size_t byte = e.byte == 0 ? 0 : e.byte - 1;
    const std::string where =
        e.byte > text.size() || text.empty() ? "end of file" : "line " + line_of(text, byte);
    if (const NonFiniteWord w = non_finite_word(text, byte); !w.word.empty()) {
      return field_error(failure_pointer(text), "expected a number, got " + w.word +
                                                    " (not a number JSON can hold) at line " +
                                                    line_of(text, w.first));
    }
    return Error{"not valid JSON (truncated or corrupt?) at " + where};
  } catch (const json::out_of_range&) {
    return field_error(failure_pointer(text), "a number too large to read");
  }
}

std::string json_child(const std::string& pointer, const std::string& key) {
  std::string escaped;
  for (char c : key) escaped += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return pointer + "/" + escaped;
}

std::string json_child(const std::string& pointer, size_t index) {
  return pointer + "/" + std::to_string(index);
}

Error field_error(const std::string& pointer, const std::string& what) {
  return Error{(pointer.empty() ? "/" : pointer) + ": " + what};
}

const char* json_type_name(const json& j) {
  return j.is_discarded() ? "nothing" : j.type_name();
}

std::string shortest_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  for (int digits = 1; digits < 17; ++digits) {
    char t[32];
    std::snprintf(t, sizeof t, "%.*g", digits, v);
    if (std::strtod(t, nullptr) == v) return t;
  }
  return text;
}

Status check_json_object(const json& j, const std::string& pointer,
                         const std::set<std::string>& keys) {
  if (!j.is_object()) {
    return field_error(pointer, std::string("expected an object, got ") + json_type_name(j));
  }
  for (const auto& [key, value] : j.items()) {
    if (!keys.count(key)) return field_error(json_child(pointer, key), "unknown field");
  }
  return Ok{};
}

Status check_json_array(const json& j, const std::string& pointer) {
  if (!j.is_array()) {
    return field_error(pointer, std::string("expected an array, got ") + json_type_name(j));
  }
  return Ok{};
}

Result<double> read_json_number(const json& j, const std::string& pointer, double lo, double hi) {
  if (!j.is_number()) {
    return field_error(pointer, std::string("expected a number, got ") + json_type_name(j));
  }
  const double v = j.get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) {
    const std::string range =
        hi == std::numeric_limits<double>::max()
            ? "a number >= " + shortest_number(lo)
            : "a number in [" + shortest_number(lo) + ", " + shortest_number(hi) + "]";
    return field_error(pointer, "expected " + range + ", got " + j.dump());
  }
  return v;
}

Result<double> read_json_positive(const json& j, const std::string& pointer, double hi) {
  if (!j.is_number()) {
    return field_error(pointer, std::string("expected a number, got ") + json_type_name(j));
  }
  const double v = j.get<double>();
  if (!std::isfinite(v) || v > hi) {
    return field_error(pointer,
                       "expected a number <= " + shortest_number(hi) + ", got " + j.dump());
  }
  if (!(v > 0.0)) return field_error(pointer, "expected a number > 0, got " + j.dump());
  return v;
}

Result<int64_t> read_json_integer(const json& j, const std::string& pointer, int64_t lo,
                                  int64_t hi) {
  if (!j.is_number_integer()) {
    return field_error(pointer, std::string("expected an integer, got ") +
                                    (j.is_number() ? j.dump() : json_type_name(j)));
  }
  const bool above = j.is_number_unsigned() && j.get<uint64_t>() > static_cast<uint64_t>(hi);
  if (above || j.get<int64_t>() < lo || j.get<int64_t>() > hi) {
    return field_error(pointer, "expected an integer in [" + std::to_string(lo) + ", " +
                                    std::to_string(hi) + "], got " + j.dump());
  }
  return j.get<int64_t>();
}

Result<uint64_t> read_json_unsigned(const json& j, const std::string& pointer) {
  if (!j.is_number_integer() || (!j.is_number_unsigned() && j.get<int64_t>() < 0)) {
    return field_error(pointer, "expected a non-negative integer, got " + j.dump());
  }
  return j.get<uint64_t>();
}

Result<std::string> read_json_string(const json& j, const std::string& pointer) {
  if (!j.is_string()) {
    return field_error(pointer, std::string("expected a string, got ") + json_type_name(j));
  }
  return j.get<std::string>();
}

}  // namespace ks
