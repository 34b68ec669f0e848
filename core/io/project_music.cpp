#include "core/io/project_music.h"

#include <limits>

#include "core/io/json_fields.h"

namespace ks {
namespace {

constexpr double kDay = 86400.0;

// An optional number: absent or null is nothing.
Result<std::optional<double>> optional_number(const nlohmann::json& j, const std::string& key,
                                              const std::string& pointer, double lo, double hi) {
  if (!j.contains(key) || j[key].is_null()) return std::optional<double>();
  Result<double> v = read_json_number(j[key], json_child(pointer, key), lo, hi);
  if (!v) return v.error();
  return std::optional<double>(*v);
}

}  // namespace

Result<ProjectMusic> read_project_music(const nlohmann::json& j, const std::string& pointer) {
  if (Status s = check_json_object(j, pointer,
                                   {"track", "section_start", "section_end", "cut_on",
                                    "beats_per_bar", "downbeat", "bpm", "warp"});
      !s) {
    return s.error();
  }
  ProjectMusic m;
  if (!j.contains("track")) return field_error(json_child(pointer, "track"), "missing");
  Result<std::string> track = read_json_string(j["track"], json_child(pointer, "track"));
  if (!track) return track.error();
  if (track->empty()) return field_error(json_child(pointer, "track"), "expected a path");
  m.track = *track;
  if (j.contains("section_start")) {
    Result<double> v =
        read_json_number(j["section_start"], json_child(pointer, "section_start"), 0.0, kDay);
    if (!v) return v.error();
    m.section_start = *v;
  }
  Result<std::optional<double>> end = optional_number(j, "section_end", pointer, 0.0, kDay);
  if (!end) return end.error();
  m.section_end = *end;
  if (m.section_end && *m.section_end <= m.section_start) {
    return field_error(json_child(pointer, "section_end"), "must be after section_start");
  }
  if (j.contains("cut_on")) {
    Result<std::string> on = read_json_string(j["cut_on"], json_child(pointer, "cut_on"));
    if (!on) return on.error();
    if (*on != "beats" && *on != "bars") {
      return field_error(json_child(pointer, "cut_on"), "expected \"beats\" or \"bars\"");
    }
    m.cut_on_bars = *on == "bars";
  }
  if (j.contains("beats_per_bar")) {
    Result<int64_t> v =
        read_json_integer(j["beats_per_bar"], json_child(pointer, "beats_per_bar"), 1, 16);
    if (!v) return v.error();
    m.beats_per_bar = static_cast<int>(*v);
  }
  Result<std::optional<double>> downbeat = optional_number(j, "downbeat", pointer, 0.0, kDay);
  if (!downbeat) return downbeat.error();
  m.downbeat = *downbeat;
  Result<std::optional<double>> bpm = optional_number(j, "bpm", pointer, 20.0, 400.0);
  if (!bpm) return bpm.error();
  m.bpm = *bpm;
  if (j.contains("warp")) {
    Result<double> v = read_json_number(j["warp"], json_child(pointer, "warp"), 0.0, 0.5);
    if (!v) return v.error();
    m.warp = *v;
  }
  return m;
}

nlohmann::ordered_json project_music_json(const ProjectMusic& m, const std::string& track_on_disk) {
  auto optional = [](const std::optional<double>& v) {
    return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
  };
  return {{"track", track_on_disk},
          {"section_start", m.section_start},
          {"section_end", optional(m.section_end)},
          {"cut_on", m.cut_on_bars ? "bars" : "beats"},
          {"beats_per_bar", m.beats_per_bar},
          {"downbeat", optional(m.downbeat)},
          {"bpm", optional(m.bpm)},
          {"warp", m.warp}};
}

}  // namespace ks
