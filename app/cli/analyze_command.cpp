// kinesphere-cli analyze: the whole analysis of a library into a .ksa cache file.

#include <sys/resource.h>

#include <cstdio>

#include <nlohmann/json.hpp>

#include "app/cli/args.h"
#include "app/cli/command_steps.h"
#include "app/cli/load_options.h"
#include "app/cli/terminal_progress.h"
#include "core/io/analysis_cache.h"

namespace ks::cli {

namespace {

double peak_rss_mb() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // kilobytes on Linux
}

}  // namespace

int analyze_command(const Args& args) {
  std::set<std::string> valued = {"-o", "--threads", "--min-posture"};
  valued.insert(load_option_names().begin(), load_option_names().end());
  auto parsed = parse_args("analyze", args, {"--json", "--no-style"}, valued);
  if (!parsed) return 2;
  const auto out_path = parsed->get("-o");
  if (parsed->positional.empty() || !out_path) {
    return report_failure(usage_line_failure("analyze"));
  }
  LibraryAnalysisOptions options;
  options.style = !parsed->has("--no-style");
  if (auto t = parsed->get("--threads")) {
    double n = 0;
    if (!parse_number("analyze", "--threads", *t, n)) return 2;
    if (n < 1 || n > 1024 || n != static_cast<int>(n)) {
      std::fprintf(stderr,
                   "kinesphere-cli analyze: --threads must be a whole number from 1 to 1024\n");
      return 2;
    }
    configure_shared_thread_pool(static_cast<int>(n));
  }
  if (auto m = parsed->get("--min-posture")) {
    if (!parse_number("analyze", "--min-posture", *m, options.min_posture)) return 2;
    if (options.min_posture < 0 || options.min_posture > 1) {
      std::fprintf(stderr, "kinesphere-cli analyze: --min-posture must be between 0 and 1\n");
      return 2;
    }
  }
  if (int code = parse_load_options("analyze", *parsed, options.load); code != 0) return code;
  const bool json = parsed->has("--json");

  // The key is taken before analysing: a file edited during the run leaves a stale cache.
  const AnalysisRecipe recipe = make_recipe(parsed->positional, options);
  const uint64_t key = analysis_key(recipe);
  AnalysisProgress progress;
  options.progress = &progress;
  Result<LibraryAnalysis> analysis = [&] {
    TerminalProgress bar(progress, !json);
    return analyze_library(parsed->positional, options);
  }();
  if (!analysis) {
    std::fprintf(stderr, "kinesphere-cli analyze: %s\n", analysis.error().message.c_str());
    return 1;
  }
  for (const std::string& w : analysis->warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  Status saved = save_analysis(*out_path, *analysis, recipe, key);
  if (!saved) {
    std::fprintf(stderr, "%s\n", saved.error().message.c_str());
    return 1;
  }

  const LibraryAnalysis& a = *analysis;
  const PostureStats& ps = a.posture_stats;
  if (json) {
    nlohmann::ordered_json j = {
        {"clips", a.clips.size()},
        {"frames", a.frame_count()},
        {"candidates", a.candidates.size()},
        {"seconds",
         {{"load", a.seconds.load},
          {"posture", a.seconds.posture},
          {"lma", a.seconds.lma},
          {"total", a.seconds.total}}},
        {"peak_rss_mb", peak_rss_mb()},
        {"threads", shared_thread_pool().thread_count()},
        {"window_pairs", a.window_pairs},
        {"distance_min", a.distance_min},
        {"distance_max", a.distance_max},
        {"gemm_gflops_per_thread",
         ps.gemm_thread_seconds > 0 ? ps.gemm_flops / ps.gemm_thread_seconds * 1e-9 : 0.0},
        {"skipped_or_warnings", a.warnings.size()},
        {"output", *out_path}};
    std::printf("%s\n", j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  } else {
    std::printf("%zu clips, %lld frames, %zu candidates -> %s\n", a.clips.size(),
                static_cast<long long>(a.frame_count()), a.candidates.size(), out_path->c_str());
    std::printf("load %.2f s, posture %.2f s, lma %.2f s, total %.2f s, peak memory %.0f MB\n",
                a.seconds.load, a.seconds.posture, a.seconds.lma, a.seconds.total, peak_rss_mb());
  }
  return 0;
}

}  // namespace ks::cli
