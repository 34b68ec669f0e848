// kinesphere-cli graph: builds the Motion Graph, the LMA Motion Graph and its 27-feature
// ablation from a .ksa at the given sliders, and reports the transition edges and frames kept by
// the pruning to the largest strongly connected component, how long the first graph took from
// the start of the command (open_ms: reading and checking the cache included; open_breakdown_ms
// splits it into the cache, indexing the candidates once and the first build) and how long a
// rebuild after a slider change takes (rebuild_ms: median of several, reusing one builder as
// the desktop app does).

#include "app/cli/graph_command.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/graph_options.h"
#include "core/jobs/thread_pool.h"

namespace ks::cli {

namespace {

constexpr const char* kGraphName = "graph";

// Slider changes timed for rebuild_ms: each nudges one slider, then the next puts it back.
constexpr int kRebuilds = 9;

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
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
        p.weights.w[0] += d;
        break;
    }
  }
  return p;
}

// Builds the graph of `method` at the sliders; the failure is the command's.
Outcome<GraphStats> build_stats(MotionGraphBuilder& builder, GraphParams params,
                                GraphMethod method) {
  params.method = method;
  MotionGraph graph;
  if (Status s = builder.build(params, graph); !s)
    return command_failure(kGraphName, s.error().message);
  return graph.stats;
}

// Times kRebuilds slider changes on the builder; fills the median and the slowest.
Outcome<GraphReport> time_rebuilds(MotionGraphBuilder& builder, const GraphParams& params,
                                   GraphReport r) {
  std::vector<double> times;
  MotionGraph scratch;
  for (int i = 1; i <= kRebuilds; ++i) {
    const Clock::time_point t0 = Clock::now();
    if (Status s = builder.build(nudged(params, i), scratch); !s) {
      return command_failure(kGraphName, s.error().message);
    }
    times.push_back(ms_since(t0));
  }
  std::sort(times.begin(), times.end());
  r.rebuild_ms = times[times.size() / 2];
  r.rebuild_ms_max = times.back();
  r.rebuilds = kRebuilds;
  return r;
}

void print_stats_line(const char* name, const GraphStats& s) {
  std::printf(
      "  %-8s %9lld edges (%lld passing, %lld removed, %lld unplayable), %9lld frames kept "
      "(%.1f %%), %lld removed\n",
      name, static_cast<long long>(s.transitions_kept), static_cast<long long>(s.passing),
      static_cast<long long>(s.transitions_removed), static_cast<long long>(s.unplayable),
      static_cast<long long>(s.frames_kept), 100.0 * s.coverage,
      static_cast<long long>(s.frames_removed));
}

}  // namespace

Outcome<GraphOptions> parse_graph_options(const Args& args) {
  GraphOptions o;
  o.started = Clock::now();
  Result<ParsedArgs> parsed = read_args(args, {"--json"}, graph_option_names(false));
  if (!parsed) return usage_failure(kGraphName, parsed.error().message);
  if (parsed->positional.size() != 1) return usage_line_failure(kGraphName);
  o.library = parsed->positional[0];
  o.json = parsed->has("--json");
  o.params.method = GraphMethod::lmamg;
  if (Status s = read_graph_options(*parsed, o.params); !s) {
    return usage_failure(kGraphName, s.error().message);
  }
  return o;
}

Outcome<GraphReport> run_graph(const GraphOptions& o) {
  GraphReport r;
  OpenLibraryOptions open;
  open.load_motions = false;
  Clock::time_point t0 = Clock::now();
  Outcome<AnalysedLibrary> opened = open_library_step(o.library, open);
  if (const Failure* f = std::get_if<Failure>(&opened)) return *f;
  const AnalysedLibrary& library = std::get<AnalysedLibrary>(opened);
  r.cache_ms = ms_since(t0);  // read, checksum, decode, freshness (hash the inputs)
  r.library = library.path;
  r.clips = library.frame_counts.size();

  t0 = Clock::now();
  MotionGraphBuilder builder(&shared_thread_pool());
  if (Status s = builder.set_library(library.analysis.candidates, library.frame_counts); !s) {
    return file_failure(library.path + ": " + s.error().message);
  }
  r.index_ms = ms_since(t0);
  t0 = Clock::now();
  Outcome<GraphStats> lmamg = build_stats(builder, o.params, GraphMethod::lmamg);
  if (const Failure* f = std::get_if<Failure>(&lmamg)) return *f;
  r.lmamg = std::get<GraphStats>(lmamg);
  r.first_build_ms = ms_since(t0);
  r.open_ms = ms_since(o.started);

  Outcome<GraphStats> mg = build_stats(builder, o.params, GraphMethod::mg);
  if (const Failure* f = std::get_if<Failure>(&mg)) return *f;
  r.mg = std::get<GraphStats>(mg);
  // The ablation drops SPACE; with only a SPACE weight it is undefined and reported as null.
  GraphParams p27 = o.params;
  p27.method = GraphMethod::lmamg27;
  if (validate_graph_params(p27).ok()) {
    Outcome<GraphStats> lmamg27 = build_stats(builder, o.params, GraphMethod::lmamg27);
    if (const Failure* f = std::get_if<Failure>(&lmamg27)) return *f;
    r.lmamg27 = std::get<GraphStats>(lmamg27);
  }
  return time_rebuilds(builder, o.params, std::move(r));
}

void print_graph(const GraphOptions& o, const GraphReport& r) {
  if (o.json) {
    std::printf("%s\n", graph_json(o, r).c_str());
    return;
  }
  const GraphStats& a = r.mg;
  const GraphParams& p = o.params;
  std::printf("%s: %zu clips, %lld frames (%lld with a window), %lld candidates\n",
              r.library.c_str(), r.clips, static_cast<long long>(a.frames_total),
              static_cast<long long>(a.frames_valid), static_cast<long long>(a.candidates));
  std::printf("T_MG %.3g (%s normalisation of P), T_LMA %.3g, weights %g,%g,%g,%g\n", p.t_mg,
              posture_normalisation_name(p.posture_norm), p.t_lma, p.weights.w[0], p.weights.w[1],
              p.weights.w[2], p.weights.w[3]);
  std::printf("edges are transitions kept in the largest strongly connected component\n");
  print_stats_line("mg", a);
  print_stats_line("lmamg", r.lmamg);
  if (r.lmamg27)
    print_stats_line("lmamg27", *r.lmamg27);
  else
    std::printf("  lmamg27  undefined: the BODY, EFFORT and SHAPE weights are all zero\n");
  std::printf(
      "first graph %.1f ms after start (cache read and checked %.1f ms, candidates "
      "indexed %.1f ms, graph built %.1f ms); rebuild %.2f ms (median of %d slider "
      "changes, max %.2f ms)\n",
      r.open_ms, r.cache_ms, r.index_ms, r.first_build_ms, r.rebuild_ms, r.rebuilds,
      r.rebuild_ms_max);
}

int graph_command(const Args& args) {
  return run_steps(args, parse_graph_options, run_graph, print_graph);
}

}  // namespace ks::cli
