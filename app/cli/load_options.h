#pragma once
// The options that say how BVH files are read (units, up axis, joint map corrections), parsed
// the same way by every command that reads a library.

#include <set>
#include <string>

#include "app/cli/args.h"
#include "core/motion/clip_loader.h"

namespace ks::cli {

/// The option names parse_load_options reads: --scale X, --up y|z, --joint-map MAP.json.
const std::set<std::string>& load_option_names();

/// Fills `out` from the parsed options. On error prints one line and returns the exit code (2
/// for a malformed value, 1 for a joint map file that cannot be read); 0 on success.
int parse_load_options(const std::string& command, const ParsedArgs& parsed, LoadOptions& out);

}  // namespace ks::cli
