// Plans in the desktop program, on two real CMU clips (01_01 and 01_03): a plan given before
// the analysis is followed once it is ready, with its start, length, seed and blend; a passage
// it must keep plays whole; a plan naming a clip the library lacks is refused naming the field;
// and the session dump of --dump-state holds the dancer's rule, plan and segments by clip name.

#include "app/desktop/dance_plan.h"

#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "app/desktop/session_dump.h"
#include "tests/app/desktop/controllers_fixture.h"
#include "tests/test_support.h"

namespace {

// The analysis index of clip `name`, or -1.
int clip_index(const ks::desktop::DanceController& dance, const std::string& name) {
  const auto names = dance.clip_names();
  for (size_t k = 0; k < names.size(); ++k) {
    if (names[k] == name) return static_cast<int>(k);
  }
  return -1;
}

}  // namespace

TEST_CASE("a plan given before the analysis is followed once it is ready") {
  KS_REQUIRE_CMU();
  ks::test::Controllers c;
  ks::PlanSpec plan;
  plan.transitions = 3;
  plan.seed = 5;
  plan.policy = ks::PolicyKind::compose;
  plan.start = ks::PlanStartSpec{"01_03", std::nullopt};
  plan.blend = 20;
  REQUIRE(c.dance.use_plan(plan).ok());
  CHECK_FALSE(c.dance.plan_followed());                 // no library yet
  c.dance.settings().policy = ks::PolicyKind::highest;  // the plan's rule replaces it
  REQUIRE(c.adopt_cmu_pair());
  REQUIRE_MESSAGE(c.dance.plan_followed(), c.dance.dance_message());
  CHECK(c.dance.settings().policy == ks::PolicyKind::compose);
  CHECK(c.dance.settings().seed == 5);
  CHECK(c.dance.blend().window == 20);
  const ks::Composition& dance = c.dance.composer().composition();
  CHECK(dance.transitions.size() == 3);
  REQUIRE_FALSE(dance.segments.empty());
  CHECK(dance.segments[0].clip == clip_index(c.dance, "01_03"));
  REQUIRE(c.dance.composer().plan() != nullptr);

  // The dump names the rule, the plan (as its file has it) and the segments by clip name.
  const nlohmann::json j = nlohmann::json::parse(ks::desktop::session_json(c.dance));
  REQUIRE(j["dancers"].size() == 1);
  const nlohmann::json& d = j["dancers"][0];
  CHECK(d["method"] == "lmamg");
  CHECK(d["policy"] == "compose");
  CHECK(d["plan"]["seed"] == 5);
  CHECK(d["plan"]["start"]["clip"] == "01_03");
  CHECK(d["plan_followed"] == true);
  CHECK(d["blend"] == 20);
  REQUIRE(d["segments"].size() == dance.segments.size());
  CHECK(d["segments"][0]["clip"] == "01_03");
  CHECK(d["segments"][0]["first"] == dance.segments[0].first);
  CHECK(d["segments"][0]["last"] == dance.segments[0].last);
  CHECK(j["sliders"]["t_mg"] == 0.7);
  CHECK(j["sliders"]["t_lma"] == 0.5);
  CHECK(j["sliders"]["cuts"] == 3);

  // Stopping the plan keeps the dance; the next one is composed without it.
  c.dance.clear_plan();
  CHECK_FALSE(c.dance.plan().has_value());
  CHECK(c.dance.composer().plan() == nullptr);
  CHECK(nlohmann::json::parse(ks::desktop::session_json(c.dance))["dancers"][0]["plan"].is_null());
}

TEST_CASE("a passage the plan must keep plays whole, in one segment") {
  KS_REQUIRE_CMU();
  ks::test::Controllers c;
  c.dance.settings().transitions = 4;
  REQUIRE(c.adopt_cmu_pair());
  ks::PlanSpec plan;
  plan.must = {{"01_01", ks::PlanFrames{100, 160}}};
  REQUIRE_MESSAGE(c.dance.use_plan(plan).ok(), c.dance.dance_message());
  const int clip = clip_index(c.dance, "01_01");
  bool kept = false;
  for (const ks::CompositionSegment& s : c.dance.composer().composition().segments) {
    kept |= s.clip == clip && s.first <= 100 && s.last >= 160;
  }
  CHECK(kept);
}

TEST_CASE("a plan naming a clip the library lacks is refused naming the field") {
  KS_REQUIRE_CMU();
  ks::test::Controllers c;
  REQUIRE(c.adopt_cmu_pair());
  const ks::Composition before = c.dance.composer().composition();
  ks::PlanSpec plan;
  plan.path = "p.json";
  plan.schedule = {{ks::PlanTargetKind::clip, "01_99", 30.0}};
  const ks::Status s = c.dance.use_plan(plan);
  REQUIRE_FALSE(s.ok());
  CHECK(s.error().message.find("p.json: /schedule/0/clip") != std::string::npos);
  CHECK(c.dance.dance_message().find("/schedule/0/clip") != std::string::npos);
  CHECK_FALSE(c.dance.plan_followed());
  CHECK(c.dance.composer().composition().segments.size() == before.segments.size());

  // A plan that reading would refuse is not taken at all.
  ks::PlanSpec bad;
  bad.blend = 0;
  CHECK_FALSE(c.dance.use_plan(bad).ok());
  CHECK(c.dance.plan()->schedule.size() == 1);  // still the one above
}
