#include "app/desktop/state_report.h"

#include <nlohmann/json.hpp>

#include "core/base/atomic_file.h"

namespace ks::desktop {

std::string state_json(const ObservedState& s) {
  nlohmann::ordered_json items = nlohmann::ordered_json::object();
  for (const ui::NotedItem& item : s.items)
    items[item.name] = {item.x, item.y, item.width, item.height};
  const nlohmann::ordered_json j = {{"title", s.title},
                                    {"status", s.status},
                                    {"status_failed", s.status_failed},
                                    {"prompt", s.prompt},
                                    {"project", s.project},
                                    {"clips", s.clips},
                                    {"graphs", s.graphs},
                                    {"can_generate", s.can_generate},
                                    {"graph_message", s.graph_message},
                                    {"dance_cuts", s.dance_cuts},
                                    {"dance_frames", s.dance_frames},
                                    {"dance_version", s.dance_version},
                                    {"recomposing", s.recomposing},
                                    {"style_threshold", s.style_threshold},
                                    {"playing", s.playing},
                                    {"made_with", s.made_with},
                                    {"policy", s.policy},
                                    {"plan_followed", s.plan_followed},
                                    {"plan_targets", s.plan_targets},
                                    {"plan_message", s.plan_message},
                                    {"dancers", s.dancers},
                                    {"compare", s.compare},
                                    {"ab_answers", s.ab_answers},
                                    {"music_track", s.music_track},
                                    {"music_bpm", s.music_bpm},
                                    {"music_beats", s.music_beats},
                                    {"music_seconds", s.music_seconds},
                                    {"music_clock", s.music_clock},
                                    {"items", std::move(items)}};
  return j.dump(1) + "\n";
}

Status StateReport::write(const ObservedState& state) {
  if (path_.empty()) return Ok{};
  std::string text = state_json(state);
  if (text == written_) return Ok{};
  if (Status s = write_file_atomically(path_, text); !s) return s;
  written_ = std::move(text);
  return Ok{};
}

}  // namespace ks::desktop
