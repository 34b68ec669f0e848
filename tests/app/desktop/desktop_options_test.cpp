// The desktop program's command line: inputs, --screenshot, --frames (which, without a
// screenshot, closes the window after that many frames), --window WxH, --state-out and
// --autosave-seconds.

#include <doctest/doctest.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "app/desktop/desktop_options.h"

using ks::desktop::DesktopOptions;
using ks::desktop::parse_options;

namespace {

ks::Result<DesktopOptions> parse(std::initializer_list<const char*> args) {
  std::vector<const char*> argv{"kinesphere"};
  argv.insert(argv.end(), args.begin(), args.end());
  return parse_options(static_cast<int>(argv.size()), argv.data());
}

}  // namespace

TEST_CASE("bad arguments are refused with a message that names them") {
  for (const auto& args : std::vector<std::vector<const char*>>{{"--frames"},
                                                                {"--frames", "0"},
                                                                {"--frames", "3x"},
                                                                {"--screenshot"},
                                                                {"--window"},
                                                                {"--window", "800"},
                                                                {"--window", "0x600"},
                                                                {"800x600", "--window", "800x"},
                                                                {"--window", "x600"},
                                                                {"--window", "20000x600"},
                                                                {"--window", "-5x600"},
                                                                {"--bogus"}}) {
    std::vector<const char*> argv{"kinesphere"};
    argv.insert(argv.end(), args.begin(), args.end());
    const auto options = parse_options(static_cast<int>(argv.size()), argv.data());
    CAPTURE(args.back());
    REQUIRE_FALSE(options.ok());
    CHECK_FALSE(options.error().message.empty());
  }
}

TEST_CASE("no arguments mean the default library in the default window") {
  const auto options = parse({});
  REQUIRE(options.ok());
  CHECK(options->inputs.empty());
  CHECK_FALSE(options->screenshot.has_value());
  CHECK_FALSE(options->close_after_frames);
  CHECK(options->window_width == 1280);
  CHECK(options->window_height == 720);
  CHECK_FALSE(options->sweep_sliders);
  const auto sweep = parse({"--sweep-sliders", "clips"});
  REQUIRE(sweep.ok());
  CHECK(sweep->sweep_sliders);
  CHECK(sweep->inputs == std::vector<std::string>{"clips"});
}

TEST_CASE("a screenshot renders N frames, without one, N frames close the window") {
  const auto shot = parse({"a.bvh", "--screenshot", "out.png", "--frames", "7"});
  REQUIRE(shot.ok());
  CHECK(shot->inputs == std::vector<std::string>{"a.bvh"});
  CHECK(*shot->screenshot == "out.png");
  CHECK(shot->frames == 7);
  CHECK_FALSE(shot->close_after_frames);

  const auto close = parse({"--frames", "1", "lib"});
  REQUIRE(close.ok());
  CHECK(close->close_after_frames);
  CHECK(close->frames == 1);
  CHECK(close->inputs == std::vector<std::string>{"lib"});
}

TEST_CASE("--window sets the window size, tiny sizes included") {
  const auto options = parse({"--window", "200x150"});
  REQUIRE(options.ok());
  CHECK(options->window_width == 200);
  CHECK(options->window_height == 150);
  const auto one = parse({"--window", "1x1"});
  REQUIRE(one.ok());
  CHECK(one->window_width == 1);
}

TEST_CASE("a .json argument is a project to open, alone") {
  const auto project = parse({"work/Duet.JSON", "--screenshot", "out.png"});
  REQUIRE(project.ok());
  REQUIRE(project->project.has_value());
  CHECK(*project->project == "work/Duet.JSON");
  CHECK(project->inputs.empty());
  CHECK(*project->screenshot == "out.png");

  CHECK_FALSE(parse({"a.bvh"})->project.has_value());
  CHECK_FALSE(parse({".json"})->project.has_value());  // a file called ".json" is no project name

  const auto two = parse({"a.json", "b.json"});
  REQUIRE_FALSE(two.ok());
  CHECK(two.error().message.find("b.json") != std::string::npos);
  const auto mixed = parse({"a.json", "clips/"});
  REQUIRE_FALSE(mixed.ok());
  CHECK(mixed.error().message.find("a.json") != std::string::npos);
}

