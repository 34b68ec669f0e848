// kinesphere-cli graph: builds the Motion Graph, the LMA Motion Graph and its 27-feature
// ablation from a .ksa at the given sliders, and reports the transition edges and frames kept by
// the pruning to the largest strongly connected component, how long the first graph took from
// the start of the command (open_ms: reading and checking the cache included; open_breakdown_ms
// splits it into the cache, indexing the candidates once and the first build) and how long a
// rebuild after a slider change takes (rebuild_ms: median of several, reusing one builder as
// the desktop app does).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/graph_options.h"
#include "core/graph/motion_graph.h"
#include "core/jobs/thread_pool.h"

namespace ks::cli {

namespace {

constexpr const char* kUsage =
    "kinesphere-cli graph: usage: graph LIB.ksa [--tmg X] [--tlma X] [--weights b,e,s,p] "
    "[--json]\n"
    "  edges are the transitions kept after pruning to the largest strongly connected "
    "component\n";

// Slider changes timed for rebuild_ms: each nudges one slider, then the next puts it back.
constexpr int kRebuilds = 9;

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

nlohmann::ordered_json stats_json(const GraphStats& s) {
  return {{"passing", s.passing},
          {"unplayable", s.unplayable},
          {"edges", s.transitions_kept},
          {"edges_removed", s.transitions_removed},
          {"continuity_edges", s.continuity_kept},
          {"scc_frames", s.frames_kept},
          {"frames_removed", s.frames_removed},
          {"segments", s.segments},
          {"cyclic_components", s.cyclic_components},
          {"coverage", s.coverage}};
}

// The parameters of the i-th timed rebuild: one slider moved by 0.01 (odd i) or back (even i),
// cycling through T_MG, T_LMA and the BODY weight, so every kind of slider change is timed.
GraphParams nudged(const GraphParams& base, int i) {
  GraphParams p = base;
  if (i % 2 == 1) {
    const double d = 0.01;
    switch ((i / 2) % 3) {
      case 0:
        p.t_mg = p.t_mg + d <= 1.0 ? p.t_mg + d : p.t_mg - d;
        break;
      case 1:
        p.t_lma = p.t_lma + d <= 1.0 ? p.t_lma + d : p.t_lma - d;
        break;
      default:
        p.weights[StyleComponent::body] += d;
        break;
    }
  }
  return p;
}

}  // namespace

int graph_command(const Args& args) {
  const Clock::time_point start = Clock::now();
  auto parsed = parse_args("graph", args, {"--json"}, graph_option_names(false));
  if (!parsed) return 2;
  if (parsed->positional.size() != 1) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  GraphParams params;
  params.method = GraphMethod::lmamg;
  if (!read_graph_options("graph", *parsed, params)) return 2;

  OpenLibraryOptions open;
  open.load_motions = false;
  Clock::time_point t0 = Clock::now();
  auto library = open_library_reporting(parsed->positional[0], open);
  if (!library) return 1;
  const double cache_ms = ms_since(t0);  // read, checksum, decode, freshness (hash the inputs)

  t0 = Clock::now();
  MotionGraphBuilder builder(&shared_thread_pool());
  if (Status s = builder.set_library(library->analysis.candidates, library->frame_counts); !s) {
    std::fprintf(stderr, "%s: %s\n", library->path.c_str(), s.error().message.c_str());
    return 1;
  }
  const double index_ms = ms_since(t0);
  t0 = Clock::now();
  MotionGraph lmamg, mg, lmamg27;
  if (Status s = builder.build(params, lmamg); !s) {
    std::fprintf(stderr, "kinesphere-cli graph: %s\n", s.error().message.c_str());
    return 1;
  }
  const double first_build_ms = ms_since(t0);
  const double open_ms = ms_since(start);

  GraphParams p = params;
  p.method = GraphMethod::mg;
  if (Status s = builder.build(p, mg); !s) {
    std::fprintf(stderr, "kinesphere-cli graph: %s\n", s.error().message.c_str());
    return 1;
  }
  // The ablation drops SPACE; with only a SPACE weight it is undefined and reported as null.
  p.method = GraphMethod::lmamg27;
  const bool has27 = validate_graph_params(p).ok();
  if (has27) {
    if (Status s = builder.build(p, lmamg27); !s) {
      std::fprintf(stderr, "kinesphere-cli graph: %s\n", s.error().message.c_str());
      return 1;
    }
  }

  std::vector<double> times;
  MotionGraph scratch;
  for (int i = 1; i <= kRebuilds; ++i) {
    const Clock::time_point t0 = Clock::now();
    if (Status s = builder.build(nudged(params, i), scratch); !s) {
      std::fprintf(stderr, "kinesphere-cli graph: %s\n", s.error().message.c_str());
      return 1;
    }
    times.push_back(ms_since(t0));
  }
  std::sort(times.begin(), times.end());
  const double rebuild_ms = times[times.size() / 2];

  const GraphStats& a = mg.stats;
  const GraphStats& b = lmamg.stats;
  if (parsed->has("--json")) {
    nlohmann::ordered_json j = {
        {"candidates", a.candidates},
        {"mg_edges", a.transitions_kept},
        {"lmamg_edges", b.transitions_kept},
        {"lmamg27_edges", nullptr},
        {"mg_scc_frames", a.frames_kept},
        {"lmamg_scc_frames", b.frames_kept},
        {"lmamg27_scc_frames", nullptr},
        {"total_frames", a.frames_total},
        {"valid_frames", a.frames_valid},
        {"mg_coverage", a.coverage},
        {"lmamg_coverage", b.coverage},
        {"rebuild_ms", rebuild_ms},
        {"rebuild_ms_max", times.back()},
        {"rebuilds", kRebuilds},
        {"open_ms", open_ms},
        {"open_breakdown_ms",
         {{"cache", cache_ms}, {"index", index_ms}, {"first_graph", first_build_ms}}},
        {"clips", library->frame_counts.size()},
        {"mg", stats_json(a)},
        {"lmamg", stats_json(b)},
        {"lmamg27", nullptr}};
    j["params"] = graph_params_json(params);
    j["params"].erase("method");  // every method is built
    if (has27) {
      j["lmamg27_edges"] = lmamg27.stats.transitions_kept;
      j["lmamg27_scc_frames"] = lmamg27.stats.frames_kept;
      j["lmamg27"] = stats_json(lmamg27.stats);
    }
    std::printf("%s\n", j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
    return 0;
  }

  std::printf("%s: %zu clips, %lld frames (%lld with a window), %lld candidates\n",
              library->path.c_str(), library->frame_counts.size(),
              static_cast<long long>(a.frames_total), static_cast<long long>(a.frames_valid),
              static_cast<long long>(a.candidates));
  std::printf("T_MG %.3g, T_LMA %.3g, weights %g,%g,%g,%g\n", params.t_mg, params.t_lma,
              params.weights.w[0], params.weights.w[1], params.weights.w[2], params.weights.w[3]);
  std::printf("edges are transitions kept in the largest strongly connected component\n");
  auto line = [](const char* name, const GraphStats& s) {
    std::printf(
        "  %-8s %9lld edges (%lld passing, %lld removed, %lld unplayable), %9lld frames kept "
        "(%.1f %%), %lld removed\n",
        name, static_cast<long long>(s.transitions_kept), static_cast<long long>(s.passing),
        static_cast<long long>(s.transitions_removed), static_cast<long long>(s.unplayable),
        static_cast<long long>(s.frames_kept), 100.0 * s.coverage,
        static_cast<long long>(s.frames_removed));
  };
  line("mg", a);
  line("lmamg", b);
  if (has27)
    line("lmamg27", lmamg27.stats);
  else
    std::printf("  lmamg27  undefined: the BODY, EFFORT and SHAPE weights are all zero\n");
  std::printf(
      "first graph %.1f ms after start (cache read and checked %.1f ms, candidates "
      "indexed %.1f ms, graph built %.1f ms); rebuild %.2f ms (median of %d slider "
      "changes, max %.2f ms)\n",
      open_ms, cache_ms, index_ms, first_build_ms, rebuild_ms, kRebuilds, times.back());
  return 0;
}

}  // namespace ks::cli
