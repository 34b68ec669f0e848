#pragma once
// Colours of the timeline's segments: every source clip gets its own colour, and clips that share
// a label (the style word in their name, e.g. "angry" in dataset-1_bow_angry_001) share a hue, so
// a choreographer sees both where each phrase comes from and which quality it carries. The hues
// stay clear of the skeleton's orange, so the two are never confused.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ks::ui {

/// An RGB colour, each channel in [0, 1].
struct SegmentColour {
  /// Red.
  float r = 0.0f;
  /// Green.
  float g = 0.0f;
  /// Blue.
  float b = 0.0f;
};

/// The label of a clip from its name: the last word that is not a number, splitting at '_',
/// '-', ' ' and '.' (so "dataset-1_bow_angry_001" is "angry"); the whole name when no word has
/// a letter (CMU's "01_01").
std::string clip_label(std::string_view name);

/// The colour scheme of one library.
struct ClipColours {
  /// Label of each clip (clip_label of its name).
  std::vector<std::string> labels;
  /// Index of each clip's label among the distinct labels, in order of first appearance.
  std::vector<int32_t> label_index;
  /// Colour of each clip.
  std::vector<SegmentColour> colours;
};

/// Colours for clips with these names: hue by label (golden-angle steps, skipping the skeleton's
/// orange), and within a label a different brightness and saturation for each clip.
ClipColours clip_colours(std::span<const std::string> names);

/// The hue (degrees) of the n-th label.
float label_hue(int32_t label_index);

}  // namespace ks::ui
