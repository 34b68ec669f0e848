// kinesphere-cli eval --plan on the CMU files, with labels from a CSV written here: the plan's
// settings apply with the command line winning, each method block gets its plan adherence (a
// two-target schedule whose figure is known by hand), a schedule that no label can score says
// why, and bad plans exit 1 with one line naming the file and the field. Also the novelty memory
// flag of eval and synth.

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/app/cli/synth_fixtures.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

using ks::test::contains;

// The CMU library (01_01, 01_03, Boxing_Toes), analysed once per test process.
std::string plan_cmu_library() {
  return test::analysed("eval_plan_cmu.ksa", {KS_CMU_BVH});
}

// A file holding `text`, in the temporary folder.
std::string temp_file(const std::string& name, const std::string& text) {
  const std::string path = test::temp_path(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Both walks are labelled walk, the boxing clip box.
const std::string& plan_labels() {
  static const std::string path = temp_file(
      "eval_plan_labels.csv", "file,label\n01_01.bvh,walk\n01_03.bvh,walk\nBoxing_Toes.bvh,box\n");
  return path;
}

// `eval LIB --labels CSV --plan PLAN ARGS...`.
test::CommandResult eval_plan(const std::string& plan, const std::vector<std::string>& args) {
  std::vector<std::string> all = {"eval",        plan_cmu_library(), "--labels",
                                  plan_labels(), "--plan",           plan};
  all.insert(all.end(), args.begin(), args.end());
  return test::run_cli(all);
}

// The JSON of a successful `eval --plan PLAN ARGS... --json`.
nlohmann::json eval_plan_json(const std::string& plan, std::vector<std::string> args) {
  args.push_back("--json");
  const test::CommandResult r = eval_plan(plan, args);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return nlohmann::json::parse(r.out);
}

}  // namespace

TEST_CASE("eval --plan: a walk target then a box target, with the box clip excluded") {
  KS_REQUIRE_CMU();
  // 40 s = 1200 frames at most (the last segment may end up to 29 frames early, so F is 1171 …
  // 1200). Walk over frames 0 … 599: every frame plays a walk clip (the box clip is excluded), so
  // all 600 carry the label; box from 600 on: none does. Plan adherence 600 / F, in
  // [0.5, 600 / 1171] for every run of every method.
  const std::string plan = temp_file("eval_plan_two.json", R"({"seconds": 40, "seed": 5,
      "policy": "compose", "exclude": ["Boxing_Toes"],
      "schedule": [{"clip": "01_01", "seconds": 20}, {"clip": "Boxing_Toes", "seconds": 20}]})");
  const nlohmann::json j = eval_plan_json(plan, {"--runs", "2"});
  CHECK(j["policy"] == "compose");
  CHECK(j["seed"] == 5);
  CHECK(j["transitions"].is_null());
  const nlohmann::json& p = j["plan"];
  CHECK(p["path"] == plan);
  CHECK(p["seconds"] == 40.0);
  CHECK(p["note"].is_null());
  CHECK(p["targets"] == nlohmann::json::parse(R"([
      {"name": "clip 01_01", "from_frame": 0, "frames": 600, "label": "walk", "own": false},
      {"name": "clip Boxing_Toes", "from_frame": 600, "frames": 600, "label": "box",
       "own": false}])"));
  for (const char* m : {"mg", "lmamg", "lmamg27"}) {
    CAPTURE(m);
    const nlohmann::json& b = j[m];
    REQUIRE(b["plan_adherence"].is_number());
    CHECK(b["plan_adherence"].get<double>() >= 0.5);
    CHECK(b["plan_adherence"].get<double>() <= 600.0 / 1171.0);
    REQUIRE(b["run_plan_adherence"].size() == 2);
    CHECK(b.contains("targets_on_time"));
  }
  // The table names the plan and each method's figure.
  const test::CommandResult text = eval_plan(plan, {"--runs", "1"});
  REQUIRE_MESSAGE(text.exit_code == 0, text.err);
  CHECK(contains(text.out, "plan " + plan + ", 2 targets: plan adherence mg 0.5"));
  CHECK(contains(text.out, "1 runs x 40 s"));
  std::filesystem::remove(plan);
}

TEST_CASE("eval --plan: the command line wins, and a schedule no label scores says why") {
  KS_REQUIRE_CMU();
  // The example is a file read as an example, so outside the library: its stretch has no label.
  const std::string plan = temp_file("eval_plan_example.json",
                                     R"({"seconds": 30, "seed": 5, "schedule": [{"example": ")" +
                                         test::cmu_bvh("01_01.bvh") + R"(", "seconds": 30}]})");
  const nlohmann::json j = eval_plan_json(
      plan, {"--runs", "1", "--seed", "7", "--transitions", "6", "--policy", "compose"});
  CHECK(j["seed"] == 7);
  CHECK(j["transitions"] == 6);
  CHECK(j["plan"]["seconds"].is_null());
  CHECK(j["lmamg"]["transitions"] == 6);
  CHECK(j["plan"]["targets"][0]["label"].is_null());
  CHECK(j["plan"]["note"] ==
        "plan adherence is null: no dance frame was scored, since no target carries a label "
        "(/schedule/0: an example outside the library)");
  for (const char* m : {"mg", "lmamg", "lmamg27"}) {
    CHECK(j[m]["plan_adherence"].is_null());
    CHECK(j[m]["run_plan_adherence"] == nlohmann::json::parse("[null]"));
  }
  // A plan without a schedule: the start's own style, and every figure without --plan's keys
  // when there is no plan.
  const nlohmann::json plain =
      nlohmann::json::parse(test::run_cli({"eval", plan_cmu_library(), "--labels", plan_labels(),
                                           "--runs", "1", "--transitions", "3", "--json"})
                                .out);
  CHECK_FALSE(plain.contains("plan"));
  CHECK_FALSE(plain["lmamg"].contains("plan_adherence"));
  std::filesystem::remove(plan);
}

