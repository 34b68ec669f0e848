// kinesphere-cli beats: the tempo, beats and bars of click tracks made here and of the recorded
// piece, the BPM override, and the one-line errors.

#include <doctest/doctest.h>

#include <random>

#include <nlohmann/json.hpp>

#include "tests/core/audio/audio_fixtures.h"
#include "tests/test_support.h"

using namespace ks;
using nlohmann::json;

namespace {

// 20 s of clicks at 120 BPM from 0.25 s, as a FLAC file.
const std::string& clicks_file() {
  static const std::string path =
      test::write_clicks("beats_cli.flac", steady_beats(0.25, 120.0, 20.0), 20.0);
  return path;
}

json beats_json(const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"beats", clicks_file(), "--json"};
  args.insert(args.end(), extra.begin(), extra.end());
  test::CommandResult r = test::run_cli(args);
  REQUIRE(r.exit_code == 0);
  return json::parse(r.out);
}

// The command fails with exit 1 and one line on stderr starting with `start`.
void check_one_line_error(const std::vector<std::string>& args, const std::string& start) {
  test::CommandResult r = test::run_cli(args);
  CAPTURE(r.err);
  CHECK(r.exit_code == 1);
  CHECK(r.err.rfind(start, 0) == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
}

}  // namespace

TEST_CASE("beats: usage errors exit 2") {
  CHECK(test::run_cli({"beats"}).exit_code == 2);
  CHECK(test::run_cli({"beats", "a.wav", "b.wav"}).exit_code == 2);
  CHECK(test::run_cli({"beats", "a.wav", "--meter", "0"}).exit_code == 2);
  CHECK(test::run_cli({"beats", "a.wav", "--meter", "2.5"}).exit_code == 2);
  CHECK(test::run_cli({"beats", "a.wav", "--bpm", "fast"}).exit_code == 2);
  CHECK(test::run_cli({"beats", "a.wav", "--bpm", "1000"}).exit_code == 2);
  CHECK(test::run_cli({"beats", "a.wav", "--swing"}).exit_code == 2);
}

TEST_CASE("beats: a 120 BPM click track, its beats within 10 ms and bars of four") {
  const json j = beats_json({});
  CHECK(j["grid"] == "tracked");
  CHECK(std::abs(j["bpm"].get<double>() - 120.0) <= 0.5);
  CHECK(j["seconds"].get<double>() == doctest::Approx(20.0));
  CHECK(j["sample_rate"] == 44100);
  CHECK(j["beats_per_bar"] == 4);
  const auto beats = j["beats"].get<std::vector<double>>();
  const std::vector<double> clicks = steady_beats(0.25, 120.0, 20.0);
  CHECK(test::worst_distance(beats, clicks) <= 0.010);
  CHECK(beats.size() >= 38);
  const auto bars = j["bars"].get<std::vector<double>>();
  REQUIRE(bars.size() >= 9);
  for (size_t i = 0; i < bars.size(); ++i) CHECK(bars[i] == beats[4 * i]);
  CHECK(j["tracked"]["periodicity"].get<double>() > 0.8);
}

TEST_CASE("beats: --bpm makes a fixed grid, --offset its downbeat, --meter its bars") {
  const json j = beats_json({"--bpm", "120", "--offset", "1.25", "--meter", "3"});
  CHECK(j["grid"] == "fixed");
  CHECK(j["bpm"] == 120.0);
  const auto beats = j["beats"].get<std::vector<double>>();
  REQUIRE(beats.size() == 40);  // 0.25, 0.75, ..., 19.75
  for (size_t i = 0; i < beats.size(); ++i) CHECK(beats[i] == doctest::Approx(0.25 + 0.5 * i));
  // 1.25 s is beat 2: bars at beats 2, 5, 8, ...
  CHECK(j["first_downbeat"] == 2);
  CHECK(j["bars"][0].get<double>() == doctest::Approx(1.25));
  CHECK(j["bars"][1].get<double>() == doctest::Approx(2.75));
  CHECK(j["tracked"]["bpm"].get<double>() == doctest::Approx(120.0).epsilon(0.004));
}

TEST_CASE("beats: the text report names the track, the tempo, the beats and the bars") {
  test::CommandResult r = test::run_cli({"beats", clicks_file()});
  REQUIRE(r.exit_code == 0);
  CHECK(test::contains(r.out, clicks_file() + ": 20.00 s, 44100 Hz, 1 channel\n"));
  CHECK(test::contains(r.out, "tempo 120.0"));
  CHECK(test::contains(r.out, "tracked (periodicity 0.9"));
  CHECK(test::contains(r.out, "bars of 4 from beat 1\n"));
  CHECK(test::contains(r.out, "\nbeats: 0.25"));
}

TEST_CASE("beats: broken and beatless tracks fail on one line, --bpm still gives a grid") {
  check_one_line_error({"beats", test::temp_path("absent.ogg")},
                       test::temp_path("absent.ogg") + ": no such file");
  const std::string text = test::temp_text_file("beats_text.mp3", "not audio\n");
  check_one_line_error({"beats", text}, text + ": not a readable audio file");
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-0.3f, 0.3f);
  std::vector<float> noise(10 * test::kTestRate);
  for (float& v : noise) v = u(rng);
  const std::string noisy = test::write_temp_audio("beats_noise.wav", noise);
  check_one_line_error({"beats", noisy}, noisy + ": too irregular to find beats");
  test::CommandResult fixed = test::run_cli({"beats", noisy, "--bpm", "100", "--json"});
  CHECK(fixed.exit_code == 0);
  CHECK(fixed.err.rfind("note: " + noisy + ": too irregular", 0) == 0);
  const json j = json::parse(fixed.out);
  CHECK(j["grid"] == "fixed");
  CHECK(j["tracked"].is_null());
  CHECK(j["beats"].size() == 17);  // 0, 0.6, ..., 9.6
}

TEST_CASE("beats: the recorded piece at 140 BPM") {
  KS_REQUIRE_MUSIC();
  test::CommandResult r = test::run_cli({"beats", test::music_track(), "--json"});
  REQUIRE(r.exit_code == 0);
  const json j = json::parse(r.out);
  CHECK(std::abs(j["bpm"].get<double>() - 140.0) <= 0.5);
  CHECK(j["seconds"].get<double>() == doctest::Approx(2419198.0 / 44100.0));
  MESSAGE("recorded piece: " << j["bpm"].get<double>() << " BPM, " << j["beats"].size()
                             << " beats, " << j["bars"].size() << " bars");
}
