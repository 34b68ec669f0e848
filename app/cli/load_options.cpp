#include "app/cli/load_options.h"

namespace ks::cli {

const std::set<std::string>& load_option_names() {
  static const std::set<std::string> names = {"--scale", "--up", "--joint-map"};
  return names;
}

Outcome<LoadOptions> read_load_options(const std::string& command, const ParsedArgs& parsed) {
  LoadOptions out;
  if (auto s = parsed.get("--scale")) {
    Result<double> scale = read_number("--scale", *s);
    if (!scale) return usage_failure(command, scale.error().message);
    if (!(*scale > 0)) return usage_failure(command, "--scale must be a positive number");
    out.scale = *scale;
  }
  if (auto u = parsed.get("--up")) {
    if (*u != "y" && *u != "z")
      return usage_failure(command, "--up must be y or z, not '" + *u + "'");
    out.up = *u == "y" ? UpAxis::y : UpAxis::z;
  }
  if (auto m = parsed.get("--joint-map")) {
    Result<JointMapOverrides> read = read_joint_map_overrides(*m);
    if (!read) return command_failure(command, read.error().message);
    out.overrides = std::move(*read);
  }
  return out;
}

}  // namespace ks::cli
