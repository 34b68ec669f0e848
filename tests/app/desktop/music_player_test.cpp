// The music of the desktop program on generated click tracks: beats found in the section, the
// transport following the music's clock (scrub, pause, speed, loop), the waveform's outline,
// and the messages for a broken file and a track without beats.

#include "app/desktop/music_player.h"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/audio/click_track.h"
#include "tests/test_support.h"

using ks::desktop::MusicClockKind;
using ks::desktop::MusicPlayer;

namespace {

// A 120 BPM click track of `seconds`, first click at 0.5 s, written as WAV.
std::string click_file(const std::string& name, double seconds) {
  const std::string path = ks::test::temp_path(name);
  const std::vector<double> beats = ks::steady_beats(0.5, 120.0, seconds);
  REQUIRE(ks::write_audio_file(path, ks::click_track(beats, seconds, 22050), 22050));
  return path;
}

}  // namespace

TEST_CASE("a 120 BPM click track: beats every half second of the section, in dance time") {
  const std::string path = click_file("ks_music_player_120.wav", 20.0);
  MusicPlayer player;
  ks::MusicDanceOptions options;
  options.section_start = 2.0;
  options.section_end = 12.0;
  REQUIRE(player.open(path, options, MusicClockKind::stepped));
  const ks::MusicTiming& t = player.timing();
  CHECK(t.beats.grid.bpm == doctest::Approx(120.0).epsilon(0.004));
  // Beats at 0.5 + k/2 s: 2.0 ... 12.0 in the section, dance times 0, 0.5, ..., 10.
  REQUIRE(t.section_beats.size() >= 20);
  CHECK(std::abs(t.section_beats[1] - 0.5) < 0.01);
  CHECK(player.peaks().size() == 1000);  // 10 s at 100 slices a second
  CHECK(player.take_notice() == "music: no audio device: a silent clock stepped by the frame");
  CHECK(player.take_notice().empty());
  std::filesystem::remove(path);
}

TEST_CASE("the transport shows the music's time through scrub, pause, speed and loop") {
  const std::string path = click_file("ks_music_player_follow.wav", 12.0);
  MusicPlayer player;
  ks::MusicDanceOptions options;
  options.section_start = 2.0;
  options.section_end = 10.0;  // 8 s: 240 frames
  REQUIRE(player.open(path, options, MusicClockKind::stepped));
  ks::ui::Transport transport;
  transport.load(300, 30.0);  // a dance longer than the section
  for (int i = 0; i < 60; ++i) player.follow(transport, 1.0 / 30.0);
  // Each call is one frame of time after the user's input: 60 frames from 0.
  CHECK(transport.frame() == 60);
  CHECK(player.dance_seconds() == doctest::Approx(2.0));
  transport.seek(150);  // the user scrubs
  player.follow(transport, 1.0 / 30.0);
  CHECK(transport.frame() == 151);  // from 150, one frame on
  transport.toggle_playing();       // pause
  for (int i = 0; i < 30; ++i) player.follow(transport, 1.0 / 30.0);
  CHECK(transport.frame() == 151);
  transport.toggle_playing();
  transport.set_speed(2.0);
  for (int i = 0; i < 30; ++i) player.follow(transport, 1.0 / 30.0);
  // 30 frames at speed 2: 151 + 60.
  CHECK(transport.frame() == 211);
  for (int i = 0; i < 30; ++i) player.follow(transport, 1.0 / 30.0);
  // 60 frames on from 211 pass the section's end (240) and loop to 271 - 240.
  CHECK(transport.frame() == 31);
  transport.set_loop(false);
  for (int i = 0; i < 200; ++i) player.follow(transport, 1.0 / 30.0);
  // Without loop the music stops at the section's end and the transport with it.
  CHECK_FALSE(transport.playing());
  CHECK(transport.frame() == 240);
  std::filesystem::remove(path);
}

TEST_CASE("the waveform's outline is the loudest sample of each slice") {
  const std::vector<float> samples = {0.1f, -0.5f, 0.2f, 0.0f, 0.3f, -0.1f, 0.9f, 0.4f};
  // 8 samples at 4 Hz: 2 s; slices of 0.5 s hold two samples each.
  const std::vector<float> peaks = ks::desktop::waveform_peaks(samples, 4, 0.0, 2.0, 4);
  CHECK(peaks == std::vector<float>{0.5f, 0.2f, 0.3f, 0.9f});
  CHECK(ks::desktop::waveform_peaks(samples, 4, 1.0, 1.0, 3) == std::vector<float>(3, 0.0f));
}

TEST_CASE("a broken file is refused with its name and the player stays as it was") {
  const std::string path = ks::test::temp_path("ks_not_audio.ogg");
  std::ofstream(path) << "this is not audio";
  MusicPlayer player;
  const ks::Status opened = player.open(path, {}, MusicClockKind::stepped);
  REQUIRE_FALSE(opened);
  CHECK(opened.error().message.find("ks_not_audio.ogg") != std::string::npos);
  CHECK_FALSE(player.open());
  std::filesystem::remove(path);
}

TEST_CASE("a silent track has no beats to find: a fixed 120 BPM grid, and it says so") {
  const std::string path = ks::test::temp_path("ks_music_silence.wav");
  REQUIRE(ks::write_audio_file(path, std::vector<float>(22050 * 8, 0.0f), 22050));
  MusicPlayer player;
  REQUIRE(player.open(path, {}, MusicClockKind::stepped));
  CHECK(player.timing().beats.grid.fixed);
  CHECK(player.timing().beats.grid.bpm == 120.0);
  CHECK(player.take_notice().find("no beats found — using a fixed BPM grid") != std::string::npos);
  std::filesystem::remove(path);
}
