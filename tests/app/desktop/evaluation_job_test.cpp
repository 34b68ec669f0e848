// The desktop program's evaluation: invalid requests say why, the figures of a run on the CMU
// files equal the ones computed directly with core/eval (graphs, common starts, dances, scores),
// they do not depend on the thread count, a cancelled run reports itself cancelled, and the
// background job hands back the same figures. Last, the panel drawn headless.

#include "app/desktop/evaluation_job.h"

#include <doctest/doctest.h>

#include <fstream>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <imgui.h>

#include "core/analysis/library_analysis.h"
#include "core/eval/metrics.h"
#include "core/motion/canonical_motion.h"
#include "core/synthesis/style_guide.h"
#include "tests/app/desktop/analysed_files.h"
#include "tests/test_support.h"
#include "tests/ui/headless_imgui.h"
#include "ui/evaluation_panel.h"
#include "ui/library_panel.h"

using namespace ks;
using namespace ks::desktop;

namespace {

struct EvaluationFixture {
  std::shared_ptr<const CachedAnalysis> analysis;
  std::vector<LoadedClip> loaded;
  std::vector<std::string> paths;
  std::string labels_csv;

  EvaluationFixture() {
    const std::vector<std::string> files{test::cmu_bvh("01_01.bvh"), test::cmu_bvh("01_03.bvh"),
                                         test::cmu_bvh("Boxing_Toes.bvh")};
    analysis = test::analyse_files(files).analysis;
    // Loaded in the other order from the analysis, so matching by path is exercised.
    for (auto it = files.rbegin(); it != files.rend(); ++it) {
      Result<LoadedClip> clip = load_clip(*it);
      REQUIRE(clip.ok());
      loaded.push_back(std::move(*clip));
      paths.push_back(*it);
    }
    labels_csv = test::temp_path("eval_labels.csv");
    std::ofstream(labels_csv) << "file,label\n01_01,walk\n01_03.bvh,walk\nBoxing_Toes,boxing\n";
  }

  EvaluationRequest request() const {
    Result<EvaluationRequest> r = make_evaluation_request(analysis, loaded, paths);
    REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().message));
    r->label_rule = labels_csv;
    r->params.t_mg = 0.7;
    r->params.t_lma = 0.5;
    r->runs = 2;
    r->transitions = 30;
    return std::move(*r);
  }
};

const EvaluationFixture& evaluation_fixture() {
  static const EvaluationFixture f;
  return f;
}

// The label costs of the fixture's CSV, computed directly: labels of the analysed clips and the
// 0/1 distances between them.
LabelCosts direct_label_costs(const EvaluationFixture& f) {
  std::vector<std::string> analysed_paths;
  for (const LibraryClip& c : f.analysis->clips) analysed_paths.push_back(c.path);
  Result<LabelRule> rule = parse_label_spec(f.labels_csv);
  REQUIRE(rule.ok());
  Result<ClipLabels> labels = label_clips(*rule, analysed_paths);
  REQUIRE(labels.ok());
  REQUIRE(labels->names == std::vector<std::string>{"boxing", "walk"});
  Result<std::vector<double>> matrix =
      label_distance_matrix(unit_label_distances(labels->names), labels->names);
  REQUIRE(matrix.ok());
  return LabelCosts{labels->clip_label, 2, *matrix};
}

// The canonical motions of the loaded clips, in analysis order (matched by path).
std::vector<CanonicalMotion> canonical_in_analysis_order(const EvaluationFixture& f) {
  std::vector<CanonicalMotion> canonical;
  for (const LibraryClip& c : f.analysis->clips) {
    for (size_t i = 0; i < f.paths.size(); ++i) {
      if (f.paths[i] == c.path)
        canonical.push_back(canonical_motion(f.loaded[i].clip, f.loaded[i].map));
    }
  }
  REQUIRE(canonical.size() == f.analysis->clips.size());
  return canonical;
}

// The transition scores and style drift of the request's runs on `graph`, composed directly:
// run r starts at the common start of the three graphs drawn with seed + r among the frames where
// the policy's segments (of the default minimum length) may start.
struct DirectRuns {
  std::vector<TransitionScore> scores;
  std::vector<double> drift;
};

