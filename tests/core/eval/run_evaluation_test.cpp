// Tests of run_evaluation (core/eval/evaluation.h) on a hand-made library whose dances are known
// before they are walked: three clips joined in one cycle, so every figure below is worked out
// on paper in the comment beside it.

#include "core/eval/evaluation.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <vector>

#include "tests/core/synthesis/policy_fixtures.h"

using namespace ks;

namespace {

using ks::test::row;

// Three clips of 300 frames; clips 0 and 1 are labelled a, clip 2 b, D(a, b) = 0.6. Each clip is
// entered at frame 51 and left at frame 200 only, so the kept run of each clip ends at 200 and
// every walk goes round the cycle 0 → 1 → 2 → 0:
//   0@200 → 1@50  P 0.95, S 0.9   a → a, cost 0
//   1@200 → 2@50  P 0.95, S 0.9   a → b, cost 0.6
//   2@200 → 0@50  P 0.95, S 0.9   b → a, cost 0.6
//   0@200 → 2@50  P 0.92, S 0.5   a → b: an MG edge (P ≥ 0.9) that fails T_LMA = 0.8; MG's
//                                 highest policy prefers 0 → 1 (P 0.95), so MG walks the cycle.
struct CycleLibrary {
  CandidateTable table;
  std::vector<int32_t> frames = {300, 300, 300};
  std::vector<CanonicalMotion> motions;
  StyleGuide guide;
  LabelCosts costs;

  CycleLibrary() {
    table.push_back(row(0, 200, 1, 50, 0.95f, 0.9f));
    table.push_back(row(1, 200, 2, 50, 0.95f, 0.9f));
    table.push_back(row(2, 200, 0, 50, 0.95f, 0.9f));
    table.push_back(row(0, 200, 2, 50, 0.92f, 0.5f));
    // Every joint stands still at the same place in every clip: no velocity change anywhere, so
    // the smoothness figures are 0.
    for (int c = 0; c < 3; ++c) {
      motions.push_back(test::lifted_motion(300, [](int) { return 0.0; }));
      // One style angle everywhere: S = (1 + cos 0) / 2 = 1 between any two windows, drift 0.
      guide.library.push_back(test::angle_vectors(300, [](int) { return 0.0; }));
    }
    guide.library_motions = motions;
    guide.distance_min = 0.0;
    guide.distance_max = 1.0;
    costs.clip_label = {0, 0, 1};
    costs.label_count = 2;
    costs.distance = {0.0, 0.6, 0.6, 0.0};
  }

  EvaluationInput input() const {
    EvaluationInput in;
    in.candidates = &table;
    in.frame_counts = frames;
    in.canonical = motions;
    in.guide = &guide;
    in.costs = &costs;
    in.policy.avoid_recent = 0;  // the cycle is the only way on; no skip counters to follow
    in.runs = 2;
    in.transitions = 3;  // once round the cycle, from whichever clip a run starts in
    in.seed = 7;
    in.library_name = "cycle";
    return in;
  }
};

}  // namespace

TEST_CASE("run_evaluation refuses every invalid input") {
  const CycleLibrary lib;
  EvaluationInput in = lib.input();
  CHECK(run_evaluation(in).ok());
  in.candidates = nullptr;
  CHECK_FALSE(run_evaluation(in).ok());
  in = lib.input();
  in.guide = nullptr;
  CHECK_FALSE(run_evaluation(in).ok());
  in = lib.input();
  in.costs = nullptr;
  CHECK_FALSE(run_evaluation(in).ok());
  in = lib.input();
  in.runs = 0;
  CHECK_FALSE(run_evaluation(in).ok());
  in = lib.input();
  in.transitions = 0;
  CHECK_FALSE(run_evaluation(in).ok());
  in = lib.input();
  in.blend = 0;
  CHECK_FALSE(run_evaluation(in).ok());
  in = lib.input();
  in.example = &lib.motions[0];  // an example without its label schedule
  CHECK_FALSE(run_evaluation(in).ok());
  in = lib.input();
  in.canonical = std::span<const CanonicalMotion>(lib.motions.data(), 2);
  Result<Evaluation> short_motions = run_evaluation(in);
  REQUIRE_FALSE(short_motions.ok());
  CHECK(short_motions.error().message.rfind("cycle: ", 0) == 0);  // names the library
}

