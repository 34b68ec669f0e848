// Labels and the evaluation in the desktop program: the label of every clip under a typed rule
// and the panel's counts (over the analysed clips), a rule that does not parse, labelling again
// only when the clips change, and a run asked for before there is an analysis.

#include "app/desktop/evaluation_controller.h"

#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "app/desktop/clip_library.h"
#include "tests/test_support.h"

using ks::desktop::ClipLibrary;
using ks::desktop::EvaluationController;

namespace {

// An analysis of the first `count` clips of `library` (only the clip list matters here).
ks::CachedAnalysis analysis_of(const ClipLibrary& library, size_t count) {
  ks::CachedAnalysis a;
  for (size_t k = 0; k < count; ++k) {
    a.clips.push_back({library.paths()[k], library.clips()[k].clip.name,
                       library.clips()[k].clip.frame_count, 30.0, 1.0, false});
  }
  return a;
}

ClipLibrary three_cmu_clips() {
  ClipLibrary library;
  library.add({ks::test::cmu_bvh("01_01.bvh"), ks::test::cmu_bvh("01_03.bvh"),
               ks::test::cmu_bvh("Boxing_Toes.bvh")});
  REQUIRE(library.clips().size() == 3);
  return library;
}

}  // namespace

TEST_CASE("a rule labels every clip, and the panel counts the labelled clips and labels") {
  KS_REQUIRE_CMU();
  const ClipLibrary library = three_cmu_clips();
  const ks::CachedAnalysis all = analysis_of(library, 3);
  EvaluationController evaluation;
  evaluation.refresh(library);
  CHECK(evaluation.clip_labels().empty());  // no rule yet
  CHECK(evaluation.view(&all, 3).labelled_clips == -1);

  // "01_01" and "01_03" give 01 and 03; Boxing_Toes has no match.
  evaluation.settings().label_rule = "regex:01_(\\d+)";
  evaluation.relabel(library);
  const std::vector<std::string> labels(evaluation.clip_labels().begin(),
                                        evaluation.clip_labels().end());
  CHECK(labels == std::vector<std::string>{"01", "03", ""});
  const ks::ui::EvaluationView view = evaluation.view(&all, 3);
  CHECK(view.labelled_clips == 2);
  CHECK(view.label_count == 2);
  CHECK(view.clip_count == 3);
  CHECK(view.rule_message.empty());
  CHECK(view.status == ks::ui::EvaluationStatus::idle);

  // One label for both numbered clips.
  evaluation.settings().label_rule = "regex:(01)_";
  evaluation.relabel(library);
  CHECK(evaluation.view(&all, 3).labelled_clips == 2);
  CHECK(evaluation.view(&all, 3).label_count == 1);
}

TEST_CASE("a rule that does not parse says why, and labels again only when the clips change") {
  KS_REQUIRE_CMU();
  const ClipLibrary library = three_cmu_clips();
  const ks::CachedAnalysis all = analysis_of(library, 3);
  EvaluationController evaluation;
  evaluation.settings().label_rule = "regex:([";
  evaluation.refresh(library);
  CHECK_FALSE(evaluation.view(&all, 3).rule_message.empty());
  CHECK(evaluation.clip_labels().empty());

  // The same clips: refresh keeps the last labels even though the rule changed.
  evaluation.settings().label_rule = "regex:(Boxing)";
  evaluation.refresh(library);
  CHECK_FALSE(evaluation.view(&all, 3).rule_message.empty());
  evaluation.relabel(library);
  CHECK(evaluation.view(&all, 3).rule_message.empty());
  CHECK(evaluation.view(&all, 3).labelled_clips == 1);
}

TEST_CASE("without an analysis the panel has nothing to run, and a run says why it cannot") {
  KS_REQUIRE_CMU();
  const ClipLibrary library = three_cmu_clips();
  const ks::CachedAnalysis all = analysis_of(library, 3);
  EvaluationController evaluation;
  CHECK(evaluation.view(nullptr, 3).status == ks::ui::EvaluationStatus::no_analysis);
  evaluation.start(nullptr, library, ks::GraphParams{});
  const ks::ui::EvaluationView view = evaluation.view(&all, 3);
  CHECK(view.status == ks::ui::EvaluationStatus::failed);
  CHECK_FALSE(view.message.empty());
  CHECK(evaluation.job().state() == ks::desktop::EvaluationJobState::idle);
}

TEST_CASE("labelled clips are counted over the analysed clips, as the evaluation uses them") {
  // Issue 14, point 10: "174 of 174 clips labelled" while the analysis held 170 clips.
  KS_REQUIRE_CMU();
  const ClipLibrary library = three_cmu_clips();
  // Boxing_Toes (the third) stands for a clip the analysis left out as too short.
  const ks::CachedAnalysis two = analysis_of(library, 2);
  EvaluationController evaluation;
  evaluation.settings().label_rule = "regex:(\\w+)";  // every clip has a label
  evaluation.relabel(library);
  CHECK(evaluation.clip_labels().size() == 3);  // the library's column labels every clip
  const ks::ui::EvaluationView view = evaluation.view(&two, 3);
  CHECK(view.clip_count == 2);
  CHECK(view.labelled_clips == 2);
  CHECK(view.label_count == 2);  // "01_01" and "01_03"
  CHECK(view.loaded_clips == 3);
  CHECK(ks::ui::labelled_text(view) ==
        "2 of 2 analysed clips labelled, 2 styles (1 more clip too short to analyse)");

  // A mirrored copy is an analysed clip with its file's label.
  ks::CachedAnalysis mirrored = two;
  mirrored.clips.push_back(two.clips[0]);
  mirrored.clips.back().mirror = true;
  const ks::ui::EvaluationView with_copy = evaluation.view(&mirrored, 3);
  CHECK(with_copy.clip_count == 3);
  CHECK(with_copy.labelled_clips == 3);
  CHECK(with_copy.label_count == 2);
  CHECK(ks::ui::labelled_text(with_copy) == "3 of 3 analysed clips labelled, 2 styles");
}
