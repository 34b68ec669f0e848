#pragma once
// The JSON of a dance's transitions, written the same way wherever a dance is saved: in a
// project file (core/io/project_file) and in `kinesphere-cli synth`'s JSON output.

#include <nlohmann/json_fwd.hpp>

#include "core/synthesis/composition.h"

namespace ks {

/// One transition: candidate_row, src_clip, src_frame, dst_clip, dst_frame, theta, x0, z0 and
/// score (null when the score is not finite, e.g. a transition taken by hand).
nlohmann::ordered_json transition_json(const CompositionTransition& transition);

/// Every transition of `composition`, in order, as a JSON array of transition_json objects.
nlohmann::ordered_json transitions_json(const Composition& composition);

}  // namespace ks
