#pragma once
// The music of a project (format version 5, under "music"): the track a dance is composed and
// played to and what the user chose about it (section, cuts on beats or bars, meter, downbeat,
// tempo override, warp), as `synth --music` takes them. The track's path is stored like the
// project's other paths (project_file.h): relative to the project's folder when inside it.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/base/result.h"

namespace ks {

/// The track of a project and the choices made about it.
struct ProjectMusic {
  /// The audio file (absolute in memory).
  std::string track;
  /// Start of the section danced, track seconds (≥ 0).
  double section_start = 0.0;
  /// End of the section, track seconds (nothing: the track's end).
  std::optional<double> section_end;
  /// True when cuts fall on bars, false on beats.
  bool cut_on_bars = false;
  /// Beats per bar, 1 … 16.
  int beats_per_bar = 4;
  /// A downbeat the user moved the bars to, track seconds, or nothing.
  std::optional<double> downbeat;
  /// A tempo given or tapped instead of the tracked beats, 20 … 400 BPM, or nothing.
  std::optional<double> bpm;
  /// Largest relative change of the dance's speed, 0 … 0.5.
  double warp = 0.15;
  /// Whether every field is equal.
  bool operator==(const ProjectMusic&) const = default;
};

/// Reads the object at `pointer` ("/music"); the track is returned as stored (the caller
/// resolves it). Errors name the field ("/music/warp: ...").
Result<ProjectMusic> read_project_music(const nlohmann::json& j, const std::string& pointer);

/// The object stored for `music`, with its track written as `track_on_disk`.
nlohmann::ordered_json project_music_json(const ProjectMusic& music,
                                          const std::string& track_on_disk);

}  // namespace ks
