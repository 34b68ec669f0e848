// posture_benchmark: the library posture stage (core/analysis/posture_tiles) on a ~54,000-frame
// library built from the Bandai corpus, with wall time, peak memory and the GEMM throughput
// next to a plain Eigen float GEMM of the same flop count measured in the same run.
//
// The library: every loadable clip of the corpus once, then the clips again from the first one
// (the same motion under another index) until the target frame count is reached.

#include <sys/resource.h>
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/analysis/posture_distance.h"
#include "core/analysis/posture_tiles.h"
#include "core/jobs/thread_pool.h"
#include "core/motion/clip_loader.h"

namespace {

struct Options {
  std::string data = std::string(KS_SHARED_MOCAP) + "/bandai1/data";
  int64_t frames = 54000;
  int runs = 3;
  int threads = 0;
  int tile = 512;
  double min_posture = 0.5;
  double cancel_after = 0.0;  // > 0: also measure how fast a cancel request is honoured
};

void usage() {
  std::fprintf(stderr,
               "usage: posture_benchmark [--data DIR] [--frames N] [--runs R] [--threads T]\n"
               "                         [--tile ANCHORS] [--min-posture X] [--cancel-after S]\n");
}

bool parse(int argc, char** argv, Options& o) {
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (k + 1 >= argc) return false;
    const char* v = argv[++k];
    if (a == "--data") {
      o.data = v;
    } else if (a == "--frames") {
      o.frames = std::atoll(v);
    } else if (a == "--runs") {
      o.runs = std::max(1, std::atoi(v));
    } else if (a == "--threads") {
      o.threads = std::atoi(v);
    } else if (a == "--tile") {
      o.tile = std::atoi(v);
    } else if (a == "--min-posture") {
      o.min_posture = std::atof(v);
    } else if (a == "--cancel-after") {
      o.cancel_after = std::atof(v);
    } else {
      return false;
    }
  }
  return true;
}

// Peak resident set size of this process so far, in MiB (VmHWM).
double peak_rss_mib() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmHWM:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
  }
  return -1.0;
}

// User plus system CPU seconds of this process so far.
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// Wall seconds for `flops` of plain float GEMM (512³ products, one per thread at a time).
double reference_gemm_seconds(ks::ThreadPool& pool, double flops) {
  const int n = 512;
  const double per_product = 2.0 * n * n * n;
  const int64_t products = std::max<int64_t>(1, static_cast<int64_t>(flops / per_product + 0.5));
  std::vector<Eigen::MatrixXf> a(pool.thread_count()), b(pool.thread_count()),
      c(pool.thread_count());
  for (int t = 0; t < pool.thread_count(); ++t) {
    a[t] = Eigen::MatrixXf::Random(n, n);
    b[t] = Eigen::MatrixXf::Random(n, n);
    c[t] = Eigen::MatrixXf::Zero(n, n);
  }
  const auto t0 = std::chrono::steady_clock::now();
  pool.parallel_for(products, [&](int64_t, int w) { c[w].noalias() = a[w] * b[w]; });
  const double s = seconds_since(t0);
  return s * (flops / (static_cast<double>(products) * per_product));
}

// The wall and CPU seconds of each timed run.
struct Timings {
  std::vector<double> walls;
  std::vector<double> cpus;
};

// The library of the file comment, from the clips under o.data, with what was loaded printed;
// nothing (after saying why) when there is no BVH file.
std::optional<std::vector<ks::CanonicalMotion>> load_library(const Options& o) {
  std::vector<std::string> errors;
  const std::vector<std::string> files = ks::find_bvh_files({o.data}, errors);
  for (const std::string& e : errors) std::fprintf(stderr, "%s\n", e.c_str());
  if (files.empty()) {
    std::fprintf(stderr, "posture_benchmark: no BVH file under %s\n", o.data.c_str());
    return std::nullopt;
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<ks::CanonicalMotion> corpus;
  int skipped = 0;
  for (const std::string& f : files) {
    auto loaded = ks::load_clip(f);
    if (!loaded) {
      std::fprintf(stderr, "skipped: %s\n", loaded.error().message.c_str());
      ++skipped;
      continue;
    }
    ks::CanonicalMotion m = ks::canonical_motion(loaded->clip, loaded->map);
    if (!ks::validate_posture_motion(m, f).ok()) {
      ++skipped;
      continue;
    }
    corpus.push_back(std::move(m));
  }
  const double load_seconds = seconds_since(t0);
  int64_t corpus_frames = 0;
  for (const auto& m : corpus) corpus_frames += m.frame_count;
  std::vector<ks::CanonicalMotion> library;
  int64_t frames = 0;
  for (size_t k = 0; frames < o.frames && !corpus.empty(); ++k) {
    library.push_back(corpus[k % corpus.size()]);
    frames += library.back().frame_count;
  }
  std::printf("corpus: %zu clips, %lld frames (%d files skipped), loaded in %.2f s\n",
              corpus.size(), static_cast<long long>(corpus_frames), skipped, load_seconds);
  std::printf("library: %zu clips, %lld frames (corpus, then its clips again from the first)\n",
              library.size(), static_cast<long long>(frames));
  return library;
}

// Runs the posture stage o.runs times, printing each run; `last` keeps the last analysis. False
// after printing the error.
bool time_runs(const Options& o, const std::vector<ks::CanonicalMotion>& library,
               const ks::PostureOptions& options, Timings& timings, ks::PostureAnalysis& last) {
  const int threads = options.pool->thread_count();
  for (int run = 0; run < o.runs; ++run) {
    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = cpu_seconds();
    auto r = ks::analyze_posture(library, options);
    const double wall = seconds_since(t0);
    const double cpu = cpu_seconds() - cpu0;
    if (!r) {
      std::fprintf(stderr, "%s\n", r.error().message.c_str());
      return false;
    }
    timings.walls.push_back(wall);
    timings.cpus.push_back(cpu);
    const ks::PostureStats& s = r->stats;
    const double gemm_wall = s.gemm_thread_seconds / threads;
    std::printf(
        "run %d: %.3f s (prepare %.3f, tiles %.3f, merge %.3f), CPU %.2f s; GEMM %.1f%% of tile "
        "time, %.1f GFLOP/s; peak RSS %.0f MiB\n",
        run + 1, wall, s.prepare_seconds, s.tiles_seconds, s.merge_seconds, cpu,
        100.0 * s.gemm_thread_seconds / s.tile_thread_seconds, s.gemm_flops / gemm_wall * 1e-9,
        peak_rss_mib());
    last = std::move(*r);
  }
  return true;
}

// How fast a cancel request o.cancel_after seconds into a run is honoured.
void time_cancel(const Options& o, const std::vector<ks::CanonicalMotion>& library,
                 const ks::PostureOptions& options) {
  ks::CancelFlag cancel;
  ks::PostureOptions cancellable = options;
  cancellable.cancel = &cancel;
  std::chrono::steady_clock::time_point requested;
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::duration<double>(o.cancel_after));
    requested = std::chrono::steady_clock::now();
    cancel.request();
  });
  auto r = ks::analyze_posture(library, cancellable);
  const auto returned = std::chrono::steady_clock::now();
  stopper.join();
  std::printf("cancel after %.2f s: %s, returned %.1f ms after the request\n", o.cancel_after,
              r && r->cancelled ? "cancelled" : "NOT cancelled",
              std::chrono::duration<double, std::milli>(returned - requested).count());
}