TEST_CASE("run_evaluation on a three-clip cycle: figures worked out by hand") {
  const CycleLibrary lib;
  Result<Evaluation> made = run_evaluation(lib.input());
  REQUIRE_MESSAGE(made.ok(), (made.ok() ? "" : made.error().message));
  const Evaluation& ev = *made;
  REQUIRE(ev.method_count == 3);  // equal weights: LMA MG* keeps BODY, EFFORT and SHAPE
  CHECK_FALSE(ev.cancelled);
  REQUIRE(ev.starts.size() == 2);
  const MethodEvaluation& mg = ev.methods[0];
  const MethodEvaluation& lma = ev.methods[1];
  const MethodEvaluation& lma27 = ev.methods[2];

  // Edges: MG passes and keeps all four rows; LMA MG and LMA MG* (all similarities equal, so
  // dropping SPACE changes no S) the three of the cycle.
  CHECK(mg.graph.stats.passing == 4);
  CHECK(mg.graph.stats.transitions_kept == 4);
  CHECK(lma.graph.stats.passing == 3);
  CHECK(lma.graph.stats.transitions_kept == 3);
  CHECK(lma27.graph.stats.passing == 3);
  // Edge reduction 1 − 3/4.
  CHECK(edge_reduction(mg.graph.stats.passing, lma.graph.stats.passing) == doctest::Approx(0.25));

  for (const MethodEvaluation* m : {&mg, &lma, &lma27}) {
    REQUIRE(m->runs.size() == 2);
    for (const Composition& c : m->runs) {
      // Start clip s, then s + 1, s + 2 and s again (mod 3).
      REQUIRE(c.transitions.size() == 3);
      for (size_t k = 0; k < 3; ++k) {
        CHECK(c.transitions[k].dst_clip == (c.transitions[k].src_clip + 1) % 3);
        CHECK(c.transitions[k].src_frame == 200);
        CHECK(c.transitions[k].dst_frame == 50);
      }
    }
    // Each run takes 0 → 1 (0), 1 → 2 (0.6) and 2 → 0 (0.6) once: C = 1.2 / 3 = 0.4 in both
    // runs (sd 0), same-label share 1/3, three distinct transitions of three, three clips.
    CHECK(m->summary.transitions == 6);
    CHECK(m->summary.cost == doctest::Approx(0.4));
    CHECK(m->summary.cost_sd == doctest::Approx(0.0));
    CHECK(m->summary.same_label_share == doctest::Approx(1.0 / 3.0));
    CHECK(m->summary.distinct_transition_share == doctest::Approx(1.0));
    CHECK(m->summary.distinct_clips == doctest::Approx(3.0));
    // One style everywhere: no drift. Still joints: no jump at any cut.
    REQUIRE(m->drift.size() == 2);
    CHECK(m->drift[0] == doctest::Approx(0.0));
    CHECK(m->drift[1] == doctest::Approx(0.0));
    CHECK(m->smoothness.transitions == 6);
    CHECK(m->smoothness.max == doctest::Approx(0.0));
    CHECK(m->divergence.empty());  // no example
  }

  // Label figures of the kept edges. MG: 0→1 (same), 1→2, 2→0, 0→2 → share 1/4, cost
  // 1.8 / 4 = 0.45; chance per source label (n_L − 1)/(n − 1): a 1/2, b 0 → (3 · 1/2) / 4.
  CHECK(mg.edges.cross_clip_edges == 4);
  CHECK(mg.edges.same_label_share() == doctest::Approx(0.25));
  CHECK(mg.edges.cost() == doctest::Approx(0.45));
  CHECK(mg.edges.chance == doctest::Approx(0.375));
  // Per label: three edges leave a-clips (one to a), one leaves the b-clip (to a).
  REQUIRE(mg.edges.per_label.size() == 2);
  CHECK(mg.edges.per_label[0].edges == 3);
  CHECK(mg.edges.per_label[0].same_label == 1);
  CHECK(mg.edges.per_label[0].chance == doctest::Approx(0.5));
  CHECK(mg.edges.per_label[1].edges == 1);
  CHECK(mg.edges.per_label[1].same_label == 0);
  CHECK(mg.edges.per_label[1].chance == doctest::Approx(0.0));
  // LMA MG: the cycle only → share 1/3, cost 1.2 / 3 = 0.4, chance (1/2 + 1/2 + 0) / 3.
  CHECK(lma.edges.same_label_share() == doctest::Approx(1.0 / 3.0));
  CHECK(lma.edges.cost() == doctest::Approx(0.4));
  CHECK(lma.edges.chance == doctest::Approx(1.0 / 3.0));

  // Stretch: MG's run 0 plays frame 200 of each clip once before its last segment (which ends
  // 80–100 frames after frame 51), all inside 1000 frames. Passing rows out of those frames:
  // MG 2 (clip 0) + 1 + 1 = 4, LMA MG 3.
  CHECK(mg.stretch_edges == 4);
  CHECK(lma.stretch_edges == 3);
  // The chance level of the transitions taken: labels a, a, b → 2 of 6 ordered pairs.
  CHECK(same_label_chance(lib.costs) == doctest::Approx(1.0 / 3.0));
}

