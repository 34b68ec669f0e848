// Tests of core/io/plan_file: a full plan reads into the expected PlanSpec and round-trips
// through encode_plan; example paths are relative to the plan's folder; every malformed field is
// an error naming the file and the field's JSON pointer (RFC 6901 escaping, unknown keys, wrong
// types, out-of-range and non-finite numbers, contradictions, deep nesting); save_plan writes
// what encode_plan makes and keeps example paths naming the same files.

#include "core/io/plan_file.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "tests/test_support.h"

using namespace ks;
namespace fs = std::filesystem;

namespace {

const char* const kFullPlan = R"({
  "version": 1, "seconds": 120, "seed": 18446744073709551615, "policy": "random",
  "start": {"clip": "walk_01", "frame": 40},
  "schedule": [{"clip": "happy_02", "seconds": 60}, {"example": "takes/sad.bvh", "seconds": 40.5},
               {"own": true, "seconds": 20}],
  "include": ["walk_*", "happy_??"], "exclude": ["*_bad"],
  "must": [{"clip": "walk_01"}, {"clip": "happy_02", "from": 0, "to": 120}],
  "blend": 12, "cut_blends": [{"cut": 3, "frames": 20}, {"cut": 1, "frames": 1}]
})";

PlanSpec plan_of(const std::string& text, const std::string& path = "/plans/p.json") {
  Result<PlanSpec> p = parse_plan(text, path);
  REQUIRE_MESSAGE(p.ok(), (p.ok() ? "" : p.error().message));
  return std::move(*p);
}

// The error of parsing `text` as /plans/p.json.
std::string plan_error(const std::string& text) {
  Result<PlanSpec> p = parse_plan(text, "/plans/p.json");
  REQUIRE_MESSAGE(!p.ok(), "parsed: " << text);
  return p.error().message;
}

// Checks that each text fails with its message (after the file's name).
void check_plan_errors(const std::vector<std::pair<std::string, std::string>>& cases) {
  for (const auto& [text, message] : cases) {
    INFO(text);
    CHECK(plan_error(text) == "/plans/p.json: " + message);
  }
}

fs::path fresh_plan_folder(const std::string& name) {
  const fs::path dir = test::temp_path("plan_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST_CASE("parse_plan: every key of a full plan") {
  const PlanSpec p = plan_of(kFullPlan);
  CHECK(p.path == "/plans/p.json");
  CHECK(p.seconds == 120.0);
  CHECK_FALSE(p.transitions.has_value());
  CHECK(p.seed == 18446744073709551615ull);
  CHECK(p.policy == PolicyKind::random);
  REQUIRE(p.start.has_value());
  CHECK(p.start->clip == "walk_01");
  CHECK(p.start->frame == 40);
  REQUIRE(p.schedule.size() == 3);
  CHECK(p.schedule[0] == PlanTargetSpec{PlanTargetKind::clip, "happy_02", 60.0});
  CHECK(p.schedule[1] == PlanTargetSpec{PlanTargetKind::example, "takes/sad.bvh", 40.5});
  CHECK(p.schedule[2] == PlanTargetSpec{PlanTargetKind::own, "", 20.0});
  CHECK(p.include == std::vector<std::string>{"walk_*", "happy_??"});
  CHECK(p.exclude == std::vector<std::string>{"*_bad"});
  REQUIRE(p.must.size() == 2);
  CHECK(p.must[0] == PlanMustSpec{"walk_01", std::nullopt});
  CHECK(p.must[1] == PlanMustSpec{"happy_02", PlanFrames{0, 120}});
  CHECK(p.blend == 12);
  CHECK(p.cut_blends == std::vector<PlanCutBlendSpec>{{3, 20}, {1, 1}});

  // An example path is read from the plan's folder, unless it is absolute.
  CHECK(plan_example_path(p, p.schedule[1]) == "/plans/takes/sad.bvh");
  CHECK(plan_example_path(p, {PlanTargetKind::example, "/data/x.bvh", 1}) == "/data/x.bvh");
  CHECK(plan_example_path(p, {PlanTargetKind::example, "../x.bvh", 1}) == "/x.bvh");
  PlanSpec unsaved = p;
  unsaved.path.clear();
  CHECK(plan_example_path(unsaved, p.schedule[1]) == "takes/sad.bvh");
  CHECK(plan_name(unsaved) == "plan");
  CHECK(plan_name(p) == "/plans/p.json");
}

TEST_CASE("parse_plan: an empty plan asks for nothing, and transitions stand for seconds") {
  const PlanSpec empty = plan_of("{}");
  PlanSpec nothing;
  nothing.path = "/plans/p.json";
  CHECK(empty == nothing);
  const PlanSpec cuts = plan_of(R"({"transitions": 0, "policy": "highest"})");
  CHECK(cuts.transitions == 0);
  CHECK_FALSE(cuts.seconds.has_value());
  CHECK(cuts.policy == PolicyKind::highest);
  const PlanSpec start = plan_of(R"({"start": {"clip": "a"}, "seconds": 0.5})");
  CHECK(start.start == PlanStartSpec{"a", std::nullopt});
  CHECK(start.seconds == 0.5);
}

TEST_CASE("encode_plan: the text reads back to the same plan") {
  const PlanSpec p = plan_of(kFullPlan);
  Result<std::string> text = encode_plan(p);
  REQUIRE_MESSAGE(text.ok(), (text.ok() ? "" : text.error().message));
  CHECK(plan_of(*text) == p);
  CHECK(text->rfind("{\n  \"version\": 1,\n  \"seconds\": 120", 0) == 0);
  Result<std::string> empty = encode_plan(PlanSpec{});
  REQUIRE(empty.ok());
  CHECK(*empty == "{\n  \"version\": 1\n}\n");
  const PlanSpec cuts = plan_of(R"({"transitions": 12, "start": {"clip": "a"}})");
  CHECK(plan_of(*encode_plan(cuts)) == cuts);

  // A plan the reader would refuse is not written.
  PlanSpec both = p;
  both.transitions = 3;
  Result<std::string> refused = encode_plan(both);
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.error().message ==
        "/plans/p.json: /transitions: give seconds or transitions, not both");
  PlanSpec zero = PlanSpec{};
  zero.schedule.push_back({PlanTargetKind::own, "", 0.0});
  CHECK(validate_plan(zero).error().message ==
        "plan: /schedule/0/seconds: expected a number > 0, got 0.0");
  CHECK(validate_plan(p).ok());
  PlanSpec no_name = PlanSpec{};
  no_name.must.push_back({"", std::nullopt});
  REQUIRE_FALSE(encode_plan(no_name).ok());
  CHECK(encode_plan(no_name).error().message ==
        "plan: /must/0/clip: expected a clip name, got \"\"");
}

