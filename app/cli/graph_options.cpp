#include "app/cli/graph_options.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace ks::cli {

std::set<std::string> graph_option_names(bool with_method) {
  std::set<std::string> names = {"--tmg", "--tlma", "--weights"};
  if (with_method) names.insert("--method");
  return names;
}

bool parse_weights(const std::string& text, GraphParams& params) {
  double w[4];
  const char* s = text.c_str();
  for (int i = 0; i < 4; ++i) {
    char* end = nullptr;
    w[i] = std::strtod(s, &end);
    if (end == s || !std::isfinite(w[i]) || w[i] < 0) return false;
    if (i < 3 && *end != ',') return false;
    if (i == 3 && *end != '\0') return false;
    s = end + 1;
  }
  for (int i = 0; i < 4; ++i) params.weights.w[i] = w[i];
  return true;
}

bool read_graph_options(const std::string& command, const ParsedArgs& parsed, GraphParams& params) {
  if (auto t = parsed.get("--tmg"); t && !parse_number(command, "--tmg", *t, params.t_mg))
    return false;
  if (auto t = parsed.get("--tlma"); t && !parse_number(command, "--tlma", *t, params.t_lma))
    return false;
  if (auto w = parsed.get("--weights"); w && !parse_weights(*w, params)) {
    std::fprintf(stderr,
                 "kinesphere-cli %s: --weights expects four non-negative numbers b,e,s,p, got "
                 "'%s'\n",
                 command.c_str(), w->c_str());
    return false;
  }
  if (auto m = parsed.get("--method")) {
    Result<GraphMethod> method = parse_graph_method(*m);
    if (!method) {
      std::fprintf(stderr, "kinesphere-cli %s: --method: %s\n", command.c_str(),
                   method.error().message.c_str());
      return false;
    }
    params.method = *method;
  }
  if (Status valid = validate_graph_params(params); !valid) {
    std::fprintf(stderr, "kinesphere-cli %s: %s\n", command.c_str(), valid.error().message.c_str());
    return false;
  }
  return true;
}

nlohmann::ordered_json graph_params_json(const GraphParams& params) {
  return {{"method", graph_method_name(params.method)},
          {"tmg", params.t_mg},
          {"tlma", params.t_lma},
          {"weights", params.weights.w}};
}

std::optional<AnalysedLibrary> open_library_reporting(const std::string& path,
                                                      const OpenLibraryOptions& options) {
  Result<AnalysedLibrary> library = open_analysed_library(path, options);
  if (!library) {
    std::fprintf(stderr, "%s\n", library.error().message.c_str());
    return std::nullopt;
  }
  return std::move(*library);
}

}  // namespace ks::cli
