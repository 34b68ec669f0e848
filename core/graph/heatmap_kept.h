#pragma once
// Which transitions of a two-clip heatmap survive in a built graph, for marking them on the map.

#include <cstdint>
#include <vector>

#include "core/analysis/pair_heatmap.h"
#include "core/graph/motion_graph.h"

namespace ks {

/// Whether each of the heatmap's candidates is a kept transition of `graph` (1) or was filtered
/// out by the thresholds or the pruning (0). `graph` must have been built from the table the
/// candidates' rows refer to; a row the graph does not know counts as filtered out.
std::vector<uint8_t> heatmap_candidates_kept(const PairHeatmap& heatmap, const MotionGraph& graph);

}  // namespace ks
