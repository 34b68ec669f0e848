#include "app/cli/graph_options.h"

#include <array>
#include <cmath>
#include <cstdlib>

namespace ks::cli {

std::set<std::string> graph_option_names(bool with_method) {
  std::set<std::string> names = {"--tmg", "--posture-norm", "--tlma", "--weights"};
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
  if (auto n = parsed.get("--posture-norm")) {
    Result<PostureNormalisation> norm = parse_posture_normalisation(*n);
    if (!norm) return Error{"--posture-norm: " + norm.error().message};
    params.posture_norm = *norm;
  }
  if (auto m = parsed.get("--method")) {
    Result<GraphMethod> method = parse_graph_method(*m);
    if (!method) return Error{"--method: " + method.error().message};
    params.method = *method;
  }
  return validate_graph_params(params);
}

namespace {

// Reads `option` SECONDS (when given) into `frames`: round(seconds × 30), from `least` frames
// (`lower` in the message) to an hour.
Status read_seconds_as_frames(const ParsedArgs& parsed, const std::string& option, double least,
                              const std::string& lower, int& frames) {
  const auto text = parsed.get(option);
  if (!text) return Ok{};
  Result<double> seconds = read_number(option, *text);
  if (!seconds) return seconds.error();
  const double f = std::round(*seconds * 30.0);
  if (!(*seconds >= 0.0) || !(f >= least) || f > 3600.0 * 30.0) {
    return Error{option + " must be " + lower + " and at most an hour, got '" + *text + "'"};
  }
  frames = static_cast<int>(f);
  return Ok{};
}

}  // namespace

Status read_min_segment(const ParsedArgs& parsed, int& frames) {
  return read_seconds_as_frames(parsed, "--min-segment", 1.0, "at least one frame (1/30 s)",
                                frames);
}

Status read_novelty_memory(const ParsedArgs& parsed, int& frames) {
  return read_seconds_as_frames(parsed, "--novelty-memory", 0.0, "0 (off) or more seconds", frames);
}

Status check_novelty_memory(const PolicyOptions& policy) {
  if (policy.novelty_memory == 0 || policy.kind == PolicyKind::highest ||
      policy.kind == PolicyKind::random) {
    return Ok{};
  }
  return Error{
      std::string("--novelty-memory is for the highest and random policies, not ") +
      policy_name(policy.kind) +
      (policy.kind == PolicyKind::compose ? " (which weighs replays itself: --novelty)" : "")};
}

Outcome<AnalysedLibrary> open_library_step(const std::string& path,
                                           const OpenLibraryOptions& options) {
  Result<AnalysedLibrary> library = open_analysed_library(path, options);
  if (!library) return file_failure(library.error().message);
  return std::move(*library);
}

}  // namespace ks::cli
