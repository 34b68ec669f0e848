#pragma once
// Audio the tests make themselves (the project ships no recorded audio): click tracks at exact
// times in any of the four formats, written to the test process's temporary folder.

#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "core/audio/audio_track.h"
#include "core/audio/click_track.h"
#include "tests/test_support.h"

namespace ks::test {

/// The sample rate of the made tracks.
inline constexpr int kTestRate = 44100;

/// Writes `samples` as temporary file `name` (its extension picks the format), removed when
/// the test program exits; returns its path.
inline std::string write_temp_audio(const std::string& name, std::span<const float> samples,
                                    int rate = kTestRate) {
  const std::string path = remove_at_exit(temp_path(name));
  const Status s = write_audio_file(path, samples, rate);
  REQUIRE_MESSAGE(s.ok(), (s.ok() ? std::string() : s.error().message));
  return path;
}

/// A click track of `seconds` with clicks at `times`, as temporary file `name`.
inline std::string write_clicks(const std::string& name, std::span<const double> times,
                                double seconds) {
  return write_temp_audio(name, click_track(times, seconds, kTestRate));
}

/// The first `bytes` bytes of file `from` as temporary file `name` (a file cut short).
inline std::string truncated_copy(const std::string& from, const std::string& name, size_t bytes) {
  std::ifstream in(from, std::ios::binary);
  std::vector<char> data(bytes);
  in.read(data.data(), static_cast<std::streamsize>(bytes));
  const std::string path = remove_at_exit(temp_path(name));
  std::ofstream(path, std::ios::binary).write(data.data(), in.gcount());
  return path;
}

/// A temporary file `name` holding `text`.
inline std::string temp_text_file(const std::string& name, const std::string& text) {
  const std::string path = remove_at_exit(temp_path(name));
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// The largest distance from each of `found` to the nearest of `expected` (seconds).
inline double worst_distance(std::span<const double> found, std::span<const double> expected) {
  double worst = 0.0;
  for (const double f : found) {
    double best = 1e300;
    for (const double e : expected) best = std::min(best, std::abs(f - e));
    worst = std::max(worst, best);
  }
  return worst;
}

}  // namespace ks::test
