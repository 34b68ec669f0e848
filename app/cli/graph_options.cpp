#include "app/cli/graph_options.h"

#include <array>
#include <cmath>
#include <cstdlib>

namespace ks::cli {

std::set<std::string> graph_option_names(bool with_method) {
  std::set<std::string> names = {"--tmg", "--tlma", "--weights"};
  if (with_method) names.insert("--method");
  return names;
}

bool parse_weights(const std::string& text, GraphParams& params) {
  std::array<double, 4> w{};
  const char* s = text.c_str();
  for (int i = 0; i < 4; ++i) {
    char* end = nullptr;
    w[i] = std::strtod(s, &end);
    if (end == s || !std::isfinite(w[i]) || w[i] < 0) return false;
    if (i < 3 && *end != ',') return false;
    if (i == 3 && *end != '\0') return false;
    s = end + 1;
  }
  params.weights.w = w;
  return true;
}

Status read_graph_options(const ParsedArgs& parsed, GraphParams& params) {
  for (auto [option, value] :
       {std::pair{"--tmg", &params.t_mg}, std::pair{"--tlma", &params.t_lma}}) {
    if (auto t = parsed.get(option)) {
      Result<double> number = read_number(option, *t);
      if (!number) return number.error();
      *value = *number;
    }
  }
  if (auto w = parsed.get("--weights"); w && !parse_weights(*w, params)) {
    return Error{"--weights expects four non-negative numbers b,e,s,p, got '" + *w + "'"};
  }
  if (auto m = parsed.get("--method")) {
    Result<GraphMethod> method = parse_graph_method(*m);
    if (!method) return Error{"--method: " + method.error().message};
    params.method = *method;
  }
  return validate_graph_params(params);
}

Status read_min_segment(const ParsedArgs& parsed, int& frames) {
  const auto text = parsed.get("--min-segment");
  if (!text) return Ok{};
  Result<double> seconds = read_number("--min-segment", *text);
  if (!seconds) return seconds.error();
  const double f = std::round(*seconds * 30.0);
  if (!(f >= 1.0) || f > 3600.0 * 30.0) {
    return Error{"--min-segment must be at least one frame (1/30 s) and at most an hour, got '" +
                 *text + "'"};
  }
  frames = static_cast<int>(f);
  return Ok{};
}

Outcome<AnalysedLibrary> open_library_step(const std::string& path,
                                           const OpenLibraryOptions& options) {
  Result<AnalysedLibrary> library = open_analysed_library(path, options);
  if (!library) return file_failure(library.error().message);
  return std::move(*library);
}

}  // namespace ks::cli
