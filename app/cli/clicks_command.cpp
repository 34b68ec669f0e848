// kinesphere-cli clicks: a click track at a steady tempo (a metronome to hear a grid by, and the
// exact beats the music figures are measured on), written as WAV, FLAC, OGG or MP3 at 44.1 kHz.

#include <cstdio>

#include "app/cli/args.h"
#include "app/cli/command_steps.h"
#include "app/cli/commands.h"
#include "core/audio/audio_track.h"
#include "core/audio/beat_grid.h"
#include "core/audio/click_track.h"

namespace ks::cli {

namespace {

constexpr const char* kClicksName = "clicks";
constexpr int kClickRate = 44100;

}  // namespace

int clicks_command(const Args& args) {
  Result<ParsedArgs> parsed = read_args(args, {}, {"-o", "--bpm", "--seconds", "--offset"});
  if (!parsed) return report_failure(usage_failure(kClicksName, parsed.error().message));
  const auto out = parsed->get("-o");
  const auto bpm_text = parsed->get("--bpm");
  if (!parsed->positional.empty() || !out || !bpm_text)
    return report_failure(usage_line_failure(kClicksName));
  double values[3] = {0.0, 60.0, 0.0};  // bpm, seconds, offset
  const char* names[3] = {"--bpm", "--seconds", "--offset"};
  for (int i = 0; i < 3; ++i) {
    const auto text = parsed->get(names[i]);
    if (!text) continue;
    Result<double> v = read_number(names[i], *text);
    if (!v) return report_failure(usage_failure(kClicksName, v.error().message));
    values[i] = *v;
  }
  const double bpm = values[0], seconds = values[1], offset = values[2];
  if (!(bpm >= kMinBpm && bpm <= kMaxBpm)) {
    return report_failure(usage_failure(kClicksName, "--bpm must be in [20, 400]"));
  }
  if (!(seconds > 0.0 && seconds <= 3600.0)) {
    return report_failure(
        usage_failure(kClicksName, "--seconds must be positive (at most an hour)"));
  }
  if (!(offset >= 0.0 && offset < seconds)) {
    return report_failure(usage_failure(kClicksName, "--offset must be in [0, --seconds)"));
  }
  const std::vector<double> beats = steady_beats(offset, bpm, seconds);
  if (Status s = write_audio_file(*out, click_track(beats, seconds, kClickRate), kClickRate); !s) {
    return report_failure(file_failure(s.error().message));
  }
  std::printf("%s: %zu clicks at %.2f BPM from %.3f s, %.2f s\n", out->c_str(), beats.size(), bpm,
              offset, seconds);
  return 0;
}

}  // namespace ks::cli
