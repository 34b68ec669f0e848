#pragma once
// The BVH length unit on the command line: --units source|metres, or --units-per-metre U for
// any other unit (synth and export; convert reads the unit of its one file with --scale).

#include <set>
#include <string>

#include "app/cli/args.h"
#include "core/base/result.h"

namespace ks::cli {

/// The valued options read_bvh_units understands.
std::set<std::string> bvh_unit_option_names();

/// Reads --units (source: 0, the source clips' unit, see ClipExportOptions; metres: 1) or
/// --units-per-metre U (positive) into `units_per_metre`, which keeps its value when neither is
/// given. Both at once, or either for a file that is not BVH (`bvh` false), is an error.
Status read_bvh_units(const ParsedArgs& parsed, bool bvh, double& units_per_metre);

}  // namespace ks::cli
