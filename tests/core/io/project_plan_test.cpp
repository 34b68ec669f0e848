// The plan a project keeps (format version 4): it survives a save and a load whole, its example
// paths still name the same files wherever the project is saved, a version 3 project reads with
// no plan, and a bad plan inside a project is an error naming the project and the field.

#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "core/io/plan_file.h"
#include "core/io/project_file.h"

namespace {

// A plan with every key set, as the Plan panel may make it.
ks::PlanSpec full_plan() {
  ks::PlanSpec plan;
  plan.path = "/plans/p.json";
  plan.seconds = 120.0;
  plan.seed = 7;
  plan.policy = ks::PolicyKind::compose;
  plan.start = ks::PlanStartSpec{"walk_happy", 12};
  plan.schedule = {{ks::PlanTargetKind::clip, "walk_happy", 60.0},
                   {ks::PlanTargetKind::example, "takes/sad.bvh", 40.0},
                   {ks::PlanTargetKind::own, "", 20.0}};
  plan.include = {"walk_*"};
  plan.exclude = {"walk_angry"};
  plan.must = {{"walk_sad", ks::PlanFrames{0, 120}}, {"walk_happy", std::nullopt}};
  plan.blend = 14;
  plan.cut_blends = {{2, 30}};
  return plan;
}

}  // namespace

TEST_CASE("a project's plan survives a save and a load, its examples naming the same files") {
  ks::Project p;
  p.plan = full_plan();
  const ks::Result<std::string> text = ks::encode_project(p, "/work/proj.json");
  REQUIRE_MESSAGE(text.ok(), (text.ok() ? "" : text.error().message));
  CHECK(nlohmann::json::parse(*text)["version"] >= 4);
  const ks::Result<ks::Project> back = ks::parse_project(*text, "/work/proj.json");
  REQUIRE_MESSAGE(back.ok(), (back.ok() ? "" : back.error().message));
  REQUIRE(back->plan.has_value());
  ks::PlanSpec expected = full_plan();
  // Saved in another folder than the plan's, the example is stored as the absolute path
  // /plans/takes/sad.bvh; the plan's path is now the project's.
  expected.schedule[1].source = "/plans/takes/sad.bvh";
  expected.path = "/work/proj.json";
  CHECK(*back->plan == expected);
  CHECK(ks::plan_example_path(*back->plan, back->plan->schedule[1]) == "/plans/takes/sad.bvh");

  // Saved again beside itself, a relative example stays relative (to the project's folder).
  ks::Project again;
  again.plan = full_plan();
  again.plan->path = "/plans/proj.json";
  const ks::Result<ks::Project> beside =
      ks::parse_project(*ks::encode_project(again, "/plans/proj.json"), "/plans/proj.json");
  REQUIRE(beside.ok());
  CHECK(beside->plan->schedule[1].source == "takes/sad.bvh");
  CHECK(ks::plan_example_path(*beside->plan, beside->plan->schedule[1]) == "/plans/takes/sad.bvh");
}

TEST_CASE("a version 3 project reads with no plan, and a project without one writes null") {
  ks::Project p;
  const std::string text = *ks::encode_project(p, "/p/proj.json");
  nlohmann::json j = nlohmann::json::parse(text);
  CHECK(j["plan"].is_null());
  j["version"] = 3;
  j.erase("plan");
  const ks::Result<ks::Project> older = ks::parse_project(j.dump(), "/p/proj.json");
  REQUIRE_MESSAGE(older.ok(), (older.ok() ? "" : older.error().message));
  CHECK_FALSE(older->plan.has_value());
}

TEST_CASE("a bad plan inside a project names the project and the plan's field") {
  ks::Project p;
  nlohmann::json j = nlohmann::json::parse(*ks::encode_project(p, "/p/proj.json"));
  j["plan"] = {{"schedule", {{{"clip", "a"}, {"seconds", 0}}}}};
  const ks::Result<ks::Project> bad = ks::parse_project(j.dump(), "/p/proj.json");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().message.rfind("/p/proj.json: /plan/schedule/0/seconds: ", 0) == 0);
  j["plan"] = {{"seed", "x"}};
  const ks::Result<ks::Project> seed = ks::parse_project(j.dump(), "/p/proj.json");
  REQUIRE_FALSE(seed.ok());
  CHECK(seed.error().message.rfind("/p/proj.json: /plan/seed: ", 0) == 0);
}