TEST_CASE("parse_plan: text that is not JSON, or nested too deeply") {
  CHECK(plan_error("") == "/plans/p.json: not valid JSON (truncated or corrupt?) at end of file");
  CHECK(plan_error("{\"seconds\": 3,\n  oops}") ==
        "/plans/p.json: not valid JSON (truncated or corrupt?) at line 2:3");
  // nlohmann throws on a number beyond a double's range without a position: the pointer says
  // where it is.
  check_plan_errors({
      {"1e999", "/: a number too large to read"},
      {R"({"include": ["a", 1e999]})", "/include/1: a number too large to read"},
      {R"({"schedule": [{"own": true, "seconds": 1}, {"own": true, "seconds": -1e999}]})",
       "/schedule/1/seconds: a number too large to read"},
      {R"({"x~/": [[1, 2], [3, 1e999]]})", "/x~0~1/1/1: a number too large to read"},
  });
  // nlohmann's parser recurses per level: a deep text is refused before it is parsed.
  const std::string deep = "{\"include\": " + std::string(100000, '[');
  CHECK(plan_error(deep) == "/plans/p.json: nested deeper than 64 levels at line 1:76");
  // 64 levels are parsed (and then refused as a field); brackets in strings do not nest.
  const std::string at_limit = "{\"include\": " + std::string(63, '[') + std::string(63, ']') + "}";
  CHECK(plan_error(at_limit) == "/plans/p.json: /include/0: expected a string, got array");
  const PlanSpec brackets = plan_of("{\"exclude\": [\"" + std::string(100, '[') + "\\\"{\"]}");
  CHECK(brackets.exclude == std::vector<std::string>{std::string(100, '[') + "\"{"});
}

TEST_CASE("parse_plan: the document, its keys and the version") {
  check_plan_errors({
      {"[]", "/: expected an object, got array"},
      {"3", "/: expected an object, got number"},
      {R"({"secs": 3})", "/secs: unknown field"},
      {R"({"a/b~c": 1})", "/a~1b~0c: unknown field"},  // RFC 6901 escaping
      {R"({"version": "1"})", "/version: expected an integer, got string"},
      {R"({"version": 0})", "/version: expected an integer in [1, 2147483647], got 0"},
      {R"({"version": 1.0})", "/version: expected an integer, got 1.0"},
      {R"({"version": 2})",
       "/version: format version 2 is newer than this Kinesphere reads (1); update Kinesphere"},
  });
}

