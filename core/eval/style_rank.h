#pragma once
// Whether the style similarity S sees a library's labelled styles: for each labelled clip, every
// window of the other labelled clips is ranked by S to the clip's mean style (the composer's
// style target for that clip, plan.h's mean_style), and the mean rank percentile of the windows
// whose clip has the same label is taken (1 the most similar, 0 the least; ties share the better
// rank). The figure is the mean over the clips with at least one other clip of their label: 0.5
// is chance, 1 means S puts every same-label window first. Labels only score: nothing the
// composer does reads them.
//
// The residual variant ranks in the composer's movement-normalised space
// (StyleTargetSpace::residual, core/analysis/style_residual.h): the clip's mean style and every
// window with the mean style of their clip's K nearest clips subtracted.

#include "core/base/result.h"
#include "core/eval/style_labels.h"
#include "core/synthesis/compose_options.h"
#include "core/synthesis/style_guide.h"

namespace ks {

/// How S to a clip's mean style ranks the windows of its label.
struct StyleRank {
  /// Mean rank percentile of same-label windows (0.5 chance); 0 when no clip was scored.
  double same_label = 0.0;
  /// Clips scored (labelled, with another clip of their label).
  int64_t clips = 0;
};

/// The figure over the guide's library with `weights` (see guide_weights), in `space`. Fails when
/// the guide and the labels disagree on the number of clips.
Result<StyleRank> style_rank(const StyleGuide& guide, const StyleWeights& weights,
                             const ClipLabels& labels,
                             StyleTargetSpace space = StyleTargetSpace::mean);

}  // namespace ks
