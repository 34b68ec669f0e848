// kinesphere-cli graph: usage and input errors, the JSON keys and their invariants, and the
// same counts as core's build_motion_graph on the same cache for every method.

#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/base/atomic_file.h"
#include "core/graph/motion_graph.h"
#include "core/io/analysis_cache.h"
#include "tests/app/cli/synth_fixtures.h"
#include "tests/test_support.h"

using namespace ks;

namespace {

// One line on stderr that names `what`.
void check_one_line_naming(const test::CommandResult& r, const std::string& what) {
  INFO(r.err);
  CHECK(r.err.find(what) != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
}

GraphStats core_stats(const CachedAnalysis& a, GraphParams p, GraphMethod method) {
  std::vector<int32_t> frames;
  for (const LibraryClip& c : a.clips) frames.push_back(c.frames);
  p.method = method;
  Result<MotionGraph> g = build_motion_graph(a.candidates, frames, p);
  REQUIRE(g.ok());
  return g->stats;
}

void check_against_core(const std::string& ksa, const std::vector<std::string>& flags,
                        const GraphParams& params) {
  std::vector<std::string> args = {"graph", ksa, "--json"};
  args.insert(args.end(), flags.begin(), flags.end());
  const test::CommandResult r = test::run_cli(args);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"candidates", "mg_edges", "lmamg_edges", "mg_scc_frames",
                          "lmamg_scc_frames", "total_frames"}) {
    INFO(key);
    CHECK(j[key].is_number_integer());
  }
  CHECK(j["rebuild_ms"].is_number_float());
  CHECK(j["open_ms"].is_number());
  CHECK(j["rebuild_ms"].get<double>() >= 0);
  CHECK(j["open_ms"].get<double>() > 0);
  const nlohmann::json& parts = j["open_breakdown_ms"];
  CHECK(parts["cache"].get<double>() + parts["index"].get<double>() +
            parts["first_graph"].get<double>() <=
        j["open_ms"].get<double>());
  CHECK(j["lmamg_edges"] <= j["mg_edges"]);
  CHECK(j["lmamg_scc_frames"] <= j["mg_scc_frames"]);
  CHECK(j["mg_scc_frames"] <= j["valid_frames"]);
  CHECK(j["valid_frames"] <= j["total_frames"]);
  CHECK(j["mg_edges"] <= j["candidates"]);

  Result<CachedAnalysis> a = load_fresh_analysis(ksa);
  REQUIRE(a.ok());
  CHECK(j["candidates"] == a->candidates.size());
  const GraphStats mg = core_stats(*a, params, GraphMethod::mg);
  const GraphStats lma = core_stats(*a, params, GraphMethod::lmamg);
  const GraphStats lma27 = core_stats(*a, params, GraphMethod::lmamg27);
  CHECK(j["mg_edges"] == mg.transitions_kept);
  CHECK(j["lmamg_edges"] == lma.transitions_kept);
  CHECK(j["lmamg27_edges"] == lma27.transitions_kept);
  CHECK(j["mg_scc_frames"] == mg.frames_kept);
  CHECK(j["lmamg_scc_frames"] == lma.frames_kept);
  CHECK(j["lmamg27_scc_frames"] == lma27.frames_kept);
  CHECK(j["total_frames"] == mg.frames_total);
  CHECK(j["mg"]["edges_removed"] == mg.transitions_removed);
  CHECK(j["lmamg"]["frames_removed"] == lma.frames_removed);
  CHECK(j["lmamg"]["passing"] == lma.passing);
  CHECK(j["mg_coverage"].get<double>() == doctest::Approx(mg.coverage));
  CHECK(j["params"]["tmg"].get<double>() == params.t_mg);
  CHECK(j["params"]["tlma"].get<double>() == params.t_lma);
  CHECK(j["params"]["weights"][3].get<double>() == params.weights.w[3]);
  MESSAGE(ksa << ": mg " << mg.transitions_kept << " edges / " << mg.frames_kept
              << " frames, lmamg " << lma.transitions_kept << " / " << lma.frames_kept
              << ", rebuild " << j["rebuild_ms"] << " ms, open " << j["open_ms"] << " ms");
}

}  // namespace

