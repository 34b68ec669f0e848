// kinesphere-cli eval, end to end: usage and input errors on any machine, the evaluation on the
// CMU files with a labels CSV written here, and (when the data is present) the paper's effect on
// Bandai-Namco dataset-1: LMA MG's edges join clips of the same style more often than MG's.

#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/test_support.h"

using namespace ks;

namespace {

using ks::test::contains;

void write(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// The CMU library, analysed once per test process.
const std::string& cmu_library() {
  static const std::string ksa = [] {
    const std::string path = test::temp_path("eval_cmu.ksa");
    test::CommandResult r = test::run_cli({"analyze", KS_CMU_BVH, "-o", path});
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    return path;
  }();
  return ksa;
}

}  // namespace

TEST_CASE("eval: usage errors exit 2") {
  CHECK(test::run_cli({"eval"}).exit_code == 2);
  CHECK(test::run_cli({"eval", "lib.ksa"}).exit_code == 2);  // no --labels
  CHECK(test::run_cli({"eval", "lib.ksa", "--labels"}).exit_code == 2);
  for (const std::vector<std::string>& extra : std::vector<std::vector<std::string>>{
           {"--runs", "0"},
           {"--runs", "1.5"},
           {"--transitions", "x"},
           {"--seed", "-1"},
           {"--policy", "best"},
           {"--tmg", "2"},
           {"--weights", "1,2"},
           {"--blend", "0"},
           {"--min-segment", "0"},
           {"--protocol", "kovar"},
           {"--bogus"},
       }) {
    std::vector<std::string> args = {"eval", "lib.ksa", "--labels", "regex:(x)"};
    args.insert(args.end(), extra.begin(), extra.end());
    CHECK_MESSAGE(test::run_cli(args).exit_code == 2, extra[0]);
  }
  test::CommandResult r = test::run_cli({"eval", "lib.ksa", "--labels", "regex:([a"});
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, "bad regular expression"));
  r = test::run_cli({"eval", "lib.ksa", "--labels", "regex:abc"});
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, "no capture group"));
}

TEST_CASE("input errors exit 1 and name the file (and line)") {
  test::CommandResult r = test::run_cli({"eval", "/no/such.ksa", "--labels", "regex:(x)"});
  CHECK(r.exit_code == 1);
  CHECK(contains(r.err, "/no/such.ksa"));
  r = test::run_cli({"eval", "/no/such.ksa", "--labels", "/no/labels.csv"});
  CHECK(r.exit_code == 1);
  CHECK(contains(r.err, "/no/labels.csv"));
  const std::string labels = test::temp_path("bad_labels.csv");
  write(labels, "file,label\n01_01.bvh,walk,extra\n");
  r = test::run_cli({"eval", "/no/such.ksa", "--labels", labels});
  CHECK(r.exit_code == 1);
  CHECK(contains(r.err, labels + ":2: expected 2 columns"));
  const std::string table = test::temp_path("bad_distances.csv");
  write(table, ",walk,box\nwalk,0,1\nbox,0.5,0\n");
  r = test::run_cli({"eval", "/no/such.ksa", "--labels", "regex:(x)", "--distances", table});
  CHECK(r.exit_code == 1);
  CHECK(contains(r.err, table + ":2: not symmetric"));
  std::filesystem::remove(labels);
  std::filesystem::remove(table);
}

