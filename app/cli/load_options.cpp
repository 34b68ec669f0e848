#include "app/cli/load_options.h"

#include <cstdio>

namespace ks::cli {

const std::set<std::string>& load_option_names() {
  static const std::set<std::string> names = {"--scale", "--up", "--joint-map"};
  return names;
}

int parse_load_options(const std::string& command, const ParsedArgs& parsed, LoadOptions& out) {
  const char* name = command.c_str();
  if (auto s = parsed.get("--scale")) {
    if (!parse_number(command, "--scale", *s, out.scale)) return 2;
    if (!(out.scale > 0)) {
      std::fprintf(stderr, "kinesphere-cli %s: --scale must be a positive number\n", name);
      return 2;
    }
  }
  if (auto u = parsed.get("--up")) {
    if (*u != "y" && *u != "z") {
      std::fprintf(stderr, "kinesphere-cli %s: --up must be y or z, not '%s'\n", name, u->c_str());
      return 2;
    }
    out.up = *u == "y" ? UpAxis::y : UpAxis::z;
  }
  if (auto m = parsed.get("--joint-map")) {
    Result<JointMapOverrides> read = read_joint_map_overrides(*m);
    if (!read) {
      std::fprintf(stderr, "kinesphere-cli %s: %s\n", name, read.error().message.c_str());
      return 1;
    }
    out.overrides = std::move(*read);
  }
  return 0;
}

}  // namespace ks::cli
