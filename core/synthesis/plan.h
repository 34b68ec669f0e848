#pragma once
// What a choreographer asks of the composer, resolved against one library: clip indices instead
// of names, style targets as style vectors, times in frames at 30 fps. The plan file
// (`synth --plan P.json`) is read by core/io/plan_file and resolved against a library by
// core/workflow/plan_setup; the composer (policy `compose`) reads only this.
//
// Sections: style targets, clips and passages that must appear, the plan, building targets.

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/analysis/style.h"
#include "core/base/result.h"

namespace ks {

/// One entry of the style schedule: a style the dance should hold for a while.
struct StyleTarget {
  /// What the target was made from, for messages and reports ("clip walk_happy_001",
  /// "example take.bvh", "own style").
  std::string name;
  /// The target's style as one window row per component (see mean_style); empty (0 rows) when
  /// `own` is set, since the composer then takes the start clip's mean style.
  StyleVectors style;
  /// True for "the start's own style".
  bool own = false;
  /// Library clip the target was made from (its label scores plan adherence), or −1 for an
  /// example outside the library; the composer sets the start clip for `own`.
  int32_t clip = -1;
  /// How long the target holds, in dance frames (≥ 1).
  int64_t frames = 0;
};

/// A clip that must appear in the dance (for at least one segment), or a passage of it that must
/// appear whole, in one segment.
struct PlanMust {
  /// Library clip.
  int32_t clip = 0;
  /// First frame of the passage, or −1 when any segment of the clip will do.
  int32_t first = -1;
  /// Last frame of the passage (inclusive, ≥ first), or −1 with first.
  int32_t last = -1;
  /// How messages name it, e.g. "/must/1 (walk_happy_001, frames 0 to 120)"; empty: by index.
  std::string name;
  /// Whether a passage (not just the clip) must appear.
  bool passage() const { return first >= 0; }
  /// Whether both ask for the same frames (names aside).
  bool operator==(const PlanMust& o) const {
    return clip == o.clip && first == o.first && last == o.last;
  }
};

/// A must clip: any segment of `clip` will do.
inline PlanMust must_clip(int32_t clip, std::string name = "") {
  return {clip, -1, -1, std::move(name)};
}
/// A must passage: frames first … last of `clip`, whole, in one segment.
inline PlanMust must_passage(int32_t clip, int32_t first, int32_t last, std::string name = "") {
  return {clip, first, last, std::move(name)};
}

/// The composer's plan. Every field is optional: a default plan is "as many transitions as asked,
/// holding the start's own style, any clip".
struct ComposePlan {
  /// The style schedule, in dance order; after the last entry the last target holds. Empty: the
  /// start's own style for the whole dance.
  std::vector<StyleTarget> schedule;
  /// Whether each library clip may be played (empty: all may).
  std::vector<bool> allowed;
  /// Clips and passages that must appear, in the order the composer plays them.
  std::vector<PlanMust> must;

  /// Whether `clip` may be played.
  bool allows(int32_t clip) const {
    return allowed.empty() || (clip >= 0 && static_cast<size_t>(clip) < allowed.size() &&
                               allowed[static_cast<size_t>(clip)]);
  }
};

/// Checks a plan against a library of clips with these frame counts: a flag per clip when
/// `allowed` is given and at least one clip allowed, targets with a duration and a one-row style
/// (or `own`), clips and passages in range, passages inside their clip, and nothing that must
/// appear excluded. Errors name the field ("schedule/1", "must/0").
Status validate_compose_plan(const ComposePlan& plan, std::span<const int32_t> frame_counts);

/// The mean style of a clip's windows as a one-row target (anchor 0): per component, the mean of
/// the rows renormalised to unit length, or zeros when it vanishes (it then correlates with
/// nothing, as a constant window does, C-33). Fails for a clip without windows.
Result<StyleVectors> mean_style(const StyleVectors& clip);

}  // namespace ks
