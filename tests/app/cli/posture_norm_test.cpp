// kinesphere-cli graph --posture-norm robust (issue 14, point 8): the Motion Graph it reports is
// the one the paper's normalisation builds at the equivalent threshold 1 − (1 − t)(1 − P_ref),
// P_ref found here by sorting the candidates' P by hand; unknown names are refused.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/graph/motion_graph.h"
#include "core/io/analysis_cache.h"
#include "tests/app/cli/synth_fixtures.h"
#include "tests/test_support.h"

namespace {

// The Motion Graph's kept transitions of the cache at the paper threshold `t_mg`.
int64_t paper_mg_edges(const ks::CachedAnalysis& a, double t_mg) {
  std::vector<int32_t> frames;
  for (const ks::LibraryClip& c : a.clips) frames.push_back(c.frames);
  ks::GraphParams p;
  p.method = ks::GraphMethod::mg;
  p.t_mg = t_mg;
  ks::Result<ks::MotionGraph> g = ks::build_motion_graph(a.candidates, frames, p);
  REQUIRE(g.ok());
  return g->stats.transitions_kept;
}

}  // namespace

TEST_CASE("graph --posture-norm robust builds the paper's graph at the equivalent threshold") {
  KS_REQUIRE_CMU();
  const std::string ksa = ks::test::cmu_library();
  ks::Result<ks::CachedAnalysis> a = ks::load_fresh_analysis(ksa);
  REQUIRE(a.ok());
  // P_ref: the 5th percentile of the candidates' P, interpolated between order statistics.
  std::vector<double> p(a->candidates.posture.begin(), a->candidates.posture.end());
  REQUIRE(p.size() > 20);
  std::sort(p.begin(), p.end());
  const double pos = 0.05 * static_cast<double>(p.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const double p_ref = p[lo] + (pos - static_cast<double>(lo)) * (p[lo + 1] - p[lo]);
  for (const char* t : {"0.5", "0.9"}) {
    CAPTURE(t);
    const ks::test::CommandResult r =
        ks::test::run_cli({"graph", ksa, "--json", "--tmg", t, "--posture-norm", "robust"});
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const nlohmann::json j = nlohmann::json::parse(r.out);
    CHECK(j["params"]["posture_norm"] == "robust");
    const double equivalent = 1.0 - (1.0 - std::stod(t)) * (1.0 - p_ref);
    CHECK(j["mg_edges"] == paper_mg_edges(*a, equivalent));
  }
  const ks::test::CommandResult paper = ks::test::run_cli({"graph", ksa, "--json"});
  REQUIRE(paper.exit_code == 0);
  CHECK(nlohmann::json::parse(paper.out)["params"]["posture_norm"] == "paper");
}

TEST_CASE("graph --posture-norm with an unknown name is a usage error naming the choices") {
  const ks::test::CommandResult r = ks::test::run_cli({"graph", "a.ksa", "--posture-norm", "max"});
  CHECK(r.exit_code == 2);
  CHECK(
      ks::test::contains(r.err, "unknown posture normalisation 'max' (expected paper or robust)"));
}
