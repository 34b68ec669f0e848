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

Result<ParsedArgs> read_args(const Args& args, const std::set<std::string>& flags,
                             const std::set<std::string>& valued) {
  ParsedArgs out;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() > 1 && a[0] == '-') {
      if (flags.count(a)) {
        out.flags.insert(a);
      } else if (valued.count(a)) {
        if (i + 1 >= args.size()) return Error{"option " + a + " needs a value"};
        out.values[a] = args[++i];
      } else {
        return Error{"unknown option " + a};
      }
    } else {
      out.positional.push_back(a);
    }
  }
  return out;
}

Result<double> read_number(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value)) {
    return Error{option + " expects a number, got '" + text + "'"};
  }
  return value;
}

Status read_whole_number(const ParsedArgs& parsed, const std::string& option, double lo, double hi,
                         int64_t& out) {
  const auto text = parsed.get(option);
  if (!text) return Ok{};
  Result<double> v = read_number(option, *text);
  if (!v) return v.error();
  if (*v < lo || *v > hi || *v != std::floor(*v)) {
    char range[96];
    std::snprintf(range, sizeof(range), " must be a whole number from %.0f to %.0f", lo, hi);
    return Error{option + range};
  }
  out = static_cast<int64_t>(*v);
  return Ok{};
}

std::optional<ParsedArgs> parse_args(const std::string& command, const Args& args,
                                     const std::set<std::string>& flags,
                                     const std::set<std::string>& valued) {
  Result<ParsedArgs> parsed = read_args(args, flags, valued);
  if (parsed) return std::move(*parsed);
  std::fprintf(stderr, "kinesphere-cli %s: %s\n", command.c_str(), parsed.error().message.c_str());
  return std::nullopt;
}

bool parse_number(const std::string& command, const std::string& option, const std::string& text,
                  double& out) {
  Result<double> value = read_number(option, text);
  if (!value) {
    std::fprintf(stderr, "kinesphere-cli %s: %s\n", command.c_str(), value.error().message.c_str());
    return false;
  }
  out = *value;
  return true;
}

}  // namespace ks::cli
