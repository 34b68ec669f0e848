#include "core/eval/label_distance.h"

#include <charconv>
#include <cmath>
#include <set>

#include "core/base/read_file.h"
#include "core/base/text.h"
#include "core/eval/style_labels.h"

namespace ks {

namespace {

constexpr std::uintmax_t kMaxTableFile = 16u << 20;

bool parse_double(const std::string& text, double& out) {
  if (text.empty()) return false;
  const char* b = text.data();
  const char* e = b + text.size();
  if (*b == '+') ++b;
  const auto r = std::from_chars(b, e, out);
  return r.ec == std::errc() && r.ptr == e;
}

}  // namespace

int32_t LabelDistances::find(const std::string& label) const {
  const std::string key = lower_case(label);
  for (size_t i = 0; i < labels.size(); ++i) {
    if (lower_case(labels[i]) == key) return static_cast<int32_t>(i);
  }
  return -1;
}

Result<LabelDistances> parse_label_distances(const std::string& text, const std::string& name) {
  LabelDistances out;
  out.source = name;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> row_lines;
  size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    const std::string line = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    Result<std::vector<std::string>> cells = split_csv_line(line);
    if (!cells) return Error{name + ":" + std::to_string(line_no) + ": " + cells.error().message};
    rows.push_back(std::move(*cells));
    row_lines.push_back(line_no);
  }
  if (rows.empty()) return Error{name + ": empty distance table"};
  const size_t n = rows[0].size() - 1;
  auto where = [&](size_t r) { return name + ":" + std::to_string(row_lines[r]) + ": "; };
  if (n == 0) return Error{where(0) + "the header row has no label"};
  std::set<std::string> seen;
  for (size_t i = 1; i <= n; ++i) {
    if (rows[0][i].empty()) return Error{where(0) + "empty label in the header row"};
    if (!seen.insert(lower_case(rows[0][i])).second) {
      return Error{where(0) + "label '" + rows[0][i] + "' appears twice"};
    }
    out.labels.push_back(rows[0][i]);
  }
  if (rows.size() - 1 != n) {
    return Error{name + ": not square: " + std::to_string(n) + " labels in the header but " +
                 std::to_string(rows.size() - 1) + " rows"};
  }
  out.distances.assign(n * n, 0.0);
  for (size_t r = 1; r <= n; ++r) {
    if (rows[r].size() != n + 1) {
      return Error{where(r) + "expected " + std::to_string(n + 1) + " columns, found " +
                   std::to_string(rows[r].size())};
    }
    if (lower_case(rows[r][0]) != lower_case(out.labels[r - 1])) {
      return Error{where(r) + "row label '" + rows[r][0] + "' does not match column " +
                   std::to_string(r) + " of the header ('" + out.labels[r - 1] + "')"};
    }
    for (size_t c = 1; c <= n; ++c) {
      double v = 0.0;
      if (!parse_double(rows[r][c], v) || !std::isfinite(v)) {
        return Error{where(r) + "'" + rows[r][c] + "' is not a number"};
      }
      if (v < 0.0) return Error{where(r) + "negative distance " + rows[r][c]};
      out.distances[(r - 1) * n + (c - 1)] = v;
    }
    if (out.distances[(r - 1) * n + (r - 1)] != 0.0) {
      return Error{where(r) + "distance of '" + out.labels[r - 1] + "' to itself is not 0"};
    }
  }
  for (size_t a = 0; a < n; ++a) {
    for (size_t b = a + 1; b < n; ++b) {
      const double ab = out.distances[a * n + b], ba = out.distances[b * n + a];
      if (std::abs(ab - ba) > 1e-9) {
        return Error{where(a + 1) + "not symmetric: " + out.labels[a] + "-" + out.labels[b] +
                     " is " + rows[a + 1][b + 1] + " but " + out.labels[b] + "-" + out.labels[a] +
                     " is " + rows[b + 1][a + 1] + " (line " + std::to_string(row_lines[b + 1]) +
                     ")"};
      }
    }
  }
  return out;
}

Result<LabelDistances> read_label_distances(const std::string& path) {
  Result<std::string> text = read_file(path, kMaxTableFile);
  if (!text) return text.error();
  return parse_label_distances(*text, path);
}

LabelDistances unit_label_distances(const std::vector<std::string>& labels) {
  LabelDistances out;
  out.labels = labels;
  const size_t n = labels.size();
  out.distances.assign(n * n, 1.0);
  for (size_t i = 0; i < n; ++i) out.distances[i * n + i] = 0.0;
  return out;
}

Result<std::vector<double>> label_distance_matrix(
    const LabelDistances& table, const std::vector<std::string>& clip_label_names) {
  const size_t n = clip_label_names.size();
  std::vector<int32_t> index(n);
  for (size_t i = 0; i < n; ++i) {
    index[i] = table.find(clip_label_names[i]);
    if (index[i] < 0) {
      return Error{(table.source.empty() ? std::string("label distances") : table.source) +
                   ": no row for label '" + clip_label_names[i] + "'"};
    }
  }
  std::vector<double> m(n * n);
  for (size_t a = 0; a < n; ++a) {
    for (size_t b = 0; b < n; ++b) m[a * n + b] = table.at(index[a], index[b]);
  }
  return m;
}

std::vector<std::string> unused_table_labels(const LabelDistances& table,
                                             const std::vector<std::string>& clip_label_names) {
  std::vector<uint8_t> used(table.labels.size(), 0);
  for (const std::string& l : clip_label_names) {
    const int32_t i = table.find(l);
    if (i >= 0) used[i] = 1;
  }
  std::vector<std::string> out;
  for (size_t i = 0; i < table.labels.size(); ++i) {
    if (!used[i]) out.push_back(table.labels[i]);
  }
  return out;
}

}  // namespace ks