TEST_CASE("run_evaluation on a three-clip cycle: repetition figures by hand") {
  const CycleLibrary lib;
  Result<Evaluation> made = run_evaluation(lib.input());
  REQUIRE_MESSAGE(made.ok(), (made.ok() ? "" : made.error().message));
  const Evaluation& ev = *made;
  for (int m = 0; m < ev.method_count; ++m) {
    // Each run plays its start clip s from the start frame f to 200, then 1 and 2 (mod 3) from 51
    // to 200 and s again from 51 for 80–100 frames. The segments after the first play 150, 150
    // and 80–100 frames (none short); the last one replays clip s's frames from f on (the first
    // segment played f … 200, less than a minute before): max(0, last − f + 1) frames, in one run.
    const MethodEvaluation& e = ev.methods[m];
    REQUIRE(e.repetition.size() == 2);
    CHECK(e.summary.short_segment_share == 0.0);
    for (size_t r = 0; r < 2; ++r) {
      const Composition& c = e.runs[r];
      REQUIRE(c.segments.size() == 4);
      const int64_t replayed = std::max(0, c.segments[3].last - ev.starts[r].frame + 1);
      CHECK(e.repetition[r].repeated_frames == replayed);
      CHECK(e.repetition[r].longest_repeat == replayed);
      CHECK(e.repetition[r].frames == c.frame_count());
    }
  }
}

TEST_CASE("run_evaluation's figures do not depend on the thread count") {
  const CycleLibrary lib;
  ThreadPool one(1), three(3);
  EvaluationInput a = lib.input(), b = lib.input();
  a.pool = &one;
  b.pool = &three;
  Result<Evaluation> ra = run_evaluation(a), rb = run_evaluation(b);
  REQUIRE(ra.ok());
  REQUIRE(rb.ok());
  for (int m = 0; m < 3; ++m) {
    CHECK(ra->methods[m].summary.cost == rb->methods[m].summary.cost);
    CHECK(ra->starts[0].frame == rb->starts[0].frame);
  }
}

TEST_CASE("evaluation protocols: the paper's walks within clips and forgets, the product's not") {
  PolicyOptions o;
  o.avoid_recent = 4;
  o.min_segment = 45;
  const PolicyOptions product = protocol_policy(EvaluationProtocol::product, o);
  CHECK_FALSE(product.same_clip);
  CHECK(product.avoid_recent == 4);
  const PolicyOptions paper = protocol_policy(EvaluationProtocol::paper, o);
  CHECK(paper.same_clip);
  CHECK(paper.avoid_recent == 0);
  CHECK(paper.min_segment == 45);  // the minimum segment length holds for the paper's walks too
  CHECK(parse_protocol("paper").value() == EvaluationProtocol::paper);
  CHECK(parse_protocol("product").value() == EvaluationProtocol::product);
  CHECK(std::string(protocol_name(EvaluationProtocol::paper)) == "paper");
  Result<EvaluationProtocol> bad = parse_protocol("kovar");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().message.find("product or paper") != std::string::npos);

  // On the cycle library with anti-cycle memory K = 3 the product's walk must still go round (the
  // only way on is a recent clip: counted as recent fallbacks); the paper's has no memory.
  const CycleLibrary lib;
  EvaluationInput in = lib.input();
  in.policy.avoid_recent = 3;
  Result<Evaluation> a = run_evaluation(in);
  in.protocol = EvaluationProtocol::paper;
  Result<Evaluation> b = run_evaluation(in);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  int64_t fallbacks_a = 0, fallbacks_b = 0;
  for (const PolicyStats& s : a->methods[1].stats) fallbacks_a += s.recent_fallbacks;
  for (const PolicyStats& s : b->methods[1].stats) fallbacks_b += s.recent_fallbacks;
  CHECK(fallbacks_a == 2);  // the third transition of each run goes back to the start clip
  CHECK(fallbacks_b == 0);
}

TEST_CASE("run_evaluation of a plan: dances of a number of frames from its start clip, scored") {
  // A plan starting in clip 1 (label a) with no schedule: the start's own style, label a. Each
  // run plays clip 1 from its start frame f (51 … 171, where a 30-frame segment may start) to
  // 200, clip 2 (b) from 51 to 200, then clip 0 (a) from 51 and, for f ≥ 131, clip 1 again: 400
  // frames in all (a last segment under 30 frames is dropped and clip 0 plays on instead), of
  // which only clip 2's 150 lack the label: 250 / 400 = 0.625.
  const CycleLibrary lib;
  ComposePlan plan;
  EvaluationInput in = lib.input();
  in.policy.plan = &plan;
  in.policy.start_clip = 1;
  in.frames = 400;
  Result<Evaluation> made = run_evaluation(in);
  REQUIRE_MESSAGE(made.ok(), (made.ok() ? "" : made.error().message));
  const Evaluation& ev = *made;
  for (const StartFrame& s : ev.starts) {
    CHECK(s.clip == 1);
    CHECK(s.frame >= 51);
    CHECK(s.frame <= 171);
  }
  for (int m = 0; m < ev.method_count; ++m) {
    const MethodEvaluation& e = ev.methods[m];
    REQUIRE(e.adherence.size() == 2);
    for (size_t r = 0; r < 2; ++r) {
      CHECK(e.runs[r].frame_count() == 400);
      CHECK(e.adherence[r].frames == 400);
      CHECK(e.adherence[r].scored == 400);
      CHECK(e.adherence[r].on_label == 250);
    }
  }
  // Without a plan nothing is scored.
  Result<Evaluation> free_walk = run_evaluation(lib.input());
  REQUIRE(free_walk.ok());
  CHECK(free_walk->methods[0].adherence.empty());
}