TEST_CASE("graph: usage errors exit 2, missing, foreign, corrupt and stale caches exit 1") {
  CHECK(test::run_cli({"graph"}).exit_code == 2);
  CHECK(test::run_cli({"graph", "a.ksa", "b.ksa"}).exit_code == 2);
  CHECK(test::run_cli({"graph", "a.ksa", "--bogus"}).exit_code == 2);
  CHECK(test::run_cli({"graph", "a.ksa", "--tmg"}).exit_code == 2);
  CHECK(test::run_cli({"graph", "a.ksa", "--method", "mg"}).exit_code == 2);  // builds all three
  for (const char* t : {"x", "2", "-0.1", "nan", "inf"}) {
    CAPTURE(t);
    CHECK(test::run_cli({"graph", "a.ksa", "--tmg", t}).exit_code == 2);
    CHECK(test::run_cli({"graph", "a.ksa", "--tlma", t}).exit_code == 2);
  }
  for (const char* w : {"1,2,3", "1,2,3,4,5", "a,b,c,d", "-1,1,1,1", "1;1;1;1", "0,0,0,0", ""}) {
    CAPTURE(w);
    const test::CommandResult r = test::run_cli({"graph", "a.ksa", "--weights", w});
    CHECK(r.exit_code == 2);
    check_one_line_naming(r, "graph");
  }

  const std::string missing = test::temp_path("missing.ksa");
  test::CommandResult r = test::run_cli({"graph", missing, "--json"});
  CHECK(r.exit_code == 1);
  CHECK(r.out.empty());
  check_one_line_naming(r, missing);
  const std::string bvh = test::test_data("good/two_joints.bvh");
  r = test::run_cli({"graph", bvh});
  CHECK(r.exit_code == 1);
  check_one_line_naming(r, bvh);

  KS_REQUIRE_CMU();
  const std::string good = test::read_text(test::cmu_library());
  const std::string truncated = test::temp_path("graph_truncated.ksa");
  REQUIRE(write_file_atomically(truncated, good.substr(0, good.size() - 7)).ok());
  r = test::run_cli({"graph", truncated});
  CHECK(r.exit_code == 1);
  check_one_line_naming(r, truncated);
  std::filesystem::remove(truncated);

  // Stale: the cache of a copied clip that was edited after the analysis.
  const std::string clip = test::temp_path("graph_stale.bvh");
  std::filesystem::copy_file(test::cmu_bvh("01_01.bvh"), clip,
                             std::filesystem::copy_options::overwrite_existing);
  const std::string stale = test::analysed("graph_stale.ksa", {clip});
  REQUIRE(test::run_cli({"graph", stale}).exit_code == 0);
  std::ofstream(clip, std::ios::app) << "\n";
  r = test::run_cli({"graph", stale, "--json"});
  CHECK(r.exit_code == 1);
  check_one_line_naming(r, stale);
  CHECK(r.err.find("stale") != std::string::npos);
  std::filesystem::remove(clip);
  std::filesystem::remove(stale);
}

TEST_CASE("graph --json: keys, invariants, and core's counts on the same cache") {
  KS_REQUIRE_CMU();
  const std::string ksa = test::cmu_library();
  check_against_core(ksa, {}, GraphParams{});
  GraphParams p;
  p.t_mg = 0.8;
  p.t_lma = 0.5;
  p.weights.w[0] = 1;
  p.weights.w[1] = 2;
  p.weights.w[2] = 0;
  p.weights.w[3] = 1;
  check_against_core(ksa, {"--tmg", "0.8", "--tlma", "0.5", "--weights", "1,2,0,1"}, p);
  // Raising a threshold never adds edges (P = 1 only at the smallest distance, so a few
  // transitions may survive T_MG = 1).
  auto counts = [&](const std::vector<std::string>& flags) {
    std::vector<std::string> args = {"graph", ksa, "--json"};
    args.insert(args.end(), flags.begin(), flags.end());
    const test::CommandResult r = test::run_cli(args);
    REQUIRE(r.exit_code == 0);
    return nlohmann::json::parse(r.out);
  };
  const nlohmann::json base = counts({}), strict = counts({"--tmg", "1", "--tlma", "1"});
  CHECK(strict["mg_edges"] <= base["mg_edges"]);
  CHECK(strict["lmamg_edges"] <= base["lmamg_edges"]);
  CHECK(strict["lmamg_edges"] <= strict["mg_edges"]);
  CHECK(strict["lmamg_scc_frames"] <= base["lmamg_scc_frames"]);
}

TEST_CASE("graph: only a SPACE weight leaves the 27-feature ablation undefined (null)") {
  KS_REQUIRE_CMU();
  const std::string ksa = test::cmu_library();
  test::CommandResult r = test::run_cli({"graph", ksa, "--json", "--weights", "0,0,0,1"});
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["lmamg27_edges"].is_null());
  CHECK(j["lmamg_edges"].is_number_integer());
  r = test::run_cli({"graph", ksa, "--weights", "0,0,0,1"});
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("lmamg27  undefined") != std::string::npos);
}

TEST_CASE("graph without --json prints the counts for people") {
  KS_REQUIRE_CMU();
  const test::CommandResult r = test::run_cli({"graph", test::cmu_library()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("2 clips") != std::string::npos);
  CHECK(r.out.find("largest strongly connected component") != std::string::npos);
  for (const char* m : {"  mg ", "  lmamg ", "  lmamg27 "})
    CHECK(r.out.find(m) != std::string::npos);
  CHECK(r.out.find("rebuild") != std::string::npos);
}
