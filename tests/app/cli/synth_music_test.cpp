// kinesphere-cli synth --music and clicks: usage errors; a dance on a 120 BPM click track made by
// `clicks` that lasts the track (or its section), lists the beats it used and puts its cuts on
// them; the played (warped) timing is what .bvh export writes; without warping nothing moves.

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/app/cli/synth_fixtures.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

// 20 s of clicks at 120 BPM from 0.25 s, made once by kinesphere-cli clicks.
const std::string& click_track_120() {
  static const std::string path = [] {
    const std::string p = test::remove_at_exit(test::temp_path("synth_music_120.wav"));
    const test::CommandResult r =
        test::run_cli({"clicks", "-o", p, "--bpm", "120", "--seconds", "20", "--offset", "0.25"});
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    return p;
  }();
  return path;
}

// Distance of `t` to the nearest of 0.25 + 0.5 k.
double off_grid(double t) {
  const double k = std::round((t - 0.25) / 0.5);
  return std::abs(t - (0.25 + 0.5 * k));
}

}  // namespace

TEST_CASE("synth --music: usage errors exit 2 with one line") {
  const std::string out = test::temp_path("synth_music_usage.json");
  const std::vector<std::vector<std::string>> bad = {
      {"a.ksa", "-o", out, "--warp", "0.1"},  // no --music
      {"a.ksa", "-o", out, "--cut-on", "bars"},
      {"a.ksa", "-o", out, "--music", "t.wav", "--transitions", "5"},
      {"a.ksa", "-o", out, "--music", "t.wav", "--seconds", "5"},
      {"a.ksa", "-o", out, "--music", "t.wav", "--policy", "highest"},
      {"a.ksa", "-o", out, "--music", "t.wav", "--warp", "0.7"},
      {"a.ksa", "-o", out, "--music", "t.wav", "--cut-on", "phrases"},
      {"a.ksa", "-o", out, "--music", "t.wav", "--music-section", "5"},
      {"a.ksa", "-o", out, "--music", "t.wav", "--music-section", "8:3"},
      {"a.ksa", "-o", out, "--music", "t.wav", "--bpm", "1000"},
      {"a.ksa", "-o", out, "--music", "t.wav", "--rhythm-weight", "-1"},
  };
  for (const auto& args : bad) {
    std::vector<std::string> all = {"synth"};
    all.insert(all.end(), args.begin(), args.end());
    const test::CommandResult r = test::run_cli(all);
    INFO(args.back());
    CHECK(r.exit_code == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  const test::CommandResult clicks = test::run_cli({"clicks", "-o", out + ".wav", "--bpm", "5"});
  CHECK(clicks.exit_code == 2);
}

TEST_CASE("synth --music: a track that cannot be read or a section outside it exits 1") {
  KS_REQUIRE_CMU();
  const std::string lib = test::cmu_library();
  const std::string out = test::temp_path("synth_music_bad.json");
  test::CommandResult r = test::run_cli({"synth", lib, "--music", "/nonexistent.wav", "-o", out});
  CHECK(r.exit_code == 1);
  CHECK(test::contains(r.err, "/nonexistent.wav"));
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  r = test::run_cli(
      {"synth", lib, "--music", click_track_120(), "--music-section", "10:30", "-o", out});
  CHECK(r.exit_code == 1);
  CHECK(test::contains(r.err, "section"));
}

TEST_CASE("synth --music: the dance lasts the track and cuts on its beats") {
  KS_REQUIRE_CMU();
  const nlohmann::json j = test::synth_output({test::cmu_library(), "--music", click_track_120()});
  const nlohmann::json& m = j["music"];
  CHECK(m["bpm"].get<double>() == doctest::Approx(120.0).epsilon(0.004));
  CHECK(m["seconds"].get<double>() == doctest::Approx(20.0).epsilon(0.005));
  CHECK(m["warp"].get<double>() == 0.15);
  // The beats used are the clicks (within 10 ms).
  REQUIRE(m["beat_times"].size() >= 38);
  for (const auto& b : m["beat_times"]) CHECK(off_grid(b.get<double>()) <= 0.010);
  // Every cut the composer could place on a beat is on one, and most are.
  const nlohmann::json& cuts = m["cuts"];
  REQUIRE(cuts.size() == j["transitions"].size());
  REQUIRE(cuts.size() >= 3);
  int on = 0;
  for (const auto& c : cuts) {
    const double t = c["dance_time"].get<double>();
    if (c["on_beat"].get<bool>()) {
      ++on;
      CHECK(off_grid(t) <= 0.010 + 1.0 / 30.0);
    }
    // The warp keeps the cut within 5 % of the dance's own time since the start.
    CHECK(std::abs(t - c["own_time"].get<double>()) <= 0.05 * c["own_time"].get<double>() + 1e-9);
  }
  CHECK(on >= static_cast<int>(cuts.size()) - 1);
  CHECK(m["bas"].get<double>() >= 0.0);
  CHECK(m["sigma"].get<double>() == 0.05);
}

TEST_CASE("synth --music: a section's length, and no warp leaves every cut where it is") {
  KS_REQUIRE_CMU();
  const nlohmann::json j = test::synth_output({test::cmu_library(), "--music", click_track_120(),
                                               "--music-section", "4:14", "--warp", "0"});
  const nlohmann::json& m = j["music"];
  CHECK(m["seconds"].get<double>() == doctest::Approx(10.0).epsilon(0.01));
  CHECK(j["frames"].get<int>() == doctest::Approx(300).epsilon(0.01));
  for (const auto& c : m["cuts"]) {
    CHECK(c["dance_time"].get<double>() == doctest::Approx(c["own_time"].get<double>()));
    CHECK(c["track_time"].get<double>() == doctest::Approx(c["dance_time"].get<double>() + 4.0));
  }
}

TEST_CASE("synth --music: a .bvh export holds the dance as played") {
  KS_REQUIRE_CMU();
  const std::string bvh = test::remove_at_exit(test::temp_path("synth_music.bvh"));
  const test::CommandResult r =
      test::run_cli({"synth", test::cmu_library(), "--music", click_track_120(), "--music-section",
                     "0:12", "-o", bvh});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  CHECK(test::contains(r.out, "120.0"));
  const nlohmann::json j = test::synth_output(
      {test::cmu_library(), "--music", click_track_120(), "--music-section", "0:12"});
  const std::string text = test::read_text(bvh);
  const size_t at = text.find("Frames:");
  REQUIRE(at != std::string::npos);
  const long frames = std::stol(text.substr(at + 7));
  CHECK(frames == std::lround(j["music"]["seconds"].get<double>() * 30.0));
}

TEST_CASE("synth --music: a .glb's animation starts where its section starts in the track") {
  KS_REQUIRE_CMU();
  const std::string glb = test::remove_at_exit(test::temp_path("synth_music_section.glb"));
  const test::CommandResult r =
      test::run_cli({"synth", test::cmu_library(), "--music", click_track_120(), "--music-section",
                     "4:14", "--no-mesh", "-o", glb});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  // The glTF JSON chunk (after the 12-byte header and the chunk's length and type): the time
  // accessor's bounds, the first key at track second 4 and the last about 10 s later.
  const std::string bytes = test::read_text(glb);
  REQUIRE(bytes.size() > 20);
  std::uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  const nlohmann::json g = nlohmann::json::parse(bytes.substr(20, length));
  const int input = g["animations"][0]["samplers"][0]["input"];
  const nlohmann::json& times = g["accessors"][input];
  CHECK(times["min"][0].get<double>() == doctest::Approx(4.0).epsilon(1e-6));
  CHECK(times["max"][0].get<double>() == doctest::Approx(14.0).epsilon(0.01));
}