// The timings over the runs, the GEMM rate beside plain Eigen's, and the last run's candidates.
void print_summary(const Options& o, ks::ThreadPool& pool, const Timings& timings,
                   const ks::PostureAnalysis& last) {
  const std::vector<double>& walls = timings.walls;
  const ks::PostureStats& s = last.stats;
  const double gemm_wall = s.gemm_thread_seconds / pool.thread_count();
  const double reference = reference_gemm_seconds(pool, s.gemm_flops);
  std::printf("posture wall time: median %.3f s of %d runs (min %.3f, max %.3f)\n", median(walls),
              o.runs, *std::min_element(walls.begin(), walls.end()),
              *std::max_element(walls.begin(), walls.end()));
  std::printf("posture CPU time: median %.2f s (both threads together)\n", median(timings.cpus));
  std::printf("peak RSS: %.0f MiB\n", peak_rss_mib());
  std::printf(
      "GEMM: %.3g flop in %d-thread tiles at %.1f GFLOP/s; plain Eigen float GEMM (512^3) "
      "of the same flop count: %.3f s = %.1f GFLOP/s (tiles reach %.0f%% of it)\n",
      s.gemm_flops, pool.thread_count(), s.gemm_flops / gemm_wall * 1e-9, reference,
      s.gemm_flops / reference * 1e-9, 100.0 * reference / gemm_wall);
  std::printf("window pairs %lld, tiles %lld, local minima %lld, candidates (P >= %.2f) %zu\n",
              static_cast<long long>(last.window_pairs), static_cast<long long>(s.tiles),
              static_cast<long long>(last.local_minima), o.min_posture, last.candidates.size());
  std::printf("D min %.6g m^2, D max %.6g m^2\n", last.distance_min, last.distance_max);
  std::printf("tile kernels: %s (KS_ISA chooses another)\n",
              std::string(ks::isa_name(s.isa)).c_str());
  int64_t cross = 0;
  for (size_t k = 0; k < last.candidates.size(); ++k) {
    cross += last.candidates.src_clip[k] != last.candidates.dst_clip[k] &&
             last.candidates.posture[k] >= 0.9f;
  }
  std::printf(
      "candidates between different clips with P >= 0.9: %lld ordered (%lld per direction)\n",
      static_cast<long long>(cross), static_cast<long long>(cross / 2));
  std::vector<float> p = last.candidates.posture;
  if (!p.empty()) {
    std::sort(p.begin(), p.end());
    auto q = [&](double f) { return p[static_cast<size_t>(f * (p.size() - 1))]; };
    std::printf("P of candidates, 10/50/90/99 %%: %.3f / %.3f / %.3f / %.3f\n", q(0.1), q(0.5),
                q(0.9), q(0.99));
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    usage();
    return 2;
  }
  std::optional<std::vector<ks::CanonicalMotion>> library = load_library(o);
  if (!library) return 1;
  ks::ThreadPool pool(o.threads);
  ks::PostureOptions options;
  options.pool = &pool;
  options.tile_anchors = o.tile;
  options.min_posture = o.min_posture;
  std::printf("threads %d, tile %d anchors, posture floor %.2f\n", pool.thread_count(), o.tile,
              o.min_posture);
  Timings timings;
  ks::PostureAnalysis last;
  if (!time_runs(o, *library, options, timings, last)) return 1;
  if (o.cancel_after > 0.0) time_cancel(o, *library, options);
  print_summary(o, pool, timings, last);
  return 0;
}
