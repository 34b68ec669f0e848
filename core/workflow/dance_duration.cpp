#include "core/workflow/dance_duration.h"

#include <algorithm>
#include <cmath>

namespace ks {

int64_t dance_frames(double seconds) {
  return std::max<int64_t>(1, std::llround(seconds * 30.0));
}

Result<ComposedDance> compose_for_duration(const MotionGraph& graph, const CandidateTable& table,
                                           const DanceDurationOptions& options) {
  if (options.seconds && (!(*options.seconds > 0) || *options.seconds > kMaxDanceSeconds)) {
    return Error{"dance duration: seconds must be positive (at most a day)"};
  }
  if (!options.seconds && (options.transitions < 0 || options.transitions > kMaxDanceTransitions)) {
    return Error{"dance duration: transitions must be from 0 to " +
                 std::to_string(kMaxDanceTransitions)};
  }
  ComposedDance out;
  Result<Composition> dance =
      options.seconds
          ? compose_frames(graph, table, options.policy, dance_frames(*options.seconds), &out.stats)
          : compose(graph, table, options.policy, options.transitions, &out.stats);
  if (!dance) return dance.error();
  out.composition = std::move(*dance);
  return out;
}

}  // namespace ks
