#pragma once
// The options that say how BVH files are read (units, up axis, joint map corrections), parsed
// the same way by every command that reads a library.

#include <set>
#include <string>

#include "app/cli/args.h"
#include "app/cli/command_steps.h"
#include "core/motion/clip_loader.h"

namespace ks::cli {

/// The option names read_load_options reads: --scale X, --up y|z, --joint-map MAP.json.
const std::set<std::string>& load_option_names();

/// The load options of `command`, from the parsed arguments. A malformed value is a usage error
/// (exit 2), a joint map file that cannot be read an error (exit 1).
Outcome<LoadOptions> read_load_options(const std::string& command, const ParsedArgs& parsed);

}  // namespace ks::cli
