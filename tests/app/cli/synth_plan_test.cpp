// kinesphere-cli synth --plan: a good plan's seed, length, policy, start and blends apply, the
// command line wins over them, and its per-cut blends reach the project; bad plans exit 1 with
// one line naming the plan file and the field.

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/io/project_file.h"
#include "tests/app/cli/synth_fixtures.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

// A plan file holding `text`, in the temporary folder.
std::string plan_file(const std::string& name, const std::string& text) {
  const std::string path = test::temp_path(name);
  std::ofstream(path) << text;
  return path;
}

// The JSON that `synth LIB --plan PLAN ARGS... -o OUT.json` writes.
nlohmann::json synth_with_plan(const std::string& plan, const std::vector<std::string>& args) {
  std::vector<std::string> all = {test::cmu_library(), "--plan", plan};
  all.insert(all.end(), args.begin(), args.end());
  return test::synth_output(all);
}

// The one line that `synth LIB --plan PLAN ARGS...` prints on failing with exit code 1.
std::string plan_failure(const std::string& plan, const std::vector<std::string>& args = {}) {
  const std::string out = test::temp_path("synth_plan_bad.json");
  std::vector<std::string> all = {"synth", test::cmu_library(), "--plan", plan, "-o", out};
  all.insert(all.end(), args.begin(), args.end());
  const test::CommandResult r = test::run_cli(all);
  CHECK(r.exit_code == 1);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_FALSE(test::exists(out));
  return r.err;
}

}  // namespace

TEST_CASE("synth --plan: its settings apply, and the command line wins") {
  KS_REQUIRE_CMU();
  // The library lists 01_01 as clip 0 and 01_03 as clip 1.
  const std::string text = R"({"transitions": 3, "seed": 11, "policy": "random", "blend": 5,
      "start": {"clip": "CLIP"}, "cut_blends": [{"cut": 2, "frames": 1}]})";
  for (const std::string clip : {"01_01", "01_03"}) {
    CAPTURE(clip);
    std::string with_clip = text;
    with_clip.replace(with_clip.find("CLIP"), 4, clip);
    const std::string plan = plan_file("synth_plan_" + clip + ".json", with_clip);
    const nlohmann::json j = synth_with_plan(plan, {});
    CHECK(j["seed"] == 11);
    CHECK(j["policy"] == "random");
    CHECK(j["stats"]["transitions"] == 3);
    CHECK(j["transitions"].size() == 3);
    CHECK(j["params"]["blend"] == 5);
    // Cut 2 of the plan is the dance's transition 1.
    CHECK(j["params"]["cut_blends"] == nlohmann::json::parse(R"([{"cut": 1, "window": 1}])"));
    CHECK(j["segments"][0]["name"] == clip);  // both starts, with one seed: not by chance

    // The command line wins over the plan's seed, length, policy and blend.
    const nlohmann::json over = synth_with_plan(
        plan, {"--seed", "12", "--seconds", "20", "--policy", "highest", "--blend", "8"});
    CHECK(over["seed"] == 12);
    CHECK(over["frames"] == 600);
    CHECK(over["policy"] == "highest");
    CHECK(over["params"]["blend"] == 8);
    CHECK(over["params"]["cut_blends"].size() == 1);  // the plan's per-cut blends still apply
    CHECK(over["segments"][0]["name"] == clip);       // and its start
    std::filesystem::remove(plan);
  }
}

TEST_CASE("synth --plan: compose keeps out of excluded clips and reports its schedule's targets") {
  KS_REQUIRE_CMU();
  // 01_01 (clip 0) and 01_03 (clip 1) share a skeleton; excluding 01_03 leaves 01_01 alone.
  const std::string plan = plan_file("synth_plan_compose.json", R"({"transitions": 6,
      "exclude": ["01_03"], "schedule": [{"clip": "01_01", "seconds": 4}, {"own": true, "seconds": 60}]})");
  const nlohmann::json j = synth_with_plan(plan, {});
  CHECK(j["policy"] == "compose");
  REQUIRE(j["segments"].size() == 7);
  for (const nlohmann::json& s : j["segments"]) CHECK(s["name"] != "01_03");
  const nlohmann::json& targets = j["stats"]["targets"];
  REQUIRE(targets.size() == 2);
  CHECK(targets[0]["name"] == "clip 01_01");
  CHECK(targets[0]["begin_frame"] == 0);
  CHECK(targets[0]["frames"] == 120);
  CHECK(targets[1]["begin_frame"] == 120);
  CHECK(j["stats"]["cut_terms"].size() == 6);
  std::filesystem::remove(plan);
}