DirectRuns direct_runs(const EvaluationRequest& request, std::span<const MotionGraph* const> all,
                       const MotionGraph& graph, const CandidateTable& candidates,
                       const StyleGuide& guide, const LabelCosts& costs) {
  DirectRuns runs;
  for (int r = 0; r < request.runs; ++r) {
    PolicyOptions o;
    Result<StartFrame> start = common_start(all, static_cast<uint64_t>(request.seed + r), &o);
    REQUIRE(start.ok());
    o.kind = request.policy;
    o.guide = &guide;
    o.seed = static_cast<uint64_t>(request.seed + r);
    o.start_clip = start->clip;
    o.start_frame = start->frame;
    Result<Composition> c = compose(graph, candidates, o, request.transitions);
    REQUIRE(c.ok());
    runs.scores.push_back(score_transitions(*c, costs));
    Result<double> d = style_drift(*c, guide, guide_weights(graph.params));
    REQUIRE(d.ok());
    runs.drift.push_back(*d);
  }
  return runs;
}

}  // namespace

TEST_CASE("invalid requests fail and say why") {
  KS_REQUIRE_CMU();
  const EvaluationFixture& f = evaluation_fixture();
  CHECK_FALSE(make_evaluation_request(nullptr, f.loaded, f.paths).ok());
  CHECK_FALSE(make_evaluation_request(f.analysis, {}, {}).ok());
  auto fails_with = [](const EvaluationRequest& r, const std::string& part) {
    Result<EvaluationResult> e = evaluate(r);
    REQUIRE_FALSE(e.ok());
    CHECK_MESSAGE(e.error().message.find(part) != std::string::npos, e.error().message);
  };
  EvaluationRequest r = f.request();
  r.label_rule = "";
  fails_with(r, "labels");
  r.label_rule = "regex:([a-z";
  fails_with(r, "regular expression");
  r.label_rule = "regex:(nomatch)";
  fails_with(r, "gives no clip");
  r.label_rule = test::temp_path("no_such_labels.csv");
  fails_with(r, "no_such_labels.csv");
  r = f.request();
  const std::string bad = test::temp_path("bad_distances.csv");
  std::ofstream(bad) << ",walk,boxing\nwalk,0,1\nboxing,x,0\n";
  r.distances_path = bad;
  fails_with(r, "bad_distances.csv:3");
  r = f.request();
  r.runs = 0;
  fails_with(r, "runs");
  r = f.request();
  r.clips.pop_back();
  fails_with(r, "do not match");
  EvaluationRequest empty;
  fails_with(empty, "no analysed library");
}

TEST_CASE("labels of the clips under a rule, in the given order") {
  KS_REQUIRE_CMU();
  const std::vector<std::string> paths{"/a/dataset-1_walk_happy_001.bvh", "/a/other.bvh"};
  Result<std::vector<std::string>> names = clip_label_names(ui::kDatasetOneLabelRule, paths);
  REQUIRE(names.ok());
  CHECK(*names == std::vector<std::string>{"happy", ""});
  CHECK_FALSE(clip_label_names("regex:(", paths).ok());
}

