// kinesphere-cli analyze: the whole analysis of a library into a .ksa cache file.

#include "app/cli/analyze_command.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "app/cli/args.h"
#include "app/cli/load_options.h"
#include "app/cli/process_age.h"
#include "app/cli/terminal_progress.h"
#include "core/base/atomic_file.h"
#include "core/io/analysis_cache.h"
#include "core/jobs/thread_pool.h"

namespace ks::cli {

namespace {

constexpr const char* kAnalyzeName = "analyze";

double peak_rss_mb() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // kilobytes on Linux
}

// The posture floor of the candidates, between 0 and 1, when given.
Status read_min_posture(const ParsedArgs& parsed, double& out) {
  const auto text = parsed.get("--min-posture");
  if (!text) return Ok{};
  Result<double> v = read_number("--min-posture", *text);
  if (!v) return v.error();
  if (*v < 0 || *v > 1) return Error{"--min-posture must be between 0 and 1"};
  out = *v;
  return Ok{};
}

// How many of the clips are mirrored copies.
size_t mirrored_count(const LibraryAnalysis& a) {
  return static_cast<size_t>(
      std::count_if(a.clips.begin(), a.clips.end(), [](const LibraryClip& c) { return c.mirror; }));
}

// The report as one line of JSON.
std::string analyze_json(const AnalyzeOptions& o, const AnalyzeReport& r) {
  const LibraryAnalysis& a = r.analysis;
  const PostureStats& ps = a.posture_stats;
  nlohmann::ordered_json j = {
      {"clips", a.clips.size()},
      {"frames", a.frame_count()},
      {"candidates", a.candidates.size()},
      {"candidates_per_frame", o.analysis.candidates_per_frame},
      {"seconds",
       {{"load", a.seconds.load},
        {"posture", a.seconds.posture},
        {"lma", a.seconds.lma},
        {"total", a.seconds.total},
        {"key", r.key_seconds},
        {"save", r.save_seconds},
        {"process", r.process_seconds},
        {"unaccounted", r.process_seconds - r.key_seconds - a.seconds.total - r.save_seconds}}},
      {"peak_rss_mb", r.peak_rss_mb},
      {"threads", r.threads},
      {"window_pairs", a.window_pairs},
      {"distance_min", a.distance_min},
      {"distance_max", a.distance_max},
      {"kernels", {{"posture", isa_name(ps.isa)}}},
      {"gemm_gflops_per_thread",
       ps.gemm_thread_seconds > 0 ? ps.gemm_flops / ps.gemm_thread_seconds * 1e-9 : 0.0},
      {"skipped_or_warnings", a.warnings.size()},
      {"output", o.output}};
  if (o.analysis.mirror) j["mirrored"] = mirrored_count(a);
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace

Outcome<AnalyzeOptions> parse_analyze_options(const Args& args) {
  std::set<std::string> valued = {"-o", "--threads", "--min-posture", "--candidates-per-frame"};
  valued.insert(load_option_names().begin(), load_option_names().end());
  Result<ParsedArgs> parsed = read_args(args, {"--json", "--no-style", "--mirror"}, valued);
  if (!parsed) return usage_failure(kAnalyzeName, parsed.error().message);
  const auto output = parsed->get("-o");
  if (parsed->positional.empty() || !output) return usage_line_failure(kAnalyzeName);
  AnalyzeOptions o;
  o.inputs = parsed->positional;
  o.output = *output;
  o.analysis.style = !parsed->has("--no-style");
  o.analysis.mirror = parsed->has("--mirror");
  o.json = parsed->has("--json");
  int64_t threads = 0;
  int64_t per_frame = o.analysis.candidates_per_frame;
  for (Status s : {read_whole_number(*parsed, "--threads", 1, 1024, threads),
                   read_whole_number(*parsed, "--candidates-per-frame", 0, 4096, per_frame),
                   read_min_posture(*parsed, o.analysis.min_posture)}) {
    if (!s) return usage_failure(kAnalyzeName, s.error().message);
  }
  o.threads = static_cast<int>(threads);
  o.analysis.candidates_per_frame = static_cast<int>(per_frame);
  Outcome<LoadOptions> load = read_load_options(kAnalyzeName, *parsed);
  if (const Failure* f = std::get_if<Failure>(&load)) return *f;
  o.analysis.load = std::move(std::get<LoadOptions>(load));
  return o;
}

Outcome<AnalyzeReport> run_analyze(const AnalyzeOptions& o) {
  // A folder the cache cannot go in is said before the analysis, not after it.
  if (Status s = check_can_save(o.output); !s) return file_failure(s.error().message);
  if (o.threads > 0) configure_shared_thread_pool(o.threads);
  LibraryAnalysisOptions options = o.analysis;
  // The key is taken before analysing: a file edited during the run leaves a stale cache.
  const auto key_start = std::chrono::steady_clock::now();
  const AnalysisRecipe recipe = make_recipe(o.inputs, options);
  const uint64_t key = analysis_key(recipe);
  const double key_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - key_start).count();
  AnalysisProgress progress;
  options.progress = &progress;
  Result<LibraryAnalysis> analysis = [&] {
    TerminalProgress bar(progress, !o.json);
    return analyze_library(o.inputs, options);
  }();
  if (!analysis) return command_failure(kAnalyzeName, analysis.error().message);
  for (const std::string& w : analysis->warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  const auto save_start = std::chrono::steady_clock::now();
  if (Status saved = save_analysis(o.output, *analysis, recipe, key); !saved) {
    return file_failure(saved.error().message);
  }
  AnalyzeReport r;
  r.key_seconds = key_seconds;
  r.save_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - save_start).count();
  r.process_seconds = process_age_seconds();
  r.analysis = std::move(*analysis);
  r.threads = shared_thread_pool().thread_count();
  r.peak_rss_mb = peak_rss_mb();
  return r;
}

void print_analyze(const AnalyzeOptions& o, const AnalyzeReport& r) {
  if (o.json) {
    std::printf("%s\n", analyze_json(o, r).c_str());
    return;
  }
  const LibraryAnalysis& a = r.analysis;
  const std::string mirrored =
      o.analysis.mirror ? " (" + std::to_string(mirrored_count(a)) + " mirrored)" : "";
  std::printf("%zu clips%s, %lld frames, %zu candidates -> %s\n", a.clips.size(), mirrored.c_str(),
              static_cast<long long>(a.frame_count()), a.candidates.size(), o.output.c_str());
  std::printf("load %.2f s, posture %.2f s, lma %.2f s, total %.2f s, peak memory %.0f MB\n",
              a.seconds.load, a.seconds.posture, a.seconds.lma, a.seconds.total, r.peak_rss_mb);
}

int analyze_command(const Args& args) {
  Outcome<AnalyzeOptions> options = parse_analyze_options(args);
  if (const Failure* f = std::get_if<Failure>(&options)) return report_failure(*f);
  Outcome<AnalyzeReport> report = run_analyze(std::get<AnalyzeOptions>(options));
  if (const Failure* f = std::get_if<Failure>(&report)) return report_failure(*f);
  print_analyze(std::get<AnalyzeOptions>(options), std::get<AnalyzeReport>(report));
  // The analysis is hundreds of megabytes in many blocks: the operating system takes the whole
  // address space back at once, where freeing it block by block and joining the pool's threads
  // kept the user waiting after the report. Nothing is left to do but flush.
  std::fflush(stdout);
  std::fflush(stderr);
  std::_Exit(0);
}

}  // namespace ks::cli