TEST_CASE("synth --plan: compose plays a must passage whole and says where it begins") {
  KS_REQUIRE_CMU();
  const std::string plan = plan_file("synth_plan_must.json", R"({"transitions": 12,
      "must": [{"clip": "01_03", "from": 400, "to": 560}]})");
  const std::string out = test::temp_path("synth_plan_must_out.json");
  const test::CommandResult r =
      test::run_cli({"synth", test::cmu_library(), "--plan", plan, "-o", out});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  // Brute force over the segments: the first that plays frames 400-560 of 01_03 in one piece.
  int64_t start = 0, found = -1;
  for (const nlohmann::json& s : j["segments"]) {
    const int64_t first = s["first"], last = s["last"];
    if (found < 0 && s["name"] == "01_03" && first <= 400 && last >= 560) {
      found = start + (400 - first);
    }
    start += last - first + 1;
  }
  REQUIRE(found >= 0);
  REQUIRE(j["stats"]["musts"].size() == 1);
  CHECK(j["stats"]["musts"][0]["name"] == "/must/0 (01_03, frames 400 to 560)");
  CHECK(j["stats"]["musts"][0]["dance_frame"] == found);
  char line[128];
  std::snprintf(line, sizeof line, "must /must/0 (01_03, frames 400 to 560) plays from %.2f s\n",
                static_cast<double>(found) / 30.0);
  CHECK(test::contains(r.out, line));
  // 01_01 has 688 frames at 30 fps: windows are centred on frames 17 to 670 only.
  const std::string outside = plan_file("synth_plan_must_outside.json",
                                        R"({"must": [{"clip": "01_01", "from": 0, "to": 10}]})");
  CHECK(test::contains(plan_failure(outside),
                       "policy compose: /must/0 (01_01, frames 0 to 10): the "
                       "graph plays only frames 17 to 670 of the clip (those "
                       "with a whole window)\n"));
  for (const std::string& f : {plan, out, outside}) std::filesystem::remove(f);
}

TEST_CASE("synth --plan: the plan's blends reach the project") {
  KS_REQUIRE_CMU();
  const std::string plan = plan_file(
      "synth_plan_project.json", R"({"seconds": 12, "cut_blends": [{"cut": 1, "frames": 30}]})");
  const std::string project = test::temp_path("synth_plan_project_out.json");
  std::filesystem::remove(project);
  const test::CommandResult r =
      test::run_cli({"synth", test::cmu_library(), "--plan", plan, "--project", project});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  Result<Project> p = load_project(project);
  REQUIRE(p.ok());
  CHECK(p->blend.window == 10);
  CHECK(p->blend.cuts == std::vector<CutBlend>{{0, 30}});
  CHECK(p->compositions.at(0).composition.frame_count() == 360);
  std::filesystem::remove(plan);
  std::filesystem::remove(project);
}

TEST_CASE("synth --plan: bad plans exit 1 with one line naming the file and the field") {
  KS_REQUIRE_CMU();
  const std::string missing = test::temp_path("synth_plan_missing.json");
  CHECK(plan_failure(missing).find(missing) != std::string::npos);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"seed": -1})", "/seed: expected a non-negative integer, got -1"},
      {R"({"start": {"clip": "nope"}})", "/start/clip: no clip named \"nope\" in the library"},
      {R"({"start": {"clip": "01_01", "frame": 688}})",
       "/start/frame: frame 688 is outside clip \"01_01\" (688 frames, 0 to 687)"},
      {R"({"start": {"clip": "01_01", "frame": 0}})",  // no window is centred on frame 0
       "/start/frame: frame 0 of clip \"01_01\" is not in the lmamg graph at these thresholds "
       "(leave the frame out to let the policy choose one)"},
      {R"({"seconds": 5, "schedule": [{"own": true, "seconds": 5}, {"own": true, "seconds": 1}]})",
       "/schedule/1: starts at 5 s, when the 5 s dance is over (the schedule is longer than the "
       "dance)"},
      {R"({"cut_blends": [{"cut": 11, "frames": 5}]})",  // synth's default is 10 transitions
       "/cut_blends/0/cut: the dance has 10 cuts, so no cut 11"},
      {R"({"policy": "highest", "schedule": [{"own": true, "seconds": 5}]})",
       "/schedule: the highest policy does not compose a style schedule (the compose policy "
       "does)"},
      {R"({"policy": "random", "must": [{"clip": "01_03"}]})",
       "/must: the random policy does not compose must-appear clips and passages (the compose "
       "policy does)"},
  };
  for (const auto& [text, message] : cases) {
    CAPTURE(text);
    const std::string plan = plan_file("synth_plan_bad_plan.json", text);
    CHECK(plan_failure(plan) == plan + ": " + message + "\n");
    std::filesystem::remove(plan);
  }
  // The command line's length is the one the plan is checked with.
  const std::string plan = plan_file(
      "synth_plan_cuts.json", R"({"transitions": 5, "cut_blends": [{"cut": 3, "frames": 5}]})");
  CHECK(plan_failure(plan, {"--transitions", "2"}) ==
        plan + ": /cut_blends/0/cut: the dance has 2 cuts, so no cut 3\n");
  std::filesystem::remove(plan);
  // --plan without a file is a usage error.
  const test::CommandResult usage = test::run_cli({"synth", "a.ksa", "-o", "x.json", "--plan"});
  CHECK(usage.exit_code == 2);
}
