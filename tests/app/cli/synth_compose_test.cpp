// kinesphere-cli synth with the composer (its default policy) on the default CMU library: a
// 12-cut dance plays no span of more than 2 s twice within any 30 s, or says why it cannot.

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "tests/app/cli/synth_fixtures.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

// The longest run of dance frames t … t + L − 1 that play the same clip frames as the frames
// t' … t' + L − 1 played at most 30 s (900 frames) before, by brute force over all pairs.
int longest_replay_within_30s(const Composition& c) {
  std::vector<std::pair<int32_t, int32_t>> frames;
  for (const CompositionSegment& s : c.segments) {
    for (int32_t f = s.first; f <= s.last; ++f) frames.emplace_back(s.clip, f);
  }
  const int n = static_cast<int>(frames.size());
  int longest = 0;
  for (int t = 0; t < n; ++t) {
    for (int earlier = std::max(0, t - 900); earlier < t; ++earlier) {
      int length = 0;
      while (t + length < n && earlier + length < t &&
             frames[t + length] == frames[earlier + length])
        ++length;
      longest = std::max(longest, length);
    }
  }
  return longest;
}

}  // namespace

TEST_CASE("synth on the CMU library replays no span of over 2 s within 30 s, or says why") {
  KS_REQUIRE_CMU();
  const std::string ksa = test::analysed(
      "synth_cmu3.ksa",
      {test::cmu_bvh("01_01.bvh"), test::cmu_bvh("01_03.bvh"), test::cmu_bvh("Boxing_Toes.bvh")});
  for (const char* seed : {"1", "2", "3", "4"}) {
    CAPTURE(seed);
    const std::string out = test::temp_path("synth_compose.json");
    const test::CommandResult r =
        test::run_cli({"synth", ksa, "--transitions", "12", "--seed", seed, "-o", out});
    REQUIRE(r.exit_code == 0);
    const nlohmann::json j = nlohmann::json::parse(test::read_text(out));
    std::filesystem::remove(out);
    CHECK(j["policy"] == "compose");
    const int longest = longest_replay_within_30s(test::composition_from_json(j));
    MESSAGE("seed " << seed << ": longest span replayed within 30 s: " << longest / 30.0 << " s");
    // Over 2 s only with the note saying why (the library is too small for the dance).
    if (longest > 60) CHECK(test::contains(r.out, "note: "));
  }
}

TEST_CASE("synth says when the library is small for the dance, and only then") {
  KS_REQUIRE_CMU();
  for (const char* cuts : {"4", "60"}) {
    CAPTURE(cuts);
    const std::string out = test::temp_path("synth_small.json");
    const test::CommandResult r =
        test::run_cli({"synth", test::cmu_library(), "--transitions", cuts, "-o", out});
    REQUIRE(r.exit_code == 0);
    const nlohmann::json j = nlohmann::json::parse(test::read_text(out));
    std::filesystem::remove(out);
    // Small: the graph keeps less motion than the dance plays, so some must play twice.
    const bool small = j["stats"]["graph_scc_frames"] < j["frames"];
    CHECK(small == (std::string(cuts) == "60"));  // 4 cuts play ~12 s of the graph's ~58 s
    CHECK(test::contains(r.out, "note: the library is small for this dance") == small);
  }
}

TEST_CASE("synth: every composer weight is set from the command line, and checked") {
  KS_REQUIRE_CMU();
  const std::string out = test::temp_path("synth_weights.json");
  const test::CommandResult r = test::run_cli({"synth",
                                               test::cmu_library(),
                                               "--transitions",
                                               "2",
                                               "--novelty",
                                               "0.5",
                                               "--style-weight",
                                               "3",
                                               "--cut-weight",
                                               "0",
                                               "--match-weight",
                                               "0.7",
                                               "--velocity-weight",
                                               "1.5",
                                               "--length-weight",
                                               "0.1",
                                               "--horizon",
                                               "2",
                                               "-o",
                                               out});
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(test::read_text(out));
  std::filesystem::remove(out);
  const nlohmann::json& w = j["params"]["compose"];
  // --novelty scales the default replay and reuse weights, 2 each.
  CHECK(w["replay"] == 1.0);
  CHECK(w["reuse"] == 1.0);
  CHECK(w["style"] == 3.0);
  CHECK(w["cut"] == 0.0);
  CHECK(w["match"] == 0.7);
  CHECK(w["velocity"] == 1.5);
  CHECK(w["length"] == 0.1);
  CHECK(w["horizon"] == 2);
  const test::CommandResult bad =
      test::run_cli({"synth", test::cmu_library(), "--match-weight", "-1", "-o", out});
  CHECK(bad.exit_code == 2);
  CHECK(test::contains(bad.err, "--match-weight must be a number from 0 to 1000"));
}

TEST_CASE("synth: the style target is movement-normalised unless --style-target mean asks") {
  KS_REQUIRE_CMU();
  for (const char* space : {"", "mean", "residual"}) {
    CAPTURE(space);
    const std::string out = test::temp_path("synth_style_target.json");
    std::vector<std::string> args = {"synth", test::cmu_library(), "--transitions", "2", "-o", out};
    if (*space != '\0') args.insert(args.end(), {"--style-target", space});
    const test::CommandResult r = test::run_cli(args);
    REQUIRE(r.exit_code == 0);
    const nlohmann::json j = nlohmann::json::parse(test::read_text(out));
    std::filesystem::remove(out);
    CHECK(j["params"]["compose"]["style_target"] == (*space == '\0' ? "residual" : space));
  }
  const test::CommandResult bad =
      test::run_cli({"synth", test::cmu_library(), "--style-target", "movement", "-o", "x.json"});
  CHECK(bad.exit_code == 2);
  CHECK(test::contains(bad.err, "--style-target must be mean or residual, got 'movement'"));
}
