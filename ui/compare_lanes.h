#pragma once
// The timeline while two dancers are compared: the shared transport and one coloured lane per
// dancer (its segments, the cuts between them, the shared playhead), each with its figures and,
// side by side, the method and seed it is composed with. Clicking a lane moves the playhead.

#include <array>
#include <cstdint>
#include <span>
#include <string>

#include "ui/panel_layout.h"
#include "ui/transport.h"

namespace ks::ui {

/// The colour of each lane, left dancer first, as 0xAABBGGRR (ImGui's IM_COL32 order).
inline constexpr std::array<uint32_t, 2> kCompareLaneColours = {0xFF288CE6u, 0xFFC8AA28u};

/// What one lane shows.
struct CompareLane {
  /// The dancer's name ("MG · seed 1", or "Left" in the blind study).
  std::string title;
  /// Its figures so far, one line.
  std::string figures;
  /// Dance frame each segment starts at, plus the total (empty: no dance).
  std::span<const int64_t> starts;
  /// Index of the method chosen (0 MG, 1 LMA MG) and the seed, for the side-by-side editor.
  int method = 0;
  /// See method.
  int seed = 1;
};

/// What the compare timeline shows.
struct CompareLanesView {
  /// The two lanes, left dancer first.
  std::array<CompareLane, 2> lanes;
  /// True in the blind study: no names, figures, cuts or editors that would tell the dances
  /// apart.
  bool blind = false;
  /// Why the dancers could not be composed, or empty.
  std::string message;
};

/// What the user asked of the compare timeline.
struct CompareLanesRequest {
  /// Leave the comparison (back to the single dance).
  bool leave = false;
  /// Compose both sides again with `methods` and `seeds`.
  bool recompose = false;
  /// The methods asked (0 MG, 1 LMA MG), left first.
  std::array<int, 2> methods = {0, 1};
  /// The seeds asked, left first.
  std::array<int, 2> seeds = {1, 1};
};

/// Draws the compare timeline in the window "Timeline" (so it takes the timeline's place).
CompareLanesRequest draw_compare_lanes(Transport& transport, const CompareLanesView& view,
                                       const Rect& rect, bool relayout);

}  // namespace ks::ui
