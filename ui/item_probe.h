#pragma once
// Where a few named controls were drawn, for tests that drive the real program with a real
// mouse (kinesphere --state-out writes them out): a test clicks where the program says its
// Generate button or its prompt's Save button is, instead of guessing pixels. Off unless the
// program turns it on; panels note their controls with one call each.

#include <string>
#include <vector>

namespace ks::ui {

/// A named control and the centre and size of its rectangle, in window coordinates.
struct NotedItem {
  /// The control's name, e.g. "Generate" or "prompt.Save".
  std::string name;
  /// Centre, from the window's left edge.
  float x = 0.0f;
  /// Centre, from the window's top edge.
  float y = 0.0f;
  /// Width of the rectangle as laid out (before any clipping), 0 for a point.
  float width = 0.0f;
  /// Height of the rectangle as laid out, 0 for a point.
  float height = 0.0f;
};

/// Turns the noting on or off (off by default: nothing is kept).
void enable_item_probe(bool on);
/// When on, notes the centre of the item ImGui drew last under `name`.
void note_item(const char* name);
/// When on, notes the point (`x`, `y`) under `name` (for what is no single item, e.g. a menu's
/// title in the menu bar).
void note_point(const char* name, float x, float y);
/// When on, notes the rectangle of panel window `name` (its outer edges, title bar included)
/// as "window.NAME", if it was drawn this frame.
void note_window(const char* name);
/// The items noted since the last call (the newest position of each name), and forgets them.
std::vector<NotedItem> take_noted_items();

}  // namespace ks::ui
