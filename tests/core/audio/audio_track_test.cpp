// Reading and writing audio files: the four formats, the mono mix, and the one-line errors of
// broken and unsupported files.

#include <doctest/doctest.h>

#include <sndfile.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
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

// A FLAC file of a STREAMINFO header and no audio frames, whose header declares `frames` frames
// of 16-bit mono at `rate` (the bit layout of the FLAC format's STREAMINFO block).
std::string flac_header_only(const std::string& name, unsigned rate, std::uint64_t frames) {
  std::string bytes = "fLaC";
  bytes += std::string("\x80\x00\x00\x22", 4);  // the last metadata block: STREAMINFO, 34 bytes
  bytes += std::string("\x10\x00\x10\x00", 4);  // block sizes 4096 … 4096
  bytes += std::string(6, '\0');                // frame sizes unknown
  // 20 bits of rate, 3 of channels − 1 (mono: 0), 5 of bits − 1 (15), 36 of total frames.
  const std::uint64_t packed = (std::uint64_t{rate} << 44) | (std::uint64_t{15} << 36) | frames;
  for (int shift = 56; shift >= 0; shift -= 8) bytes += static_cast<char>(packed >> shift);
  bytes += std::string(16, '\0');  // no MD5 signature
  const std::string path = test::remove_at_exit(test::temp_path(name));
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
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

TEST_CASE("a header claiming a long stream is refused without reserving the samples it claims") {
  // 46 bytes declaring 3000 s at 96 kHz: 288 M samples, 1.15 GB of floats if taken at its word.
  const std::string path = flac_header_only("claims_3000_s.flac", 96000, 288'000'000);
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  MESSAGE("the address space limit is skipped: a sanitizer's shadow memory does not fit under it");
  CHECK(test::contains(read_error(path), "no audio samples"));
#else
  // Read in a child whose address space may grow by 512 MB only: reserving what the header claims
  // would throw there.
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    rlimit limit{};
    ::getrlimit(RLIMIT_AS, &limit);
    std::ifstream status("/proc/self/statm");
    long pages = 0;
    status >> pages;
    limit.rlim_cur = static_cast<rlim_t>(pages) * ::sysconf(_SC_PAGESIZE) + (512L << 20);
    ::setrlimit(RLIMIT_AS, &limit);
    const Result<AudioTrack> r = read_audio_file(path);
    ::_exit(!r.ok() && r.error().message.find("no audio samples") != std::string::npos ? 0 : 1);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
#endif
}

TEST_CASE("a sample rate above 96 kHz is refused, naming the file and the rate") {
  const std::string path = flac_header_only("rate_487424.flac", 487424, 1000);
  CHECK(test::contains(read_error(path), "sample rate 487424 Hz is above 96000 Hz"));
}