TEST_CASE("--state-out names the file of what the window shows, --autosave-seconds the interval") {
  const auto defaults = parse({});
  REQUIRE(defaults.ok());
  CHECK_FALSE(defaults->state_out.has_value());
  CHECK(defaults->autosave_seconds == 30.0);
  const auto set = parse({"--state-out", "/tmp/state.json", "--autosave-seconds", "0.5"});
  REQUIRE(set.ok());
  CHECK(set->state_out == "/tmp/state.json");
  CHECK(set->autosave_seconds == 0.5);
  CHECK(parse({"--autosave-seconds", "0"}).ok());  // whenever something changed
  for (const char* bad : {"-1", "soon", "1s", "inf", "nan", ""}) {
    CAPTURE(bad);
    const auto refused = parse({"--autosave-seconds", bad});
    REQUIRE_FALSE(refused.ok());
    CHECK(refused.error().message.rfind("--autosave-seconds:", 0) == 0);
  }
  CHECK_FALSE(parse({"--autosave-seconds"}).ok());
  CHECK_FALSE(parse({"--state-out"}).ok());
}

TEST_CASE("--plan names a plan to follow and --dump-state the session file, beside a project") {
  const auto set = parse({"p.json", "--plan", "two_targets.json", "--dump-state", "/tmp/s.json"});
  REQUIRE(set.ok());
  CHECK(set->project == "p.json");  // the plan's .json is the option's value, not a project
  CHECK(set->plan == "two_targets.json");
  CHECK(set->dump_state == "/tmp/s.json");
  const auto none = parse({});
  REQUIRE(none.ok());
  CHECK_FALSE(none->plan.has_value());
  CHECK_FALSE(none->dump_state.has_value());
  const auto missing = parse({"--plan"});
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().message == "--plan needs a file name");
  CHECK_FALSE(parse({"--dump-state"}).ok());
}

TEST_CASE("--soak drives the program for its seconds, writing into --soak-folder") {
  CHECK(parse({})->soak_seconds == 0.0);
  const auto set = parse({"--soak", "600", "--soak-folder", "/tmp/soak"});
  REQUIRE(set.ok());
  CHECK(set->soak_seconds == 600.0);
  CHECK(set->soak_folder == "/tmp/soak");
  const auto no_folder = parse({"--soak", "600"});
  REQUIRE_FALSE(no_folder.ok());
  CHECK(no_folder.error().message.find("--soak-folder") != std::string::npos);
  const auto bad = parse({"--soak", "ten", "--soak-folder", "/tmp/soak"});
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().message.rfind("--soak:", 0) == 0);
  CHECK_FALSE(parse({"--soak-folder"}).ok());
}

TEST_CASE("--compare takes two sides and --ab-study a results file, not both at once") {
  auto compare = parse({"lib", "--compare", "mg,lmamg"});
  REQUIRE(compare.ok());
  CHECK(compare->compare == std::optional<std::string>("mg,lmamg"));
  CHECK_FALSE(compare->ab_study.has_value());
  auto ab = parse({"lib", "--ab-study", "answers.csv"});
  REQUIRE(ab.ok());
  CHECK(ab->ab_study == std::optional<std::string>("answers.csv"));
  CHECK(ab->inputs == std::vector<std::string>{"lib"});  // the CSV is no input
  auto one_side = parse({"--compare", "mg"});
  REQUIRE_FALSE(one_side.ok());
  CHECK(one_side.error().message.find("two methods") != std::string::npos);
  auto both = parse({"--compare", "mg,lmamg", "--ab-study", "a.csv"});
  REQUIRE_FALSE(both.ok());
  CHECK(both.error().message.find("one of them") != std::string::npos);
  CHECK_FALSE(parse({"--ab-study"}).ok());
}
