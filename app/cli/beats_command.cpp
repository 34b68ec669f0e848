// kinesphere-cli beats: the tempo, beats and bars of an audio file (WAV, FLAC, OGG/Vorbis or
// MP3) as the composer will use them: the tracked beats, or with --bpm a fixed grid (in phase
// with the tracked beats unless --offset gives the downbeat), bars of --meter beats.

#include "app/cli/beats_command.h"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "app/cli/args.h"
#include "app/cli/command_table.h"

namespace ks::cli {

namespace {

constexpr const char* kBeatsName = "beats";

// Reads --bpm and --offset into the optional fields they set.
Status read_optional_numbers(const ParsedArgs& parsed, MusicBeatOptions& o) {
  for (auto [option, value] : {std::pair{"--bpm", &o.bpm}, std::pair{"--offset", &o.downbeat}}) {
    const std::optional<std::string> text = parsed.get(option);
    if (!text) continue;
    Result<double> number = read_number(option, *text);
    if (!number) return number.error();
    *value = *number;
  }
  if (o.bpm && !(*o.bpm >= kMinBpm && *o.bpm <= kMaxBpm)) {
    return Error{"--bpm must be in [20, 400]"};
  }
  return Ok{};
}

void print_times(const char* label, const std::vector<double>& times) {
  std::printf("%s:", label);
  for (const double t : times) std::printf(" %.3f", t);
  std::printf("\n");
}

nlohmann::ordered_json tracked_json(const MusicBeats& m) {
  if (!m.tracked) return nullptr;
  const BeatTrack& t = *m.tracked;
  return {{"bpm", t.bpm},
          {"beats", t.beats.size()},
          {"filled_in", t.filled_in},
          {"periodicity", t.periodicity},
          {"peak_db", t.peak_db}};
}

void print_json(const BeatsOptions& o, const BeatsReport& r) {
  const BeatGrid& g = r.beats.grid;
  nlohmann::ordered_json j = {{"track", o.track},
                              {"seconds", r.seconds},
                              {"sample_rate", r.sample_rate},
                              {"channels", r.channels},
                              {"bpm", g.bpm},
                              {"grid", g.fixed ? "fixed" : "tracked"},
                              {"beats_per_bar", g.beats_per_bar},
                              {"first_downbeat", g.first_downbeat},
                              {"beats", g.beats},
                              {"bars", g.bars},
                              {"tracked", tracked_json(r.beats)}};
  if (!r.beats.tracking_problem.empty()) j["note"] = r.beats.tracking_problem;
  std::printf("%s\n", j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
}

void print_text(const BeatsOptions& o, const BeatsReport& r) {
  const BeatGrid& g = r.beats.grid;
  std::printf("%s: %.2f s, %d Hz, %d channel%s\n", o.track.c_str(), r.seconds, r.sample_rate,
              r.channels, r.channels == 1 ? "" : "s");
  if (g.fixed && r.beats.tracked) {
    std::printf("tempo %.2f BPM, a fixed grid (tracked: %.2f BPM)\n", g.bpm, r.beats.tracked->bpm);
  } else if (g.fixed) {
    std::printf("tempo %.2f BPM, a fixed grid\n", g.bpm);
  } else {
    std::printf("tempo %.2f BPM, tracked (periodicity %.3f)\n", g.bpm,
                r.beats.tracked->periodicity);
  }
  std::printf("%zu beats, %zu bars of %d from beat %d\n", g.beats.size(), g.bars.size(),
              g.beats_per_bar, g.first_downbeat + 1);
  print_times("bars", g.bars);
  print_times("beats", g.beats);
}

}  // namespace

Outcome<BeatsOptions> parse_beats_options(const Args& args) {
  Result<ParsedArgs> parsed = read_args(args, {"--json"}, {"--bpm", "--meter", "--offset"});
  if (!parsed) return usage_failure(kBeatsName, parsed.error().message);
  if (parsed->positional.size() != 1) return usage_line_failure(kBeatsName);
  BeatsOptions o;
  o.track = parsed->positional[0];
  o.json = parsed->has("--json");
  int64_t meter = kDefaultBeatsPerBar;
  if (Status s = read_whole_number(*parsed, "--meter", 1, 16, meter); !s) {
    return usage_failure(kBeatsName, s.error().message);
  }
  o.music.beats_per_bar = static_cast<int>(meter);
  if (Status s = read_optional_numbers(*parsed, o.music); !s) {
    return usage_failure(kBeatsName, s.error().message);
  }
  return o;
}

Outcome<BeatsReport> run_beats(const BeatsOptions& o) {
  Result<AudioTrack> track = read_audio_file(o.track);
  if (!track) return file_failure(track.error().message);
  Result<MusicBeats> beats = music_beats(*track, o.music);
  if (!beats) return file_failure(beats.error().message + " (--bpm X)");
  BeatsReport r;
  r.seconds = track->seconds();
  r.sample_rate = track->sample_rate;
  r.channels = track->channels;
  r.beats = std::move(*beats);
  return r;
}

void print_beats(const BeatsOptions& o, const BeatsReport& r) {
  if (!r.beats.tracking_problem.empty()) {
    std::fprintf(stderr, "note: %s\n", r.beats.tracking_problem.c_str());
  }
  if (o.json) {
    print_json(o, r);
  } else {
    print_text(o, r);
  }
}

int beats_command(const Args& args) {
  return run_steps(args, parse_beats_options, run_beats, print_beats);
}

}  // namespace ks::cli