TEST_CASE("eval --plan: bad plans exit 1 with one line naming the file and the field") {
  KS_REQUIRE_CMU();
  const std::string missing = test::temp_path("eval_plan_missing.json");
  test::CommandResult none = eval_plan(missing, {});
  CHECK(none.exit_code == 1);
  CHECK(contains(none.err, missing));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"seed": -1})", "/seed: expected a non-negative integer, got -1"},
      {R"({"seed": 9007199254740993})",
       "/seed: eval takes seeds up to 9007199254740992, got 9007199254740993"},
      {R"({"schedule": [{"clip": "nope", "seconds": 5}], "policy": "compose"})",
       "/schedule/0/clip: no clip named \"nope\" in the library"},
      {R"({"exclude": ["zz*"]})", "/exclude/0: \"zz*\" matches no clip of the library"},
      {R"({"schedule": [{"own": true, "seconds": 5}]})",  // eval's default policy is highest
       "/schedule: the highest policy does not compose a style schedule (the compose policy "
       "does)"},
  };
  for (const auto& [text, message] : cases) {
    CAPTURE(text);
    const std::string plan = temp_file("eval_plan_bad.json", text);
    const test::CommandResult r = eval_plan(plan, {"--runs", "1", "--transitions", "3"});
    CHECK(r.exit_code == 1);
    CHECK(r.err == plan + ": " + message + "\n");
    std::filesystem::remove(plan);
  }
  // A start no graph can use (no window is centred on frame 0, and LMA MG* keeps no frame of
  // 01_01 at the default sliders) names the plan's start.
  const std::string plan =
      temp_file("eval_plan_start.json", R"({"start": {"clip": "01_01", "frame": 0}})");
  const test::CommandResult start = eval_plan(plan, {"--runs", "1", "--transitions", "3"});
  CHECK(start.exit_code == 1);
  CHECK(std::count(start.err.begin(), start.err.end(), '\n') == 1);
  CHECK(contains(start.err, plan + ": /start: "));
  CHECK(contains(start.err, "of start clip 0 can"));
  std::filesystem::remove(plan);
  CHECK(test::run_cli({"eval", "a.ksa", "--labels", "regex:(x)", "--plan"}).exit_code == 2);
}

TEST_CASE("--novelty-memory: read by highest and random in synth and eval, refused elsewhere") {
  KS_REQUIRE_CMU();
  const std::string out = test::temp_path("eval_plan_novelty.json");
  test::CommandResult synth =
      test::run_cli({"synth", plan_cmu_library(), "--policy", "highest", "--novelty-memory", "60",
                     "--transitions", "8", "-o", out});
  REQUIRE_MESSAGE(synth.exit_code == 0, synth.err);
  const nlohmann::json s = nlohmann::json::parse(test::read_text(out));
  CHECK(s["params"]["novelty_memory"] == 1800);
  CHECK(s["stats"]["novelty_skips"].is_number_integer());
  std::filesystem::remove(out);
  const test::CommandResult eval =
      test::run_cli({"eval", plan_cmu_library(), "--labels", plan_labels(), "--policy", "random",
                     "--novelty-memory", "20", "--runs", "1", "--transitions", "5", "--json"});
  REQUIRE_MESSAGE(eval.exit_code == 0, eval.err);
  const nlohmann::json e = nlohmann::json::parse(eval.out);
  CHECK(e["novelty_memory"] == 600);
  CHECK(e["lmamg"]["policy"]["novelty_skips"] == 0);  // random does not count skips
  for (const std::vector<std::string>& bad : std::vector<std::vector<std::string>>{
           {"synth", plan_cmu_library(), "--novelty-memory", "60", "-o", out},  // compose
           {"synth", plan_cmu_library(), "--policy", "random", "--novelty-memory", "-1", "-o", out},
           {"eval", plan_cmu_library(), "--labels", plan_labels(), "--policy", "global",
            "--novelty-memory", "5"},
       }) {
    CAPTURE(bad[1]);
    const test::CommandResult r = test::run_cli(bad);
    CHECK(r.exit_code == 2);
    CHECK(contains(r.err, "--novelty-memory"));
  }
  CHECK(contains(
      test::run_cli({"synth", plan_cmu_library(), "--novelty-memory", "60", "-o", out}).err,
      "not compose (which weighs replays itself: --novelty)"));
}
