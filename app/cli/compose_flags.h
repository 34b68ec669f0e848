#pragma once
// The composer's options on the command line (synth and eval): --novelty W scales the replay and
// reuse weights, --style-weight W sets the style weight, --style-aware weighs style on mg too,
// --horizon N sets how many cuts it searches ahead, --style-target mean|residual what the style
// term measures in (the targets' styles as they are, or movement-normalised: the default).

#include <set>
#include <string>

#include "app/cli/args.h"
#include "core/base/result.h"
#include "core/synthesis/compose_options.h"

namespace ks::cli {

/// Adds the flags and the valued options read_compose_flags understands to read_args's sets.
void add_compose_names(std::set<std::string>& flags, std::set<std::string>& valued);

/// Reads the composer's options into `o` (defaults stay where an option is not given). Errors
/// are one line without the command's prefix (usage errors).
Status read_compose_flags(const ParsedArgs& parsed, ComposeOptions& o);

}  // namespace ks::cli