TEST_CASE("parse_plan: duration, seed, policy and blend") {
  const std::string digits400 = std::string(400, '9');
  check_plan_errors({
      {R"({"seconds": "ten"})", "/seconds: expected a number, got string"},
      {R"({"seconds": null})", "/seconds: expected a number, got null"},
      {R"({"seconds": 0})", "/seconds: expected a number > 0, got 0"},
      {R"({"seconds": -5})", "/seconds: expected a number > 0, got -5"},
      {R"({"seconds": -0.0})", "/seconds: expected a number > 0, got -0.0"},
      {R"({"seconds": 2e7})", "/seconds: expected a number <= 1e+07, got 20000000.0"},
      {R"({"seconds": 1e400})", "/seconds: a number too large to read"},
      {"{\"seconds\": " + digits400 + "}", "/seconds: a number too large to read"},
      {R"({"seconds": 10, "transitions": 3})",
       "/transitions: give seconds or transitions, not both"},
      {R"({"transitions": -1})", "/transitions: expected an integer in [0, 2147483647], got -1"},
      {R"({"transitions": 1.5})", "/transitions: expected an integer, got 1.5"},
      {R"({"transitions": 3000000000})",
       "/transitions: expected an integer in [0, 2147483647], got 3000000000"},
      {"{\"transitions\": " + digits400 + "}", "/transitions: a number too large to read"},
      {R"({"seed": -1})", "/seed: expected a non-negative integer, got -1"},
      {R"({"seed": 1.5})", "/seed: expected a non-negative integer, got 1.5"},
      {R"({"seed": "1"})", "/seed: expected a non-negative integer, got \"1\""},
      {"{\"seed\": " + digits400 + "}", "/seed: a number too large to read"},
      {R"({"policy": 3})", "/policy: expected a string, got number"},
      {R"({"blend": 0})", "/blend: expected an integer in [1, 60], got 0"},
      {R"({"blend": 61})", "/blend: expected an integer in [1, 60], got 61"},
      {R"({"blend": "10"})", "/blend: expected an integer, got string"},
  });
  const std::string policy = plan_error(R"({"policy": "greedy"})");
  CHECK(policy.rfind("/plans/p.json: /policy: ", 0) == 0);
  CHECK(test::contains(policy, "greedy"));
}

TEST_CASE("parse_plan: start and schedule") {
  check_plan_errors({
      {R"({"start": "walk"})", "/start: expected an object, got string"},
      {R"({"start": {}})", "/start/clip: missing"},
      {R"({"start": {"frame": 3}})", "/start/clip: missing"},
      {R"({"start": {"clip": ""}})", "/start/clip: expected a clip name, got \"\""},
      {R"({"start": {"clip": 7}})", "/start/clip: expected a string, got number"},
      {R"({"start": {"clip": "a", "frame": -1}})",
       "/start/frame: expected an integer in [0, 2147483647], got -1"},
      {R"({"start": {"clip": "a", "frame": 2147483648}})",
       "/start/frame: expected an integer in [0, 2147483647], got 2147483648"},
      {R"({"start": {"clip": "a", "when": 1}})", "/start/when: unknown field"},
      {R"({"schedule": {"clip": "a"}})", "/schedule: expected an array, got object"},
      {R"({"schedule": [{}]})", "/schedule/0: needs one of clip, example and own"},
      {R"({"schedule": [{"seconds": 3}]})", "/schedule/0: needs one of clip, example and own"},
      {R"({"schedule": [{"clip": "a", "seconds": 1}, {"clip": "a", "own": true, "seconds": 1}]})",
       "/schedule/1: give one of clip, example and own, not several"},
      {R"({"schedule": [{"clip": "a"}]})",
       "/schedule/0/seconds: missing (every schedule entry needs seconds)"},
      {R"({"schedule": [{"own": false, "seconds": 1}]})",
       "/schedule/0/own: expected true, got false"},
      {R"({"schedule": [{"own": 1, "seconds": 1}]})", "/schedule/0/own: expected true, got 1"},
      {R"({"schedule": [{"example": "", "seconds": 1}]})",
       "/schedule/0/example: expected a BVH file's path, got \"\""},
      {R"({"schedule": [{"clip": 3, "seconds": 1}]})",
       "/schedule/0/clip: expected a string, got number"},
      {R"({"schedule": [{"own": true, "seconds": 0}]})",
       "/schedule/0/seconds: expected a number > 0, got 0"},
      {R"({"schedule": [{"own": true, "seconds": true}]})",
       "/schedule/0/seconds: expected a number, got boolean"},
      {R"({"schedule": [{"own": true, "seconds": 1, "label": "x"}]})",
       "/schedule/0/label: unknown field"},
      {R"({"schedule": [3]})", "/schedule/0: expected an object, got number"},
  });
}

