#include "core/eval/style_labels.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "core/base/read_file.h"
#include "core/base/text.h"
#include "core/eval/label_regex.h"

namespace ks {

namespace {

constexpr std::uintmax_t kMaxLabelFile = 64u << 20;

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return {};
  const size_t b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}

std::string file_name(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

std::string stem(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

}  // namespace

Result<std::vector<std::string>> split_csv_line(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  size_t end = line.size();
  if (end > 0 && line[end - 1] == '\r') --end;
  for (size_t i = 0; i < end; ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < end && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  if (quoted) return Error{"unterminated quote"};
  for (std::string& cell : cells) cell = trim(cell);
  return cells;
}

Result<LabelRule> parse_label_csv(const std::string& text, const std::string& name) {
  LabelRule rule;
  rule.kind = LabelRule::Kind::table;
  rule.source = name;
  size_t pos = 0;
  int line_no = 0;
  bool first_row = true;
  while (pos < text.size()) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    const std::string line = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    const std::string where = name + ":" + std::to_string(line_no) + ": ";
    if (trim(line).empty() || trim(line) == "\r") continue;
    Result<std::vector<std::string>> cells = split_csv_line(line);
    if (!cells) return Error{where + cells.error().message};
    if (cells->size() != 2) {
      return Error{where + "expected 2 columns (file,label), found " +
                   std::to_string(cells->size())};
    }
    const bool header =
        first_row && lower_case((*cells)[0]) == "file" && lower_case((*cells)[1]) == "label";
    first_row = false;
    if (header) continue;
    if ((*cells)[0].empty() || (*cells)[1].empty()) {
      return Error{where + "empty file or label cell"};
    }
    rule.files.push_back((*cells)[0]);
    rule.labels.push_back((*cells)[1]);
  }
  if (rule.files.empty()) return Error{name + ": no label rows (expected file,label)"};
  return rule;
}

Result<LabelRule> parse_label_spec(const std::string& spec) {
  const std::string prefix = "regex:";
  if (spec.compare(0, prefix.size(), prefix) == 0) {
    LabelRule rule;
    rule.kind = LabelRule::Kind::regex;
    rule.pattern = spec.substr(prefix.size());
    Result<std::regex> re = compile_label_regex(rule.pattern);
    if (!re) return re.error();
    return rule;
  }
  if (spec.empty()) return Error{"labels: empty label spec (regex:PATTERN or a CSV file)"};
  Result<std::string> text = read_file(spec, kMaxLabelFile);
  if (!text) return text.error();
  return parse_label_csv(*text, spec);
}

Result<ClipLabels> label_clips(const LabelRule& rule, const std::vector<std::string>& clip_paths) {
  std::vector<std::string> raw(clip_paths.size());
  ClipLabels out;
  if (rule.kind == LabelRule::Kind::regex) {
    Result<std::regex> re = compile_label_regex(rule.pattern);
    if (!re) return re.error();
    for (size_t c = 0; c < clip_paths.size(); ++c) {
      Result<std::optional<std::string>> label =
          search_label(*re, rule.pattern, file_name(clip_paths[c]));
      if (!label) return label.error();
      if (*label) raw[c] = std::move(**label);
    }
  } else {
    // Index the clips by every name a row may use; a row may match several clips (the same
    // file name in two folders), and a clip may be named by several rows if they agree.
    std::multimap<std::string, size_t> by_name;
    for (size_t c = 0; c < clip_paths.size(); ++c) {
      by_name.emplace(clip_paths[c], c);
      const std::string f = file_name(clip_paths[c]);
      by_name.emplace(f, c);
      if (stem(clip_paths[c]) != f) by_name.emplace(stem(clip_paths[c]), c);
    }
    for (size_t r = 0; r < rule.files.size(); ++r) {
      auto [lo, hi] = by_name.equal_range(rule.files[r]);
      if (lo == hi) {
        out.unmatched_entries.push_back(rule.files[r]);
        continue;
      }
      for (auto it = lo; it != hi; ++it) {
        std::string& cell = raw[it->second];
        if (!cell.empty() && cell != rule.labels[r]) {
          return Error{rule.source + ": clip '" + clip_paths[it->second] + "' has two labels, '" +
                       cell + "' and '" + rule.labels[r] + "'"};
        }
        cell = rule.labels[r];
      }
    }
  }
  for (const std::string& l : raw) {
    if (!l.empty()) out.names.push_back(l);
  }
  std::sort(out.names.begin(), out.names.end());
  out.names.erase(std::unique(out.names.begin(), out.names.end()), out.names.end());
  out.label_clip_count.assign(out.names.size(), 0);
  out.clip_label.assign(clip_paths.size(), -1);
  for (size_t c = 0; c < clip_paths.size(); ++c) {
    if (raw[c].empty()) {
      out.unlabelled.push_back(file_name(clip_paths[c]));
      continue;
    }
    const auto it = std::lower_bound(out.names.begin(), out.names.end(), raw[c]);
    out.clip_label[c] = static_cast<int32_t>(it - out.names.begin());
    ++out.label_clip_count[out.clip_label[c]];
  }
  return out;
}

}  // namespace ks
