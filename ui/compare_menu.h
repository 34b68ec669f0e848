#pragma once
// The Compare menu of the main menu bar: two dancers side by side (F2), the blind A/B study
// (F3), and leaving either. The menu only asks; the program does the work.

namespace ks::ui {

/// What the Compare menu shows.
struct CompareMenuView {
  /// True when two dances can be composed (the graphs are built).
  bool can_compare = false;
  /// True while two dancers are side by side.
  bool side_by_side = false;
  /// True while the blind A/B study runs.
  bool ab_study = false;
};

/// What the user asked of it.
struct CompareMenuRequest {
  /// Compare > Side by side (or F2): enter, or leave when already in it.
  bool side_by_side = false;
  /// Compare > Blind A/B study (or F3): enter, or leave when already in it.
  bool ab_study = false;
  /// Compare > Leave comparing.
  bool leave = false;
};

/// Draws the Compare menu in the open main menu bar and reads F2 and F3 (while no text field
/// has the keyboard).
CompareMenuRequest draw_compare_menu(const CompareMenuView& view);

}  // namespace ks::ui
