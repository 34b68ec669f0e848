// graph_benchmark: how long a Motion Graph rebuild takes after a slider change (DESIGN "Data
// flow": thresholds + weights → filter + SCC → MotionGraph, target ≤ 5 ms for ~54,000 frames).
//
// The library: every loadable clip of the Bandai corpus once, then its clips again from the
// first (the same motion under another index) until the target frame count is reached; with
// --frames 0 every clip exactly twice. The candidate table is built in-process by the posture
// and style stages, once; then the builder is fed a sequence of slider changes (thresholds,
// weights, method) and each rebuild is timed.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "core/analysis/posture_distance.h"
#include "core/analysis/posture_tiles.h"
#include "core/analysis/style_library.h"
#include "core/graph/motion_graph.h"
#include "core/jobs/thread_pool.h"
#include "core/motion/clip_loader.h"

namespace {

struct Options {
  std::string data = std::string(KS_SHARED_MOCAP) + "/bandai1/data";
  int64_t frames = 54000;
  int rounds = 20;
  int threads = 0;
  int graph_threads = 1;
  std::string cache;
};

// A raw dump of the table and frame counts, so repeated runs can skip the analysis (--cache).
template <class T>
void write_vector(std::FILE* f, const std::vector<T>& v) {
  const uint64_t n = v.size();
  std::fwrite(&n, sizeof n, 1, f);
  std::fwrite(v.data(), sizeof(T), v.size(), f);
}

template <class T>
bool read_vector(std::FILE* f, std::vector<T>& v) {
  uint64_t n = 0;
  if (std::fread(&n, sizeof n, 1, f) != 1 || n > (uint64_t{1} << 32)) return false;
  v.resize(n);
  return std::fread(v.data(), sizeof(T), n, f) == n;
}

void usage() {
  std::fprintf(stderr,
               "usage: graph_benchmark [--data DIR] [--frames N (0: every clip twice)] "
               "[--rounds R] [--threads T]\n"
               "                       [--cache FILE (analysis dump, written once, then read)]\n"
               "                       [--graph-threads T (rebuild threads, default 1)]\n");
}

bool parse(int argc, char** argv, Options& o) {
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (k + 1 >= argc) return false;
    const char* v = argv[++k];
    if (a == "--data")
      o.data = v;
    else if (a == "--frames")
      o.frames = std::atoll(v);
    else if (a == "--rounds")
      o.rounds = std::max(1, std::atoi(v));
    else if (a == "--threads")
      o.threads = std::atoi(v);
    else if (a == "--cache")
      o.cache = v;
    else if (a == "--graph-threads")
      o.graph_threads = std::max(1, std::atoi(v));
    else
      return false;
  }
  return true;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// CPU time of the calling thread, seconds: less sensitive than wall time to other processes
// competing for the cores, which is the normal state of a shared machine.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * (v.size() - 1) + 0.5)];
}

// One kind of slider change and the rebuild times measured for it.
struct Series {
  const char* name;
  std::vector<ks::GraphParams> steps;
  std::vector<double> ms;
  std::vector<double> cpu_ms;
};

// Reads a dump written by write_cache into `table` and `frame_counts`; false (both left empty)
// when there is none or it is unreadable.
bool read_cache(const std::string& path, ks::CandidateTable& table,
                std::vector<int32_t>& frame_counts) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  bool ok = read_vector(f, frame_counts);
  ks::for_each_column(table, [&](auto& column) { ok = ok && read_vector(f, column); });
  std::fclose(f);
  if (!ok) {
    table.clear();
    frame_counts.clear();
  }
  return ok;
}

void write_cache(const std::string& path, const ks::CandidateTable& table,
                 const std::vector<int32_t>& frame_counts) {
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    write_vector(f, frame_counts);
    ks::for_each_column(table, [&](auto& column) { write_vector(f, column); });
    std::fclose(f);
  }
}

