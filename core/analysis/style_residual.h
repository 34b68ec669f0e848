#pragma once
// A movement-normalised style: what is left of a clip's style once the style of the clips that
// move like it is taken away. S to a clip's mean style ranks windows by what is danced (a walk
// is closest to other walks, whatever their quality) more than by how; subtracting from every
// style vector the mean style of its clip's K nearest clips (nearest by the same LMA vectors and
// S, the clip itself excluded) removes much of that shared movement and keeps the quality that
// sets the clip apart from its neighbours. It reads no labels.
//
// K is fixed by a rule, not fitted: round(√n) for a library of n clips (at least 1, at most
// n − 1), the usual k of a nearest-neighbour estimate, which grows with the library but stays a
// small share of it (13 of 170 clips, 32 of 1000), so that the neighbours are clips of the same
// movement rather than the library's mean.
//
// Sections: clip means and K, the neighbourhood of every clip, residual vectors.

#include <cstdint>
#include <span>
#include <vector>

#include "core/analysis/style.h"

namespace ks {

/// The mean style of a clip's windows as one row (anchor 0): per component, the mean of the rows
/// renormalised to unit length, or zeros when it vanishes (it then correlates with nothing, as a
/// constant window does, C-33). Fails for a clip without windows.
Result<StyleVectors> clip_mean_style(const StyleVectors& clip);

/// The number of neighbours of the rule above for a library of `clip_count` clips: round(√n),
/// within [1, n − 1]; 0 for fewer than two clips (nothing to subtract).
int residual_neighbour_count(size_t clip_count);

/// Every clip's neighbours and the mean style they share.
struct StyleNeighbourhood {
  /// Neighbours per clip (K of the rule, or as asked).
  int k = 0;
  /// Each clip's mean style (clip_mean_style), in library order; 0 rows for a clip without
  /// windows.
  std::vector<StyleVectors> means;
  /// Each clip's K nearest other clips by S of their mean styles, the most similar first (ties:
  /// the lower index first).
  std::vector<std::vector<int32_t>> nearest;
  /// Each clip's offset: one row per component, the plain (not renormalised) mean of its
  /// neighbours' mean styles; zeros without neighbours.
  std::vector<StyleVectors> offsets;
  /// The take each clip was made from (see style_neighbourhood); empty: each clip its own.
  std::vector<int32_t> takes;
};

/// The neighbourhood of every clip of `library` with `k` neighbours (−1: the rule's K), S being
/// the combined similarity with `weights` and `options` (as the composer weighs it). Clips
/// that share a take (`takes[c]`, e.g. a clip and its mirrored copy, which move and feel alike)
/// are not each other's neighbours; empty `takes`: every clip is its own take. Clips without
/// windows are nobody's neighbour and have a zero offset. Fails for k outside [0, n − 1], a
/// `takes` of another size, or clips of different component sizes.
Result<StyleNeighbourhood> style_neighbourhood(std::span<const StyleVectors> library,
                                               const StyleWeights& weights,
                                               const StyleOptions& options = {}, int k = -1,
                                               std::span<const int32_t> takes = {});

/// The K clips of `hood` nearest to a one-row style `style` (e.g. an example outside the library),
/// `exclude` and the other clips of its take left out (−1: none), most similar first.
Result<std::vector<int32_t>> nearest_clips(const StyleNeighbourhood& hood,
                                           const StyleVectors& style, const StyleWeights& weights,
                                           const StyleOptions& options, int32_t exclude);

/// The plain mean of the mean styles of `clips` in `hood`, as one row; zeros for no clip.
StyleVectors neighbour_offset(const StyleNeighbourhood& hood, std::span<const int32_t> clips);

/// `v` with `offset`'s row subtracted from every row, each component renormalised to unit length
/// (zeros when it vanishes): still centred, so a dot product is again a Pearson r.
StyleVectors subtract_style(const StyleVectors& v, const StyleVectors& offset);

/// Every clip of `library` with its own offset of `hood` subtracted (subtract_style).
std::vector<StyleVectors> residual_library(std::span<const StyleVectors> library,
                                           const StyleNeighbourhood& hood);

}  // namespace ks