TEST_CASE("parse_plan: include, exclude, must and cut blends") {
  check_plan_errors({
      {R"({"include": "walk_*"})", "/include: expected an array, got string"},
      {R"({"include": [1]})", "/include/0: expected a string, got number"},
      {R"({"exclude": ["a", ""]})", "/exclude/1: expected a glob, got \"\""},
      {R"({"must": [{}]})", "/must/0/clip: missing"},
      {R"({"must": [{"clip": "a", "from": 3}]})",
       "/must/0/to: missing (a passage needs both from and to)"},
      {R"({"must": [{"clip": "a", "to": 3}]})",
       "/must/0/from: missing (a passage needs both from and to)"},
      {R"({"must": [{"clip": "a", "from": -1, "to": 3}]})",
       "/must/0/from: expected an integer in [0, 2147483647], got -1"},
      {R"({"must": [{"clip": "a", "from": 5, "to": 2}]})",
       "/must/0/to: frame 2 is before from (5)"},
      {R"({"must": [{"clip": "a", "from": 0, "to": 1e10}]})",
       "/must/0/to: expected an integer, got 10000000000.0"},
      {R"({"must": [{"clip": "a", "from": 0, "to": 3000000000}]})",
       "/must/0/to: expected an integer in [0, 2147483647], got 3000000000"},
      {R"({"must": [{"clip": "a", "passage": 1}]})", "/must/0/passage: unknown field"},
      {R"({"cut_blends": [{"cut": 0, "frames": 5}]})",
       "/cut_blends/0/cut: expected an integer in [1, 2147483647], got 0"},
      {R"({"cut_blends": [{"cut": 1}]})", "/cut_blends/0/frames: missing"},
      {R"({"cut_blends": [{"frames": 5}]})", "/cut_blends/0/cut: missing"},
      {R"({"cut_blends": [{"cut": 1, "frames": 61}]})",
       "/cut_blends/0/frames: expected an integer in [1, 60], got 61"},
      {R"({"cut_blends": [{"cut": 3, "frames": 5}, {"cut": 4, "frames": 5}, {"cut": 3, "frames": 9}]})",
       "/cut_blends/2/cut: cut 3 is already given at /cut_blends/0"},
  });
}

TEST_CASE("read_plan_file and save_plan: files, atomic saves and example paths") {
  const fs::path dir = fresh_plan_folder("files");
  Result<PlanSpec> missing = read_plan_file((dir / "none.json").string());
  REQUIRE_FALSE(missing.ok());
  CHECK(test::contains(missing.error().message, (dir / "none.json").string()));

  PlanSpec p = plan_of(kFullPlan, (dir / "p.json").string());
  const std::string same = (dir / "again.json").string();
  REQUIRE(save_plan(p, same).ok());
  Result<PlanSpec> back = read_plan_file(same);
  REQUIRE_MESSAGE(back.ok(), (back.ok() ? "" : back.error().message));
  CHECK(back->path == same);
  CHECK(back->schedule[1].source == "takes/sad.bvh");  // same folder: still relative
  PlanSpec expected = p;
  expected.path = same;
  CHECK(*back == expected);
  CHECK(test::read_text(same) == *encode_plan(expected));

  // Saved elsewhere, the example becomes absolute so that it names the same file.
  fs::create_directories(dir / "other");
  const std::string moved = (dir / "other" / "p.json").string();
  REQUIRE(save_plan(p, moved).ok());
  Result<PlanSpec> far = read_plan_file(moved);
  REQUIRE(far.ok());
  CHECK(far->schedule[1].source == (dir / "takes" / "sad.bvh").string());
  CHECK(plan_example_path(*far, far->schedule[1]) == plan_example_path(p, p.schedule[1]));

  // An invalid plan is not saved, and the old file stays.
  PlanSpec bad = p;
  bad.blend = 0;
  Result<Ok> refused = save_plan(bad, same);
  REQUIRE_FALSE(refused.ok());
  CHECK(test::contains(refused.error().message, "/blend: expected an integer in [1, 60], got 0"));
  CHECK(read_plan_file(same)->blend == 12);
  fs::remove_all(dir);
}