TEST_CASE("the figures equal a direct computation with core/eval, for any thread count") {
  KS_REQUIRE_CMU();
  const EvaluationFixture& f = evaluation_fixture();
  EvaluationRequest request = f.request();
  ThreadPool one(1), two(2);
  request.pool = &one;
  Result<EvaluationResult> a = evaluate(request);
  REQUIRE_MESSAGE(a.ok(), (a.ok() ? "" : a.error().message));
  request.pool = &two;
  Result<EvaluationResult> b = evaluate(request);
  REQUIRE(b.ok());

  // Directly: labels, costs, the three graphs, common starts, R dances per graph, scores.
  const CachedAnalysis& an = *f.analysis;
  std::vector<int32_t> frames;
  for (const LibraryClip& c : an.clips) frames.push_back(c.frames);
  const LabelCosts costs = direct_label_costs(f);
  const std::vector<CanonicalMotion> canonical = canonical_in_analysis_order(f);
  Result<StyleGuide> guide =
      make_style_guide(canonical, an.style_stats, an.distance_min, an.distance_max);
  REQUIRE(guide.ok());
  MotionGraphBuilder builder(&one);
  REQUIRE(builder.set_library(an.candidates, frames).ok());
  MotionGraph graphs[3];
  for (int m = 0; m < 3; ++m) {
    GraphParams p = request.params;
    p.method = kEvaluationMethods[static_cast<size_t>(m)];
    REQUIRE(builder.build(p, graphs[m]).ok());
  }
  const MotionGraph* all[3] = {&graphs[0], &graphs[1], &graphs[2]};
  REQUIRE(a->method_count == 3);
  for (int m = 0; m < 3; ++m) {
    const DirectRuns runs = direct_runs(request, all, graphs[m], an.candidates, *guide, costs);
    const std::vector<double>& drift = runs.drift;
    const RunSummary s = summarize_runs(runs.scores);
    const EdgeLabelScore e = score_graph_edges(graphs[m], costs);
    const MethodFigures& got = a->methods[static_cast<size_t>(m)];
    CAPTURE(m);
    CHECK(got.cost == s.cost);
    CHECK(got.cost_sd == s.cost_sd);
    CHECK(got.same_label_share == s.same_label_share);
    CHECK(got.edge_same_label_share == e.same_label_share());
    CHECK(got.edges == graphs[m].stats.transitions_kept);
    CHECK(got.drift == doctest::Approx((drift[0] + drift[1]) / 2).epsilon(1e-12));
    REQUIRE(got.label_edge_share.size() == 2);
    CHECK(got.label_edge_share[1] == e.per_label[1].share());
    // The same with two threads, to the bit.
    const MethodFigures& other = b->methods[static_cast<size_t>(m)];
    CHECK(other.cost == got.cost);
    CHECK(other.same_label_share == got.same_label_share);
    CHECK(other.drift == got.drift);
    CHECK(other.edges == got.edges);
  }
  CHECK(a->chance == same_label_chance(costs));
  CHECK(a->edge_reduction == edge_reduction(graphs[0].stats.passing, graphs[1].stats.passing));
  CHECK(a->distances == "0/1");
  // Clip labels in analysis order, for the library panel.
  REQUIRE(a->clip_labels.size() == an.clips.size());
  for (size_t c = 0; c < an.clips.size(); ++c) {
    CHECK(a->clip_labels[c] == (an.clips[c].name == "Boxing_Toes" ? "boxing" : "walk"));
  }
}

TEST_CASE("a cancelled evaluation says so, the job hands back the direct figures") {
  KS_REQUIRE_CMU();
  const EvaluationFixture& f = evaluation_fixture();
  CancelFlag cancel;
  cancel.request();
  Result<EvaluationResult> stopped = evaluate(f.request(), nullptr, &cancel);
  REQUIRE_FALSE(stopped.ok());
  CHECK(stopped.error().message == "cancelled");

  Result<EvaluationResult> direct = evaluate(f.request());
  REQUIRE(direct.ok());
  EvaluationJob job;
  CHECK(job.state() == EvaluationJobState::idle);
  job.start(f.request());
  CHECK(job.state() == EvaluationJobState::running);
  REQUIRE(job.wait(120.0));
  REQUIRE_MESSAGE(job.state() == EvaluationJobState::finished, job.message());
  REQUIRE(job.result() != nullptr);
  CHECK(job.result()->methods[1].cost == direct->methods[1].cost);
  CHECK(job.result()->methods[0].edges == direct->methods[0].edges);

  // A failing run keeps the last figures and says why.
  EvaluationRequest bad = f.request();
  bad.label_rule = "regex:(nomatch)";
  job.start(std::move(bad));
  REQUIRE(job.wait(120.0));
  CHECK(job.state() == EvaluationJobState::failed);
  CHECK(job.message().find("gives no clip") != std::string::npos);
  CHECK(job.result() != nullptr);

  // A run replaced by a new one, then cancelled: the job ends cancelled, never waiting.
  EvaluationRequest big = f.request();
  big.transitions = 100000;
  job.start(big);
  job.start(big);
  job.cancel();
  REQUIRE(job.wait(120.0));
  CHECK((job.state() == EvaluationJobState::cancelled ||
         job.state() == EvaluationJobState::finished));
}

