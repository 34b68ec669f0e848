// Reading and writing audio files: the four formats, the mono mix, and the one-line errors of
// broken and unsupported files.

#include <doctest/doctest.h>

#include <sndfile.h>

#include <cmath>
#include <numbers>

#include "core/audio/audio_track.h"
#include "tests/core/audio/audio_fixtures.h"

using namespace ks;

// libsndfile 1.2.0 does not free the Vorbis stream information of an OGG file whose headers are
// cut short when it fails to open it (5784 bytes a file): the sanitizer build's leak check is
// told so, in this program only.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:vorbis_info_init\n";
}

namespace {

// Two seconds of a 440 Hz tone at half scale.
std::vector<float> tone() {
  std::vector<float> s(2 * test::kTestRate);
  for (size_t i = 0; i < s.size(); ++i) {
    s[i] = static_cast<float>(0.5 * std::sin(2.0 * std::numbers::pi * 440.0 * i / test::kTestRate));
  }
  return s;
}

// The tone written as `ext` and read back: mono, at the rate and length written.
AudioTrack tone_read_back(const std::string& ext, const std::vector<float>& s) {
  Result<AudioTrack> r = read_audio_file(test::write_temp_audio("tone" + ext, s));
  REQUIRE(r.ok());
  CHECK(r->sample_rate == test::kTestRate);
  CHECK(r->channels == 1);
  REQUIRE(r->samples.size() == s.size());
  CHECK(r->seconds() == doctest::Approx(2.0));
  return std::move(*r);
}

// The error of reading `path`, which must fail on one line that starts with the path.
std::string read_error(const std::string& path) {
  Result<AudioTrack> r = read_audio_file(path);
  REQUIRE_FALSE(r.ok());
  const std::string& m = r.error().message;
  CHECK(m.rfind(path + ": ", 0) == 0);
  CHECK(m.find('\n') == std::string::npos);
  return m;
}

}  // namespace

TEST_CASE("WAV and FLAC read back every sample written, within 16-bit rounding") {
  const std::vector<float> s = tone();
  for (const char* ext : {".wav", ".flac"}) {
    CAPTURE(ext);
    const AudioTrack r = tone_read_back(ext, s);
    float worst = 0.0f;
    for (size_t i = 0; i < s.size(); ++i) worst = std::max(worst, std::abs(r.samples[i] - s[i]));
    CHECK(worst <= 1.0f / 32768.0f);
  }
}

TEST_CASE("OGG Vorbis and MP3 read back the written length and the tone") {
  const std::vector<float> s = tone();
  for (const char* ext : {".ogg", ".mp3"}) {
    CAPTURE(ext);
    const AudioTrack r = tone_read_back(ext, s);
    // Lossy: the tone's energy comes back (the RMS of 0.5 sin is 0.5 / sqrt 2).
    double energy = 0.0;
    for (const float v : r.samples) energy += static_cast<double>(v) * v;
    CHECK(std::sqrt(energy / s.size()) == doctest::Approx(0.5 / std::sqrt(2.0)).epsilon(0.02));
  }
}

TEST_CASE("a stereo file is read as the mean of its channels") {
  const std::string path = test::remove_at_exit(test::temp_path("stereo.wav"));
  SF_INFO info{};
  info.samplerate = 8000;
  info.channels = 2;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
  REQUIRE(f != nullptr);
  const float frames[] = {0.5f, -0.25f, 0.25f, 0.25f, -1.0f, 0.0f};  // left, right
  CHECK(sf_writef_float(f, frames, 3) == 3);
  sf_close(f);
  Result<AudioTrack> r = read_audio_file(path);
  REQUIRE(r.ok());
  CHECK(r->channels == 2);
  CHECK(r->sample_rate == 8000);
  REQUIRE(r->samples.size() == 3);
  // Within 16-bit rounding (libsndfile writes floats scaled by 32767 and reads them by 32768).
  const float expected[] = {0.125f, 0.25f, -0.5f};
  for (int i = 0; i < 3; ++i) CHECK(r->samples[i] == doctest::Approx(expected[i]).epsilon(1e-4));
}

TEST_CASE("missing, empty, text and cut-short files fail on one line naming the file") {
  CHECK(test::contains(read_error(test::temp_path("absent.wav")), "no such file"));
  CHECK(test::contains(read_error(test::temp_text_file("empty.ogg", "")),
                       "not a readable audio file"));
  CHECK(test::contains(read_error(test::temp_text_file("text.wav", "RIFF, but not really\n")),
                       "not a readable audio file"));
  CHECK(test::contains(read_error(test::temp_text_file("text.mp3", "plain text\n")),
                       "not a readable audio file (no MPEG audio header)"));
  const std::vector<float> s = tone();
  for (const char* ext : {".flac", ".ogg", ".mp3"}) {
    CAPTURE(ext);
    const std::string whole = test::write_temp_audio(std::string("whole") + ext, s);
    const size_t half = std::filesystem::file_size(whole) / 2;
    read_error(test::truncated_copy(whole, std::string("half") + ext, half));
    read_error(test::truncated_copy(whole, std::string("header") + ext, 30));
  }
}

TEST_CASE("writing refuses other extensions and rates, naming the file") {
  const std::vector<float> s(100, 0.0f);
  Status aiff = write_audio_file(test::temp_path("x.aiff"), s, 44100);
  REQUIRE_FALSE(aiff.ok());
  CHECK(test::contains(aiff.error().message, "x.aiff: audio is written as"));
  Status rate = write_audio_file(test::temp_path("x.wav"), s, 96000);
  REQUIRE_FALSE(rate.ok());
  CHECK(test::contains(rate.error().message, "96000 is outside [8000, 48000]"));
  Status folder = write_audio_file(test::temp_path("no_such_folder/x.wav"), s, 44100);
  REQUIRE_FALSE(folder.ok());
  CHECK(test::contains(folder.error().message, "no_such_folder/x.wav: cannot write audio"));
}
