#include "app/cli/synth_music.h"

#include <cmath>

#include "core/audio/audio_track.h"
#include "core/eval/beat_alignment.h"
#include "core/io/clip_export.h"

namespace ks::cli {
namespace {

// Reads "A:B" (track seconds, A < B) into the section.
Status read_section(const std::string& text, MusicDanceOptions& o) {
  const size_t colon = text.find(':');
  if (colon == std::string::npos) return Error{"--music-section expects A:B seconds"};
  Result<double> a = read_number("--music-section", text.substr(0, colon));
  if (!a) return a.error();
  Result<double> b = read_number("--music-section", text.substr(colon + 1));
  if (!b) return b.error();
  if (!(*a >= 0.0) || !(*b > *a)) return Error{"--music-section expects 0 <= A < B seconds"};
  o.section_start = *a;
  o.section_end = *b;
  return Ok{};
}

Status read_music_numbers(const ParsedArgs& parsed, MusicDanceOptions& o) {
  if (auto w = parsed.get("--warp")) {
    Result<double> warp = read_number("--warp", *w);
    if (!warp) return warp.error();
    if (!(*warp >= 0.0 && *warp <= 0.5)) return Error{"--warp must be from 0 to 0.5"};
    o.warp = *warp;
  }
  if (auto r = parsed.get("--rhythm-weight")) {
    Result<double> rhythm = read_number("--rhythm-weight", *r);
    if (!rhythm) return rhythm.error();
    if (!(*rhythm >= 0.0 && *rhythm <= 1000.0)) {
      return Error{"--rhythm-weight must be a number from 0 to 1000"};
    }
    o.rhythm = *rhythm;
  }
  for (auto [option, value] :
       {std::pair{"--bpm", &o.beats.bpm}, std::pair{"--offset", &o.beats.downbeat}}) {
    if (auto text = parsed.get(option)) {
      Result<double> number = read_number(option, *text);
      if (!number) return number.error();
      *value = *number;
    }
  }
  if (o.beats.bpm && !(*o.beats.bpm >= kMinBpm && *o.beats.bpm <= kMaxBpm)) {
    return Error{"--bpm must be in [20, 400]"};
  }
  int64_t meter = kDefaultBeatsPerBar;
  if (Status s = read_whole_number(parsed, "--meter", 1, 16, meter); !s) return s;
  o.beats.beats_per_bar = static_cast<int>(meter);
  return Ok{};
}

}  // namespace

void add_music_names(std::set<std::string>& valued) {
  valued.insert({"--music", "--music-section", "--cut-on", "--warp", "--rhythm-weight", "--bpm",
                 "--meter", "--offset"});
}

Result<std::optional<MusicRequest>> read_music_request(const ParsedArgs& parsed) {
  const std::optional<std::string> track = parsed.get("--music");
  if (!track) {
    for (const char* option : {"--music-section", "--cut-on", "--warp", "--rhythm-weight", "--bpm",
                               "--meter", "--offset"}) {
      if (parsed.get(option)) return Error{std::string(option) + " is for --music"};
    }
    return std::optional<MusicRequest>();
  }
  MusicRequest r;
  r.track = *track;
  if (auto s = parsed.get("--music-section")) {
    if (Status st = read_section(*s, r.options); !st) return st.error();
  }
  if (auto c = parsed.get("--cut-on")) {
    if (*c != "beats" && *c != "bars") return Error{"--cut-on expects beats or bars"};
    r.options.cut_on = *c == "bars" ? CutOn::bars : CutOn::beats;
  }
  if (Status s = read_music_numbers(parsed, r.options); !s) return s.error();
  return std::optional<MusicRequest>(std::move(r));
}

Result<MusicTiming> open_music(const MusicRequest& request) {
  Result<AudioTrack> track = read_audio_file(request.track);
  if (!track) return track.error();
  Result<MusicTiming> timing = music_timing(*track, request.options);
  if (!timing) return Error{timing.error().message + " (--bpm X gives a fixed grid)"};
  return timing;
}

Status save_music_dance(const MusicDance& dance, const MusicTiming& timing, const std::string& path,
                        const std::string& name, bool mesh, double units_per_metre) {
  Clip played = played_dance(dance);
  played.name = name;
  ClipExportOptions out;
  out.mesh = mesh;
  out.units_per_metre = units_per_metre;
  out.start_seconds = timing.start;
  return save_clip_file(played, path, out);
}

nlohmann::ordered_json music_synth_json(const MusicRequest& request, const MusicTiming& timing,
                                        const MusicDance& dance, const MusicScores& scores) {
  nlohmann::ordered_json cuts = nlohmann::ordered_json::array();
  const std::vector<double>& on = timing.cuts.times;
  for (size_t k = 0; k < dance.cut_times.size(); ++k) {
    const double t = dance.cut_times[k];
    const double one[] = {t};
    Result<double> share = cuts_on_beat_share(one, on, 1.0 / 30.0);
    cuts.push_back({{"dance_time", t},
                    {"own_time", dance.cut_source_times[k]},
                    {"track_time", timing.start + t},
                    {"on_beat", share && *share > 0.0}});
  }
  std::vector<double> used;
  for (const double b : on) used.push_back(timing.start + b);
  const double played = dance.warp.at(dance.baked.frame_count / 30.0);
  return {{"track", request.track},
          {"section", {timing.start, timing.end}},
          {"bpm", timing.beats.grid.bpm},
          {"grid", timing.beats.grid.fixed ? "fixed" : "tracked"},
          {"cut_on", request.options.cut_on == CutOn::bars ? "bars" : "beats"},
          {"warp", timing.cuts.warp},
          {"rhythm_weight", timing.cuts.rhythm},
          {"seconds", played},
          {"beat_times", used},
          {"cuts", std::move(cuts)},
          {"cuts_off_music", dance.stats.cuts_off_music},
          {"kinematic_beats", dance.kinematic.size()},
          {"warped_beats", dance.matched.size()},
          {"bas", scores.bas},
          {"bas_unwarped", scores.bas_unwarped},
          {"cuts_on_beat_share", scores.cuts_on_beat_share},
          {"sigma", kBeatAlignSigma},
          {"fps", 30}};
}

}  // namespace ks::cli
