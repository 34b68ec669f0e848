// Tests of the evaluation set-up (core/workflow/evaluation_setup.h): bad label specs and
// distance tables, rules that label no clip, unreadable examples and mistyped schedules, each
// failure naming its step; then a whole set-up on the CMU files lent to run_evaluation.

#include "core/workflow/evaluation_setup.h"

#include <doctest/doctest.h>

#include <fstream>

#include "core/analysis/library_analysis.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

using ks::test::contains;

// An analysis of three clips with no style statistics (so no guide can be made from it).
CachedAnalysis three_clips() {
  CachedAnalysis a;
  for (const char* name : {"walk_1", "walk_2", "box_1"}) {
    LibraryClip c;
    c.path = std::string("/lib/") + name + ".bvh";
    c.name = name;
    c.frames = 100;
    a.clips.push_back(c);
  }
  return a;
}

LabelSources sources(const std::string& spec) {
  Result<LabelSources> s = read_label_sources({spec, ""});
  REQUIRE_MESSAGE(s.ok(), (s.ok() ? "" : s.error().message));
  return std::move(*s);
}

}  // namespace

TEST_CASE("read_label_sources: bad specs and distance tables") {
  CHECK(contains(read_label_sources({"regex:([a", ""}).error().message, "bad regular expression"));
  CHECK(contains(read_label_sources({"regex:abc", ""}).error().message, "no capture group"));
  CHECK(contains(read_label_sources({"/no/labels.csv", ""}).error().message, "/no/labels.csv"));
  const std::string table = test::temp_path("setup_distances.csv");
  std::ofstream(table) << ",walk,box\nwalk,0,1\nbox,0.5,0\n";
  Result<LabelSources> asymmetric = read_label_sources({"regex:(x)", table});
  REQUIRE_FALSE(asymmetric.ok());
  CHECK(contains(asymmetric.error().message, table + ":2: not symmetric"));
  std::filesystem::remove(table);
  Result<LabelSources> fine = read_label_sources({"regex:^([a-z]+)_", ""});
  REQUIRE(fine.ok());
  CHECK(fine->spec == "regex:^([a-z]+)_");
  CHECK_FALSE(fine->distances.has_value());  // the 0/1 table, made once the labels are known
}

TEST_CASE("make_evaluation_setup: each failure names its step") {
  const CachedAnalysis a = three_clips();
  const LibraryView view{"lib.ksa", &a, {}};
  EvaluationSetupStep step = EvaluationSetupStep::none;

  Result<EvaluationSetup> none = make_evaluation_setup(sources("regex:^(zz)"), view, {}, &step);
  REQUIRE_FALSE(none.ok());
  CHECK(none.error().message == "labels: 'regex:^(zz)' gives no clip of lib.ksa a label");
  CHECK(step == EvaluationSetupStep::labels);

  // Labels are fine (walk, walk, box); the guide needs the motions and the style statistics.
  Result<EvaluationSetup> no_guide =
      make_evaluation_setup(sources("regex:^([a-z]+)_"), view, {}, &step);
  REQUIRE_FALSE(no_guide.ok());
  CHECK(no_guide.error().message.rfind("lib.ksa: ", 0) == 0);
  CHECK(step == EvaluationSetupStep::guide);

  EvaluationSetupOptions example;
  example.example_path = "/no/such/example.bvh";
  Result<EvaluationSetup> unreadable =
      make_evaluation_setup(sources("regex:^([a-z]+)_"), view, example, &step);
  REQUIRE_FALSE(unreadable.ok());
  CHECK(contains(unreadable.error().message, "/no/such/example.bvh"));
  CHECK(step == EvaluationSetupStep::example);

  const LibraryView no_library{"lib.ksa", nullptr, {}};
  CHECK_FALSE(make_evaluation_setup(sources("regex:(x)"), no_library, {}).ok());
}

TEST_CASE("make_evaluation_setup on the CMU files: labels, costs, example, schedule, input") {
  KS_REQUIRE_CMU();
  const std::vector<std::string> files{test::cmu_bvh("01_01.bvh"), test::cmu_bvh("01_03.bvh"),
                                       test::cmu_bvh("Boxing_Toes.bvh")};
  Result<LibraryAnalysis> analysed = analyze_library(files);
  REQUIRE_MESSAGE(analysed.ok(), (analysed.ok() ? "" : analysed.error().message));
  CachedAnalysis a;
  a.clips = analysed->clips;
  a.candidates = analysed->candidates;
  a.style_stats = analysed->style_stats;
  a.distance_min = analysed->distance_min;
  a.distance_max = analysed->distance_max;
  std::vector<CanonicalMotion> canonical;
  for (const std::string& f : files) {
    Result<LoadedClip> clip = load_clip(f);
    REQUIRE(clip.ok());
    canonical.push_back(canonical_motion(clip->clip, clip->map));
  }
  const LibraryView view{"cmu", &a, canonical};
  // 01_01 and 01_03 are labelled "01", Boxing_Toes "Boxing" by the file name's first word.
  const LabelSources labels = sources("regex:^([A-Za-z0-9]+)_");

  EvaluationSetupOptions example;
  example.example_path = test::cmu_bvh("01_01.bvh");
  example.example_labels = "01@0,Boxing@300";
  EvaluationSetupStep step = EvaluationSetupStep::labels;
  Result<EvaluationSetup> setup = make_evaluation_setup(labels, view, example, &step);
  REQUIRE_MESSAGE(setup.ok(), (setup.ok() ? "" : setup.error().message));
  CHECK(step == EvaluationSetupStep::none);
  CHECK(setup->labels.names == std::vector<std::string>{"01", "Boxing"});
  CHECK(setup->costs.clip_label == std::vector<int32_t>{0, 0, 1});
  // The 0/1 table: D(01, Boxing) = 1.
  CHECK(setup->costs.distance == std::vector<double>{0.0, 1.0, 1.0, 0.0});
  CHECK(setup->frame_counts ==
        std::vector<int32_t>{a.clips[0].frames, a.clips[1].frames, a.clips[2].frames});
  REQUIRE(setup->schedule.has_value());
  CHECK(setup->schedule->start_frame == std::vector<int64_t>{0, 300});
  CHECK(setup->schedule->label == std::vector<int32_t>{0, 1});
  REQUIRE(setup->example.has_value());
  CHECK(setup->example->frame_count == 688);
  CHECK(setup->guide.has_example());

  const EvaluationInput in = setup->input(view);
  CHECK(in.candidates == &a.candidates);
  CHECK(in.canonical.data() == canonical.data());
  CHECK(in.guide == &setup->guide);
  CHECK(in.costs == &setup->costs);
  CHECK(in.example == &*setup->example);
  CHECK(in.schedule == &*setup->schedule);
  CHECK(in.library_name == "cmu");
  CHECK(in.example_name == test::cmu_bvh("01_01.bvh"));

  // A schedule naming a label the library lacks is the schedule step's failure.
  example.example_labels = "01@0,run@100";
  Result<EvaluationSetup> unknown = make_evaluation_setup(labels, view, example, &step);
  REQUIRE_FALSE(unknown.ok());
  CHECK(contains(unknown.error().message, "'run' is not a label of the library"));
  CHECK(step == EvaluationSetupStep::schedule);
  // Without --example-labels the library's rule labels the example by its file name: "01".
  example.example_labels.reset();
  Result<EvaluationSetup> by_name = make_evaluation_setup(labels, view, example, &step);
  REQUIRE(by_name.ok());
  CHECK(by_name->schedule->label == std::vector<int32_t>{0});
}
