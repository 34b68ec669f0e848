#include "core/eval/ab_study.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "core/base/atomic_file.h"
#include "core/base/read_file.h"
#include "core/synthesis/seeded_random.h"

namespace ks {
namespace {

// A results file is a few bytes per answer; anything near this is not one.
constexpr std::uintmax_t kMaxAbFileBytes = 64u << 20;

const char* side_name(bool lma) {
  return lma ? "lmamg" : "mg";
}

const char* choice_name(AbChoice choice) {
  switch (choice) {
    case AbChoice::left:
      return "left";
    case AbChoice::right:
      return "right";
    case AbChoice::cannot_tell:
      break;
  }
  return "cant_tell";
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  size_t from = 0;
  while (true) {
    const size_t comma = line.find(',', from);
    fields.push_back(line.substr(from, comma == std::string_view::npos ? comma : comma - from));
    if (comma == std::string_view::npos) return fields;
    from = comma + 1;
  }
}

template <typename T>
bool whole_number(std::string_view text, T& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && ec == std::errc() && end == text.data() + text.size();
}

// One data line as an answer, or why not.
Result<AbAnswer> parse_line(std::string_view line) {
  const std::vector<std::string_view> f = split_fields(line);
  if (f.size() != 7) {
    return Error{"expected 7 fields (" + std::string(ab_csv_header()) + "), got " +
                 std::to_string(f.size())};
  }
  AbAnswer a;
  if (!whole_number(f[0], a.pair.pair) || a.pair.pair < 1) {
    return Error{"pair: expected a whole number of at least 1, got '" + std::string(f[0]) + "'"};
  }
  if (!whole_number(f[1], a.pair.seed)) {
    return Error{"seed: expected a whole number, got '" + std::string(f[1]) + "'"};
  }
  if (!((f[2] == "lmamg" && f[3] == "mg") || (f[2] == "mg" && f[3] == "lmamg"))) {
    return Error{"left,right: expected lmamg,mg or mg,lmamg, got '" + std::string(f[2]) + "," +
                 std::string(f[3]) + "'"};
  }
  a.pair.lma_left = f[2] == "lmamg";
  if (f[4] == "left") {
    a.choice = AbChoice::left;
  } else if (f[4] == "right") {
    a.choice = AbChoice::right;
  } else if (f[4] == "cant_tell") {
    a.choice = AbChoice::cannot_tell;
  } else {
    return Error{"choice: expected left, right or cant_tell, got '" + std::string(f[4]) + "'"};
  }
  if (f[5] != preferred_method(a)) {
    return Error{"preferred: the sides and the choice give '" + std::string(preferred_method(a)) +
                 "', the row says '" + std::string(f[5]) + "'"};
  }
  const std::string seconds(f[6]);
  char* end = nullptr;
  a.seconds = std::strtod(seconds.c_str(), &end);
  if (seconds.empty() || end != seconds.c_str() + seconds.size() || !std::isfinite(a.seconds) ||
      a.seconds < 0.0) {
    return Error{"seconds: expected a number of at least 0, got '" + seconds + "'"};
  }
  return a;
}

}  // namespace

AbPair ab_pair(uint64_t study_seed, int32_t pair) {
  AbPair p;
  p.pair = pair;
  p.seed = study_seed + static_cast<uint64_t>(pair > 0 ? pair - 1 : 0);
  // A stream of its own per pair: the order of pair k does not depend on the pairs before it.
  SeededRandom coin(study_seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(pair));
  p.lma_left = coin.below(2) == 1;
  return p;
}

const char* preferred_method(const AbAnswer& answer) {
  if (answer.choice == AbChoice::cannot_tell) return "none";
  const bool left = answer.choice == AbChoice::left;
  return side_name(left == answer.pair.lma_left);
}

std::string_view ab_csv_header() {
  return "pair,seed,left,right,choice,preferred,seconds";
}

std::string ab_csv_line(const AbAnswer& answer) {
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.2f", answer.seconds);
  return std::to_string(answer.pair.pair) + "," + std::to_string(answer.pair.seed) + "," +
         side_name(answer.pair.lma_left) + "," + side_name(!answer.pair.lma_left) + "," +
         choice_name(answer.choice) + "," + preferred_method(answer) + "," + seconds + "\n";
}

Result<std::vector<AbAnswer>> parse_ab_csv(std::string_view text, const std::string& file) {
  std::vector<AbAnswer> answers;
  bool header = false;
  int line_number = 0;
  size_t from = 0;
  while (from < text.size()) {
    size_t end = text.find('\n', from);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(from, end - from);
    from = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    const std::string where = file + ":" + std::to_string(line_number) + ": ";
    if (!header) {
      if (line != ab_csv_header()) {
        return Error{where + "not an A/B results file: expected the header '" +
                     std::string(ab_csv_header()) + "'"};
      }
      header = true;
      continue;
    }
    Result<AbAnswer> a = parse_line(line);
    if (!a) return Error{where + a.error().message};
    answers.push_back(*a);
  }
  if (!header && !text.empty()) return Error{file + ": not an A/B results file: no header"};
  return answers;
}

Status append_ab_answer(const std::string& path, const AbAnswer& answer) {
  std::string text;
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    Result<std::string> old = read_file(path, kMaxAbFileBytes);
    if (!old) return old.error();
    if (Result<std::vector<AbAnswer>> rows = parse_ab_csv(*old, path); !rows) return rows.error();
    text = std::move(*old);
    if (!text.empty() && text.back() != '\n') text += '\n';
  }
  if (text.empty()) text = std::string(ab_csv_header()) + "\n";
  text += ab_csv_line(answer);
  return write_file_atomically(path, text);
}

WilsonShare wilson_share(int64_t count, int64_t total, double z) {
  WilsonShare w;
  w.count = count;
  w.total = total;
  if (total <= 0) return w;
  const double n = static_cast<double>(total);
  const double p = static_cast<double>(count) / n;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / denominator;
  w.share = p;
  w.low = std::max(0.0, centre - half);
  w.high = std::min(1.0, centre + half);
  return w;
}

AbSummary summarize_ab(const std::vector<AbAnswer>& answers) {
  int64_t lma = 0, mg = 0, none = 0;
  AbSummary s;
  double seconds = 0.0;
  for (const AbAnswer& a : answers) {
    const std::string_view preferred = preferred_method(a);
    lma += preferred == "lmamg";
    mg += preferred == "mg";
    none += preferred == "none";
    s.left += a.choice == AbChoice::left;
    seconds += a.seconds;
  }
  const auto n = static_cast<int64_t>(answers.size());
  s.lmamg = wilson_share(lma, n);
  s.mg = wilson_share(mg, n);
  s.cannot_tell = wilson_share(none, n);
  s.mean_seconds = n > 0 ? seconds / static_cast<double>(n) : 0.0;
  return s;
}

}  // namespace ks