namespace {

// Clicks a grid over the window, top to bottom, calling `frame` with the mouse at each point
// (down, then up) until `done` says to stop; returns whether it did.
template <typename Frame, typename Done>
bool sweep(float width, float height, Frame frame, Done done) {
  ImGuiIO& io = ImGui::GetIO();
  for (float y = 2.0f; y < height; y += 5.0f) {
    for (float x = 8.0f; x < width; x += 24.0f) {
      for (bool down : {false, true, false}) {
        io.MousePos = ImVec2(x, y);
        io.MouseDown[0] = down;
        ImGui::NewFrame();
        frame();
        ImGui::Render();
        if (done()) return true;
      }
    }
  }
  return false;
}

}  // namespace

TEST_CASE("evaluation panel drawn headless: the dataset button fills the rule, Run asks to run") {
  KS_REQUIRE_CMU();
  const EvaluationFixture& f = evaluation_fixture();
  Result<EvaluationResult> figures = evaluate(f.request());
  REQUIRE(figures.ok());
  test::HeadlessImGui imgui(700.0f, 900.0f);
  ui::EvaluationSettings settings;
  settings.folded_at_start = false;
  ui::EvaluationView view;
  view.status = ui::EvaluationStatus::finished;
  view.figures = &*figures;
  view.clip_count = 3;
  view.policy = "highest";
  const ui::Rect rect{0, 0, 700, 900};
  ui::EvaluationAction seen;
  bool labels_first = false;
  const bool ran = sweep(
      700.0f, 900.0f,
      [&] {
        const ui::EvaluationAction a = ui::draw_evaluation_panel(settings, view, rect, true);
        if (a.labels_changed && !seen.run) labels_first = true;
        seen.labels_changed |= a.labels_changed;
        seen.run |= a.run;
      },
      [&] { return seen.run; });
  CHECK(ran);
  CHECK(labels_first);  // Run is disabled until there is a rule; the button gives one
  CHECK(settings.label_rule == ui::kDatasetOneLabelRule);
  CHECK(ImGui::GetDrawData() != nullptr);

  // Running: Cancel asks to cancel; a failure and a bad rule are shown without a crash.
  view.status = ui::EvaluationStatus::running;
  view.progress = 0.4;
  bool cancelled = false;
  CHECK(sweep(
      700.0f, 900.0f,
      [&] { cancelled |= ui::draw_evaluation_panel(settings, view, rect, true).cancel; },
      [&] { return cancelled; }));
  view.status = ui::EvaluationStatus::failed;
  view.message = "labels.csv:3: expected 2 cells";
  view.rule_message = "regex: missing )";
  ImGui::NewFrame();
  const ui::EvaluationAction none = ui::draw_evaluation_panel(settings, view, rect, true);
  ImGui::Render();
  CHECK_FALSE(none.run);
  view.status = ui::EvaluationStatus::no_analysis;
  ImGui::NewFrame();
  ui::draw_evaluation_panel(settings, view, rect, true);
  ImGui::Render();
}

TEST_CASE("library panel drawn headless: labels column and the fix-it button of a failed file") {
  KS_REQUIRE_CMU();
  const EvaluationFixture& f = evaluation_fixture();
  test::HeadlessImGui imgui(700.0f, 900.0f);
  const std::vector<ui::FailedFile> failed = {
      {"/x/broken.bvh", "/x/broken.bvh:3: bad"},
      {"/x/joints.bvh", "joint map: could not find roles l_hand"}};
  const std::vector<uint8_t> fixable = {0, 1};
  const std::vector<std::string> labels = {"boxing", "", "walk"};
  ui::LibraryListing listing;
  listing.clips = f.loaded;
  listing.failed = failed;
  listing.fixable = fixable;
  listing.labels = labels;
  const ui::Rect rect{0, 0, 700, 900};
  int fix = -1;
  CHECK(sweep(
      700.0f, 900.0f,
      [&] {
        const ui::LibraryAction a = ui::draw_library_panel_actions(listing, rect, true);
        if (a.fix_failed >= 0) fix = a.fix_failed;
      },
      [&] { return fix >= 0; }));
  CHECK(fix == 1);
}
