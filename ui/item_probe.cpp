#include "ui/item_probe.h"

#include <string>

#include <imgui.h>
#include <imgui_internal.h>

namespace ks::ui {
namespace {

// One program, one UI thread: the probe is plain global state.
bool probe_on = false;
std::vector<NotedItem> noted;

void note(const NotedItem& item) {
  for (NotedItem& n : noted) {
    if (n.name == item.name) {
      n = item;
      return;
    }
  }
  noted.push_back(item);
}

}  // namespace

void enable_item_probe(bool on) {
  probe_on = on;
  noted.clear();
}

void note_item(const char* name) {
  if (!probe_on) return;
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  note({name, 0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y), hi.x - lo.x, hi.y - lo.y});
}

void note_point(const char* name, float x, float y) {
  if (!probe_on) return;
  note({name, x, y, 0.0f, 0.0f});
}

void note_window(const char* name) {
  if (!probe_on) return;
  const ImGuiWindow* w = ImGui::FindWindowByName(name);
  if (w == nullptr || !w->Active) return;
  note({std::string("window.") + name, w->Pos.x + 0.5f * w->Size.x, w->Pos.y + 0.5f * w->Size.y,
        w->Size.x, w->Size.y});
}

std::vector<NotedItem> take_noted_items() {
  std::vector<NotedItem> out;
  out.swap(noted);
  return out;
}

}  // namespace ks::ui