namespace {

// The JSON figures of a two-run, 30-transition evaluation with the labels and table of the CMU
// test below.
void check_cmu_json(const nlohmann::json& j) {
  for (const char* m : {"mg", "lmamg", "lmamg27"}) {
    INFO(m);
    const nlohmann::json& b = j[m];
    for (const char* k : {"cost", "cost_sd", "same_label_share", "edge_same_label_share"}) {
      REQUIRE(b[k].is_number_float());
      CHECK(b[k].get<double>() >= 0.0);
    }
    CHECK(b["cost"].get<double>() <= 0.6);  // the largest walk–box distance
    CHECK(b["same_label_share"].get<double>() <= 1.0);
    CHECK(b["edges"].is_number_integer());
    CHECK(b["transitions"] == 60);
    CHECK(b["run_costs"].size() == 2);
    CHECK(b["smoothness"]["transitions"] == 60);
    // Segments of at least one second: none is short. Repeats are shares of the dance.
    CHECK(b["short_segment_share"] == 0.0);
    CHECK(b["run_short_segment_shares"] == nlohmann::json::array({0.0, 0.0}));
    CHECK(b["repeat_share"].get<double>() >= 0.0);
    CHECK(b["repeat_share"].get<double>() < 1.0);
    CHECK(b["longest_repeat_s"].get<double>() >= 0.0);
    CHECK(b["run_repeat_shares"].size() == 2);
    CHECK(b["run_longest_repeat_s"].size() == 2);
  }
  CHECK(j["protocol"] == "product");
  CHECK(j["min_segment"] == 30);
  CHECK(j["mg"]["edges"].get<int64_t>() >= j["lmamg"]["edges"].get<int64_t>());
  const double reduction = j["edge_reduction"];
  CHECK(reduction >= 0.0);
  CHECK(reduction <= 1.0);
  // Two walk clips and one box clip: same-label ordered pairs 2·1 of 3·2 → 1/3.
  CHECK(j["chance_same_label_share"].get<double>() == doctest::Approx(1.0 / 3.0));
  // The style rank scores the two walk clips (the box clip has no other clip of its label).
  CHECK(j["style_rank"]["clips"] == 2);
  CHECK(j["labels"]["count"] == 2);
  CHECK(j["labels"]["unmatched_entries"] == nlohmann::json::array({"none.bvh"}));
  CHECK(j["labels"]["unused_distance_labels"] == nlohmann::json::array({"jump"}));
  CHECK(j["starts"].size() == 2);
  CHECK(j["smoothness_clip_p95"].get<double>() > 0.0);
}

// By example: 01_01 (688 frames at 30 fps, so 688 / 90 = 7 transitions), labelled walk by the
// CSV; guided policies need the style guide, --policy example needs --example.
void check_cmu_by_example(const std::string& ksa, const std::string& labels,
                          const std::string& table) {
  test::CommandResult ex = test::run_cli(
      {"eval", ksa, "--labels", labels, "--distances", table, "--runs", "1", "--transitions", "10",
       "--policy", "global", "--example", test::cmu_bvh("01_01.bvh"), "--json"});
  REQUIRE_MESSAGE(ex.exit_code == 0, ex.err);
  const nlohmann::json d = nlohmann::json::parse(ex.out)["divergence"];
  CHECK(d["transitions"] == 7);
  CHECK(d["schedule"] == nlohmann::json::parse(R"([{"label":"walk","from_frame":0}])"));
  for (const char* m : {"mg", "lmamg", "lmamg27"}) {
    CHECK(d[m]["divergence"].get<double>() >= 0.0);
    CHECK(d[m]["divergence"].get<double>() <= 0.6);
  }
  CHECK(test::run_cli({"eval", ksa, "--labels", labels, "--policy", "example"}).exit_code == 2);
  CHECK(test::run_cli({"eval", ksa, "--labels", labels, "--example-labels", "walk"}).exit_code ==
        2);
  test::CommandResult unknown =
      test::run_cli({"eval", ksa, "--labels", labels, "--example", test::cmu_bvh("01_01.bvh"),
                     "--example-labels", "walk@0,run@100"});
  CHECK(unknown.exit_code == 2);
  CHECK(contains(unknown.err, "'run' is not a label of the library"));
}

// The paper's protocol: named in the report, within-clip transitions taken (same clip counted as
// same label), no anti-cycle memory and still no short segment; the text says which ran.
void check_cmu_paper_protocol(const std::string& ksa, const std::string& labels) {
  test::CommandResult r =
      test::run_cli({"eval", ksa, "--labels", labels, "--runs", "1", "--transitions", "20",
                     "--protocol", "paper", "--min-segment", "2", "--json"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["protocol"] == "paper");
  CHECK(j["min_segment"] == 60);
  for (const char* m : {"mg", "lmamg", "lmamg27"}) {
    CHECK(j[m]["short_segment_share"] == 0.0);
    CHECK(j[m]["policy"]["recent_skips"] == 0);  // no memory, nothing skipped
  }
  test::CommandResult text = test::run_cli({"eval", ksa, "--labels", labels, "--runs", "1",
                                            "--transitions", "5", "--protocol", "paper"});
  REQUIRE_MESSAGE(text.exit_code == 0, text.err);
  CHECK(contains(text.out, "protocol paper"));
  CHECK(contains(text.out, "short_seg"));
}

// A label missing from the distance table (rewritten here) is an error naming the table; a rule
// that labels no clip is an error too.
void check_cmu_label_errors(const std::string& ksa, const std::string& labels,
                            const std::string& table) {
  write(table, "label,walk\nwalk,0\n");
  test::CommandResult missing = test::run_cli(
      {"eval", ksa, "--labels", labels, "--distances", table, "--runs", "1", "--transitions", "5"});
  CHECK(missing.exit_code == 1);
  CHECK(contains(missing.err, table + ": no row for label 'box'"));
  test::CommandResult none = test::run_cli({"eval", ksa, "--labels", "regex:^zz(q)"});
  CHECK(none.exit_code == 1);
  CHECK(contains(none.err, "gives no clip"));
}

}  // namespace

TEST_CASE("eval on the CMU files: JSON keys, determinism over thread counts, label reports") {
  KS_REQUIRE_CMU();
  const std::string ksa = cmu_library();
  const std::string labels = test::temp_path("cmu_labels.csv");
  write(labels, "file,label\n01_01.bvh,walk\n01_03.bvh,walk\nBoxing_Toes.bvh,box\nnone.bvh,x\n");
  const std::string table = test::temp_path("cmu_distances.csv");
  write(table, "label,walk,box,jump\nwalk,0,0.6,0.2\nbox,0.6,0,0.9\njump,0.2,0.9,0\n");
  const std::vector<std::string> args = {"eval",          ksa,   "--labels", labels,
                                         "--distances",   table, "--runs",   "2",
                                         "--transitions", "30",  "--json"};
  std::vector<std::string> one = args, two = args;
  one.insert(one.end(), {"--threads", "1"});
  two.insert(two.end(), {"--threads", "2"});
  test::CommandResult r1 = test::run_cli(one);
  REQUIRE_MESSAGE(r1.exit_code == 0, r1.err);
  test::CommandResult r2 = test::run_cli(two);
  REQUIRE_MESSAGE(r2.exit_code == 0, r2.err);
  CHECK(r1.out == r2.out);  // runs are independent items: no dependence on the thread count
  check_cmu_json(nlohmann::json::parse(r1.out));

  // The human-readable table.
  test::CommandResult text = test::run_cli({"eval", ksa, "--labels", labels, "--runs", "1",
                                            "--transitions", "10", "--policy", "random"});
  REQUIRE_MESSAGE(text.exit_code == 0, text.err);
  CHECK(contains(text.out, "lmamg27"));
  CHECK(contains(text.out, "edge reduction"));
  CHECK(contains(text.out, "label rows matching no clip: 1"));

  check_cmu_by_example(ksa, labels, table);
  check_cmu_paper_protocol(ksa, labels);

  // SPACE-only weights leave LMA MG* (which drops SPACE) without a weight: it is left out.
  test::CommandResult space =
      test::run_cli({"eval", ksa, "--labels", labels, "--runs", "1", "--transitions", "5",
                     "--weights", "0,0,0,1", "--json"});
  REQUIRE_MESSAGE(space.exit_code == 0, space.err);
  CHECK(nlohmann::json::parse(space.out)["lmamg27"].is_null());

  check_cmu_label_errors(ksa, labels, table);
  std::filesystem::remove(labels);
  std::filesystem::remove(table);
  std::filesystem::remove(ksa);
}

TEST_CASE("Bandai dataset-1: LMA MG's edges share a style more often than MG's") {
  const std::string data = test::shared_mocap("bandai1/data");
  KS_REQUIRE_DATA(data);
  // Five contents in all 15 styles (74 analysable clips, about 11,000 frames, a third of the
  // dataset) keep the analysis near a second; docs/EVALUATION.md has the whole-dataset figures.
  std::vector<std::string> args = {"analyze"};
  for (const auto& e : std::filesystem::directory_iterator(data)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".bvh") continue;
    for (const char* content : {"bow", "guide", "byebye", "bye", "run"}) {
      if (name.rfind(std::string("dataset-1_") + content + "_", 0) == 0) {
        args.push_back(e.path().string());
      }
    }
  }
  std::sort(args.begin() + 1, args.end());
  REQUIRE(args.size() == 1 + 75);
  const std::string ksa = test::temp_path("eval_bandai.ksa");
  args.insert(args.end(), {"-o", ksa});
  test::CommandResult a = test::run_cli(args);
  REQUIRE_MESSAGE(a.exit_code == 0, a.err);
  test::CommandResult r = test::run_cli({"eval", ksa, "--labels", "regex:dataset-1_[^_]+_([^_]+)_",
                                         "--runs", "1", "--transitions", "50", "--json"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["labels"]["count"] == 15);
  const double mg = j["mg"]["edge_same_label_share"];
  const double lma = j["lmamg"]["edge_same_label_share"];
  const double chance = j["chance_same_label_share"];
  MESSAGE("edge same-label share: MG " << mg << ", LMA MG " << lma << ", chance " << chance);
  CHECK(lma > mg);
  CHECK(j["edge_reduction"].get<double>() > 0.5);
  std::filesystem::remove(ksa);
}
