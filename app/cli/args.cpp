#include "app/cli/args.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace ks::cli {

std::optional<std::string> ParsedArgs::get(const std::string& option) const {
  auto it = values.find(option);
  if (it == values.end()) return std::nullopt;
  return it->second;
}

std::optional<ParsedArgs> parse_args(const std::string& command, const Args& args,
                                     const std::set<std::string>& flags,
                                     const std::set<std::string>& valued) {
  ParsedArgs out;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() > 1 && a[0] == '-') {
      if (flags.count(a)) {
        out.flags.insert(a);
      } else if (valued.count(a)) {
        if (i + 1 >= args.size()) {
          std::fprintf(stderr, "kinesphere-cli %s: option %s needs a value\n", command.c_str(),
                       a.c_str());
          return std::nullopt;
        }
        out.values[a] = args[++i];
      } else {
        std::fprintf(stderr, "kinesphere-cli %s: unknown option %s\n", command.c_str(), a.c_str());
        return std::nullopt;
      }
    } else {
      out.positional.push_back(a);
    }
  }
  return out;
}

bool parse_number(const std::string& command, const std::string& option, const std::string& text,
                  double& out) {
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(out)) {
    std::fprintf(stderr, "kinesphere-cli %s: %s expects a number, got '%s'\n", command.c_str(),
                 option.c_str(), text.c_str());
    return false;
  }
  return true;
}

}  // namespace ks::cli
