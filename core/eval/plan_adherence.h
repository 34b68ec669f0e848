#pragma once
// How closely a dance kept to its plan's style schedule, scored with labels after the fact (the
// schedule itself is label-free, core/synthesis/plan.h; labels only score): the share of dance
// frames whose clip carries the label of the clip the schedule targets at that dance time.
//
// Target k holds from the sum of the earlier targets' frames for its own frames, and the last
// one holds on to the dance's end; an empty schedule is the start's own style throughout, as the
// composer reads it. A clip target carries its clip's label (StyleTarget::clip), `own` the label
// of the dance's first clip. A target from an example outside the library, or from a clip
// without a label, carries none: its frames are left out of the share. A dance frame of an
// unlabelled clip under a labelled target is scored, and does not carry the label.

#include <cstdint>
#include <optional>
#include <span>

#include "core/synthesis/composition.h"
#include "core/synthesis/plan.h"
#include "core/synthesis/policy.h"

namespace ks {

/// The plan adherence of one dance.
struct PlanAdherence {
  /// Frames of the dance.
  int64_t frames = 0;
  /// Frames whose target carries a label (the ones scored).
  int64_t scored = 0;
  /// Scored frames whose clip carries the target's label.
  int64_t on_label = 0;

  /// on_label / scored (0 when nothing was scored: see scored).
  double share() const {
    return scored > 0 ? static_cast<double>(on_label) / static_cast<double>(scored) : 0.0;
  }
};

/// Scores `composition` against `schedule`; `clip_label[c]` is clip c's label index, or −1 for
/// none (ClipLabels::clip_label; a clip beyond it has none).
PlanAdherence score_plan_adherence(const Composition& composition,
                                   std::span<const StyleTarget> schedule,
                                   std::span<const int32_t> clip_label);

/// The mean share over the runs that scored any frame; nothing when none did.
std::optional<double> mean_plan_adherence(std::span<const PlanAdherence> runs);

/// The share of the runs' schedule targets reached within the first quarter of their time
/// (TargetReach::on_time), over all runs' targets; nothing when the runs recorded none (a policy
/// other than compose, or compose on mg without style_aware).
std::optional<double> targets_on_time(std::span<const PolicyStats> runs);

}  // namespace ks
