// The Plan panel's check boxes of the clips a plan may play: unticking a clip adds its exact
// name to the plan's exclude list once, ticking it again removes that entry, and globs the user
// wrote stay as they are.

#include "ui/plan_panel.h"

#include <doctest/doctest.h>

#include <string>
#include <vector>

TEST_CASE("unticking a clip excludes it by name once, ticking it lets it in, globs stay") {
  ks::PlanSpec plan;
  plan.exclude = {"walk_*"};
  ks::ui::set_clip_excluded(plan, "run_sad", true);
  ks::ui::set_clip_excluded(plan, "run_sad", true);
  CHECK(plan.exclude == std::vector<std::string>{"walk_*", "run_sad"});
  CHECK(ks::ui::clip_excluded(plan, "run_sad"));
  CHECK_FALSE(ks::ui::clip_excluded(plan, "walk_happy"));  // by a glob, not a check box
  ks::ui::set_clip_excluded(plan, "run_sad", false);
  CHECK(plan.exclude == std::vector<std::string>{"walk_*"});
  ks::ui::set_clip_excluded(plan, "walk_*", false);  // a glob equal to the name goes too
  CHECK(plan.exclude.empty());
}
