// The music and the dance on one clock, checked with a fake audio device: a test-driven clock
// that counts the samples it has pulled from the playback, as a device callback does. The track
// is a ramp (sample i holds i / n), so every sample heard says which track time it came from,
// independently of the code that chose it.

#include "app/desktop/music_playback.h"

#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "app/desktop/audio_clock.h"

using ks::AudioTrack;
using ks::desktop::MusicPlayback;

namespace {

constexpr int kRampRate = 8000;
constexpr double kRampSeconds = 20.0;

std::shared_ptr<const AudioTrack> ramp_track() {
  auto track = std::make_shared<AudioTrack>();
  track->sample_rate = kRampRate;
  track->channels = 1;
  const auto n = static_cast<size_t>(kRampSeconds * kRampRate);
  track->samples.resize(n);
  for (size_t i = 0; i < n; ++i) track->samples[i] = static_cast<float>(i) / n;
  return track;
}

// The track time a ramp sample came from.
double heard_time(float sample) {
  return sample * kRampSeconds;
}

// A device: its clock is the samples it has pulled, in buffers, from the playback.
struct FakeAudioDevice {
  explicit FakeAudioDevice(const MusicPlayback& p) : playback(p) {}
  const MusicPlayback& playback;
  int64_t pulled = 0;
  std::vector<float> heard;  // every sample pulled, in order

  double clock() const { return static_cast<double>(pulled) / kRampRate; }
  void pull(int frames) {
    std::vector<float> buffer(frames);
    playback.render(buffer, kRampRate, clock());
    heard.insert(heard.end(), buffer.begin(), buffer.end());
    pulled += frames;
  }
  // Runs until the clock reaches `seconds` in buffers of 256 samples (the last one shorter).
  void run_to(double seconds) {
    const auto target = static_cast<int64_t>(std::llround(seconds * kRampRate));
    while (pulled < target) pull(static_cast<int>(std::min<int64_t>(256, target - pulled)));
  }
  // The track time of the sample heard at `seconds` of the clock.
  double heard_at(double seconds) const {
    return heard_time(heard[static_cast<size_t>(std::llround(seconds * kRampRate))]);
  }
};

}  // namespace

TEST_CASE("play, pause, seek, speed and loop: the samples heard are the dance's time") {
  MusicPlayback playback(ramp_track(), 5.0, 20.0);  // a section of 15 s
  FakeAudioDevice device(playback);
  const double one_sample = 1.0 / kRampRate + 1e-6;
  playback.play(0.0);
  device.run_to(4.0);
  // 4 s at speed 1 from the section's start: track 9 s.
  CHECK(playback.position(device.clock()) == doctest::Approx(9.0));
  CHECK(std::abs(device.heard_at(3.999) - 8.999) < one_sample);
  playback.pause(device.clock());
  device.run_to(6.0);
  CHECK(playback.position(device.clock()) == doctest::Approx(9.0));
  CHECK(device.heard_at(5.0) == 0.0);  // silence while paused
  playback.seek(12.0, device.clock());
  playback.play(device.clock());
  device.run_to(8.0);
  CHECK(std::abs(device.heard_at(7.0) - 13.0) < one_sample);  // 12 + 1 s
  playback.set_speed(2.0, device.clock());
  device.run_to(12.0);
  // From 14 at speed 2: 18 at clock 10, the end (20) at 11, wrapped to 5; 7 at clock 12.
  CHECK(std::abs(device.heard_at(10.0) - 18.0) < 2 * one_sample);
  CHECK(std::abs(device.heard_at(11.5) - 6.0) < 2 * one_sample);
  CHECK(playback.position(device.clock()) == doctest::Approx(7.0));
  playback.set_loop(false, device.clock());
  playback.set_speed(1.0, device.clock());
  device.run_to(30.0);
  // 13 s at speed 1 from 7 reach the end at clock 25; it stops there and stays silent.
  CHECK(std::abs(device.heard_at(24.5) - 19.5) < one_sample);
  CHECK(device.heard_at(25.5) == 0.0);
  CHECK(playback.position(device.clock()) == doctest::Approx(20.0));
  CHECK_FALSE(playback.playing(device.clock()));
  playback.play(device.clock());  // play at the end without loop starts the section over
  CHECK(playback.position(device.clock()) == doctest::Approx(5.0));
}

TEST_CASE("drift over five minutes on a device clock 500 ppm slow stays under one frame") {
  // UI frames every 1/60 s of wall time; the device plays 500 ppm slower than the wall clock
  // (its crystal is off), in buffers of 256. The dance reads its time from the device clock
  // each frame; the sample heard at that moment is the one the device has reached.
  MusicPlayback playback(ramp_track(), 0.0, kRampSeconds);
  FakeAudioDevice device(playback);
  playback.play(0.0);
  const double device_per_wall = 1.0 - 500e-6;
  double worst_audio_clock = 0.0, worst_wall_clock = 0.0;
  for (int frame = 1; frame <= 5 * 60 * 60; ++frame) {
    const double wall = frame / 60.0;
    device.run_to(wall * device_per_wall + 0.05);  // the device renders ahead of what is heard
    const double at =
        std::floor(wall * device_per_wall * kRampRate) / kRampRate;  // the sample heard
    const double heard = device.heard_at(at);
    auto circular = [](double a, double b) {
      const double d = std::fmod(std::abs(a - b), kRampSeconds);
      return std::min(d, kRampSeconds - d);
    };
    worst_audio_clock = std::max(worst_audio_clock, circular(playback.position(at), heard));
    worst_wall_clock = std::max(worst_wall_clock, circular(std::fmod(wall, kRampSeconds), heard));
  }
  CHECK(worst_audio_clock < 1.0 / 30.0);
  CHECK(worst_audio_clock < 2.0 / kRampRate);
  // A dance timed by the wall clock instead would be 300 s × 500e-6 = 0.15 s (4.5 frames) off.
  CHECK(worst_wall_clock == doctest::Approx(0.15).epsilon(0.01));
}

TEST_CASE("a playback without a track is silent and stays at zero") {
  MusicPlayback playback;
  playback.play(0.0);
  std::vector<float> out(16, 1.0f);
  playback.render(out, kRampRate, 1.0);
  CHECK(playback.position(1.0) == 0.0);
  CHECK_FALSE(playback.playing(1.0));
  for (float s : out) CHECK(s == 0.0f);
}

TEST_CASE("the stepped clock moves only by its steps and says it is silent") {
  ks::desktop::SteppedClock clock;
  CHECK(clock.seconds() == 0.0);
  clock.step(0.25);
  clock.step(0.25);
  CHECK(clock.seconds() == 0.5);
  CHECK_FALSE(clock.on_device());
}

TEST_CASE("without a track no device is opened: a silent clock that says why") {
  MusicPlayback playback;
  const std::unique_ptr<ks::desktop::AudioClock> clock = ks::desktop::open_audio_clock(playback);
  CHECK_FALSE(clock->on_device());
  CHECK(clock->description() == "no audio device (no track): the music plays on a silent clock");
  const double before = clock->seconds();
  CHECK(clock->seconds() >= before);
}
