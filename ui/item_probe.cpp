#include "ui/item_probe.h"

#include <imgui.h>

namespace ks::ui {
namespace {

// One program, one UI thread: the probe is plain global state.
bool probe_on = false;
std::vector<NotedItem> noted;

}  // namespace

void enable_item_probe(bool on) {
  probe_on = on;
  noted.clear();
}

void note_item(const char* name) {
  if (!probe_on) return;
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  note_point(name, 0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y));
}

void note_point(const char* name, float x, float y) {
  if (!probe_on) return;
  const NotedItem item{name, x, y};
  for (NotedItem& n : noted) {
    if (n.name == item.name) {
      n = item;
      return;
    }
  }
  noted.push_back(item);
}

std::vector<NotedItem> take_noted_items() {
  std::vector<NotedItem> out;
  out.swap(noted);
  return out;
}

}  // namespace ks::ui