// The library of the file comment, from the clips under o.data; empty (after saying why) when
// there is no usable clip.
std::vector<ks::CanonicalMotion> load_library(const Options& o) {
  std::vector<std::string> errors;
  const std::vector<std::string> files = ks::find_bvh_files({o.data}, errors);
  if (files.empty()) {
    std::printf("graph_benchmark: skipped, no BVH file under %s\n", o.data.c_str());
    return {};
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<ks::CanonicalMotion> corpus;
  for (const std::string& f : files) {
    auto loaded = ks::load_clip(f);
    if (!loaded) continue;
    ks::CanonicalMotion m = ks::canonical_motion(loaded->clip, loaded->map);
    if (!ks::validate_posture_motion(m, f).ok()) continue;
    corpus.push_back(std::move(m));
  }
  if (corpus.empty()) {
    std::printf("graph_benchmark: skipped, no usable clip under %s\n", o.data.c_str());
    return {};
  }
  std::vector<ks::CanonicalMotion> library;
  int64_t frames = 0;
  if (o.frames <= 0) {
    for (int copy = 0; copy < 2; ++copy) {
      for (const auto& m : corpus) {
        library.push_back(m);
        frames += m.frame_count;
      }
    }
  } else {
    for (size_t k = 0; frames < o.frames; ++k) {
      library.push_back(corpus[k % corpus.size()]);
      frames += library.back().frame_count;
    }
  }
  std::printf("library: %zu clips, %lld frames (from %zu corpus clips), loaded in %.1f s\n",
              library.size(), static_cast<long long>(frames), corpus.size(), seconds_since(t0));
  return library;
}

// The candidate table of the library by the posture and style stages on `pool`, with their
// timings printed; false after printing the error.
bool analyze_table(const std::vector<ks::CanonicalMotion>& library, ks::ThreadPool& pool,
                   ks::CandidateTable& table) {
  auto t0 = std::chrono::steady_clock::now();
  ks::PostureOptions posture_options;
  posture_options.pool = &pool;
  auto posture = ks::analyze_posture(library, posture_options);
  if (!posture) {
    std::fprintf(stderr, "%s\n", posture.error().message.c_str());
    return false;
  }
  const double posture_s = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  ks::StyleLibraryOptions style_options;
  style_options.pool = &pool;
  auto style = ks::analyze_library_style(library, style_options);
  if (!style) {
    std::fprintf(stderr, "%s\n", style.error().message.c_str());
    return false;
  }
  table = std::move(posture->candidates);
  if (ks::Status s = ks::fill_style_columns(table, style->vectors, style_options); !s) {
    std::fprintf(stderr, "%s\n", s.error().message.c_str());
    return false;
  }
  std::printf("analysis: posture %.1f s, style %.1f s (%d threads); candidate table %zu rows\n",
              posture_s, seconds_since(t0), pool.thread_count(), table.size());
  return true;
}

// One build of each method at the default sliders, with its counts printed; false after
// printing the error.
bool print_default_graphs(ks::MotionGraphBuilder& builder, ks::MotionGraph& graph) {
  for (ks::GraphMethod m :
       {ks::GraphMethod::mg, ks::GraphMethod::lmamg, ks::GraphMethod::lmamg27}) {
    ks::GraphParams p;
    p.method = m;
    if (ks::Status s = builder.build(p, graph); !s) {
      std::fprintf(stderr, "%s\n", s.error().message.c_str());
      return false;
    }
    const ks::GraphStats& st = graph.stats;
    std::printf(
        "%-7s T_MG 0.9 T_LMA 0.8: passing %lld (unplayable %lld), kept %lld transitions, "
        "%lld of %lld frames (coverage %.3f), %lld segments, %lld cyclic components\n",
        ks::graph_method_name(m), static_cast<long long>(st.passing),
        static_cast<long long>(st.unplayable), static_cast<long long>(st.transitions_kept),
        static_cast<long long>(st.frames_kept), static_cast<long long>(st.frames_valid),
        st.coverage, static_cast<long long>(st.segments),
        static_cast<long long>(st.cyclic_components));
  }
  return true;
}

// Slider sequences: each step changes one value, as dragging a slider does.
std::vector<Series> slider_series() {
  std::vector<Series> all = {{"T_MG slider (mg)", {}, {}, {}},
                             {"T_LMA slider (lmamg)", {}, {}, {}},
                             {"weight slider (lmamg)", {}, {}, {}},
                             {"method switch", {}, {}, {}}};
  for (int k = 0; k < 11; ++k) {
    ks::GraphParams p;
    p.method = ks::GraphMethod::mg;
    p.t_mg = 0.85 + 0.01 * k;
    all[0].steps.push_back(p);
    p = {};
    p.t_lma = 0.70 + 0.02 * k;
    all[1].steps.push_back(p);
    p = {};
    p.weights[ks::StyleComponent::body] = 0.05 + 0.04 * k;
    all[2].steps.push_back(p);
    p = {};
    p.method = static_cast<ks::GraphMethod>(k % 3);
    all[3].steps.push_back(p);
  }
  return all;
}

// Runs every series o.rounds times, timing each rebuild after the first round; false after
// printing the error.
bool time_rebuilds(const Options& o, ks::MotionGraphBuilder& builder, ks::MotionGraph& graph,
                   std::vector<Series>& all) {
  for (int round = 0; round < o.rounds; ++round) {
    for (Series& s : all) {
      for (const ks::GraphParams& p : s.steps) {
        const double cpu0 = thread_cpu_seconds();
        const auto start = std::chrono::steady_clock::now();
        const ks::Status st = builder.build(p, graph);
        const double ms = 1e3 * seconds_since(start);
        const double cpu_ms = 1e3 * (thread_cpu_seconds() - cpu0);
        if (!st) {
          std::fprintf(stderr, "%s\n", st.error().message.c_str());
          return false;
        }
        if (round > 0) {  // the first round grows the buffers
          s.ms.push_back(ms);
          s.cpu_ms.push_back(cpu_ms);
        }
      }
    }
  }
  return true;
}

void print_series(const std::vector<Series>& all) {
  std::vector<double> every, every_cpu;
  for (const Series& s : all) {
    std::printf(
        "%-22s wall median %.2f ms, 90%% %.2f ms, max %.2f ms; thread CPU median %.2f ms "
        "(%zu rebuilds)\n",
        s.name, quantile(s.ms, 0.5), quantile(s.ms, 0.9),
        *std::max_element(s.ms.begin(), s.ms.end()), quantile(s.cpu_ms, 0.5), s.ms.size());
    every.insert(every.end(), s.ms.begin(), s.ms.end());
    every_cpu.insert(every_cpu.end(), s.cpu_ms.begin(), s.cpu_ms.end());
  }
  std::printf(
      "all slider changes: wall median %.2f ms, 90%% %.2f ms, max %.2f ms; thread CPU "
      "median %.2f ms, min %.2f ms\n",
      quantile(every, 0.5), quantile(every, 0.9), *std::max_element(every.begin(), every.end()),
      quantile(every_cpu, 0.5), *std::min_element(every_cpu.begin(), every_cpu.end()));
}

// The rebuild measurements on the table: set_library once, each method once, then the sliders.
int measure(const Options& o, const ks::CandidateTable& table,
            const std::vector<int32_t>& frame_counts) {
  ks::ThreadPool graph_pool(o.graph_threads);
  ks::MotionGraphBuilder builder(o.graph_threads > 1 ? &graph_pool : nullptr);
  std::printf("rebuild threads: %d\n", o.graph_threads);
  auto t0 = std::chrono::steady_clock::now();
  if (ks::Status s = builder.set_library(table, frame_counts); !s) {
    std::fprintf(stderr, "%s\n", s.error().message.c_str());
    return 1;
  }
  std::printf("set_library (validate + copy, once per analysis): %.1f ms\n",
              1e3 * seconds_since(t0));
  ks::MotionGraph graph;
  if (!print_default_graphs(builder, graph)) return 1;
  std::vector<Series> all = slider_series();
  if (!time_rebuilds(o, builder, graph, all)) return 1;
  print_series(all);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    usage();
    return 2;
  }
  ks::CandidateTable table;
  std::vector<int32_t> frame_counts;
  if (!o.cache.empty() && read_cache(o.cache, table, frame_counts)) {
    std::printf("table read from %s: %zu rows, %zu clips\n", o.cache.c_str(), table.size(),
                frame_counts.size());
    return measure(o, table, frame_counts);
  }
  std::vector<ks::CanonicalMotion> library = load_library(o);
  if (library.empty()) return 0;
  ks::ThreadPool pool(o.threads);
  if (!analyze_table(library, pool, table)) return 1;
  for (const auto& m : library) frame_counts.push_back(m.frame_count);
  library.clear();
  if (!o.cache.empty()) write_cache(o.cache, table, frame_counts);
  return measure(o, table, frame_counts);
}
