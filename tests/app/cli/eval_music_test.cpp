// kinesphere-cli eval --music: usage errors, and on the CMU files with a 120 BPM click track the
// music blocks (top level and per method) with their keys, figures in range, and the same output
// on one thread and two.

#include <doctest/doctest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/test_support.h"

using namespace ks;

namespace {

// The CMU library and a 30 s click track at 120 BPM, made once per test process.
const std::string& eval_music_library() {
  static const std::string ksa = [] {
    const std::string path = test::remove_at_exit(test::temp_path("eval_music_cmu.ksa"));
    test::CommandResult r = test::run_cli({"analyze", KS_CMU_BVH, "-o", path});
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    return path;
  }();
  return ksa;
}

const std::string& eval_click_track() {
  static const std::string wav = [] {
    const std::string path = test::remove_at_exit(test::temp_path("eval_music_120.wav"));
    test::CommandResult r =
        test::run_cli({"clicks", "-o", path, "--bpm", "120", "--seconds", "30"});
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    return path;
  }();
  return wav;
}

}  // namespace

TEST_CASE("eval --music: usage errors exit 2") {
  const std::vector<std::vector<std::string>> bad = {
      {"--warp", "0.2"},
      {"--music", "t.wav", "--policy", "highest"},
      {"--music", "t.wav", "--warp", "2"},
      {"--music", "t.wav", "--cut-on", "x"},
  };
  for (const auto& extra : bad) {
    std::vector<std::string> args = {"eval", "lib.ksa", "--labels", "regex:(x)"};
    args.insert(args.end(), extra.begin(), extra.end());
    CHECK_MESSAGE(test::run_cli(args).exit_code == 2, extra[0]);
  }
}

TEST_CASE("eval --music on the CMU files: music blocks, figures in range, thread-independent") {
  KS_REQUIRE_CMU();
  const std::string labels = test::remove_at_exit(test::temp_path("eval_music_labels.csv"));
  std::ofstream(labels) << "file,label\n01_01.bvh,walk\n01_03.bvh,walk\nBoxing_Toes.bvh,box\n";
  std::vector<std::string> args = {"eval",
                                   eval_music_library(),
                                   "--labels",
                                   labels,
                                   "--runs",
                                   "2",
                                   "--transitions",
                                   "10",
                                   "--json",
                                   "--music",
                                   eval_click_track()};
  std::vector<std::string> one = args, two = args;
  one.insert(one.end(), {"--threads", "1"});
  two.insert(two.end(), {"--threads", "2"});
  const test::CommandResult r1 = test::run_cli(one);
  REQUIRE_MESSAGE(r1.exit_code == 0, r1.err);
  const test::CommandResult r2 = test::run_cli(two);
  REQUIRE_MESSAGE(r2.exit_code == 0, r2.err);
  CHECK(r1.out == r2.out);
  const nlohmann::json j = nlohmann::json::parse(r1.out);
  const nlohmann::json& m = j["music"];
  CHECK(m["bpm"].get<double>() == doctest::Approx(120.0).epsilon(0.004));
  CHECK(m["beats"].get<int>() >= 58);  // 60 clicks from 0 s; the tracker may miss the first
  CHECK(m["beats"].get<int>() <= 60);
  CHECK(m["seconds"].get<double>() == doctest::Approx(30.0));
  CHECK(m["sigma"].get<double>() == 0.05);
  CHECK(m["fps"].get<int>() == 30);
  for (const char* method : {"mg", "lmamg"}) {
    const nlohmann::json& b = j[method]["music"];
    for (const char* key : {"bas", "bas_unwarped", "bas_library", "cuts_on_beat_share"}) {
      INFO(method << " " << key);
      CHECK(b[key].get<double>() >= 0.0);
      CHECK(b[key].get<double>() <= 1.0);
    }
    CHECK(b["run_bas"].size() == 2);
    CHECK(b["bas_library"] == j["mg"]["music"]["bas_library"]);
  }
}
