// heatmap_benchmark: the similarity map of two clips (core/analysis/pair_heatmap), which the app
// draws when a choreographer picks two clips: two CMU clips, two hand-made motions of 2,000 and
// 7,200 frames (P only), and the longest Bandai-1 clip against itself and against a walk (P and
// S). Prints the median of R runs of each; the target is under 1 s each (exit 1 otherwise).

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "core/analysis/library_analysis.h"
#include "core/analysis/pair_heatmap.h"
#include "core/analysis/style_library.h"
#include "core/motion/clip_loader.h"
#include "tests/core/analysis/posture_test_motions.h"

namespace {

constexpr double kTargetSeconds = 1.0;

// Median of `runs` heatmap times; false when a run fails.
bool median_seconds(const ks::PairHeatmapInput& in, int runs, double& out) {
  std::vector<double> s;
  for (int r = 0; r < runs; ++r) {
    ks::Result<ks::PairHeatmap> h = ks::compute_pair_heatmap(in);
    if (!h) {
      std::fprintf(stderr, "heatmap_benchmark: %s\n", h.error().message.c_str());
      return false;
    }
    s.push_back(h->seconds);
  }
  std::sort(s.begin(), s.end());
  out = s[s.size() / 2];
  return true;
}

// Measures one case, prints it, and counts it when it misses the target.
void measure(const std::string& name, const ks::PairHeatmapInput& in, int runs, int& misses) {
  double s = 0.0;
  if (!median_seconds(in, runs, s)) {
    ++misses;
    return;
  }
  std::printf("%-52s %8.1f ms%s\n", name.c_str(), s * 1e3,
              s < kTargetSeconds ? "" : "  (over 1 s)");
  if (s >= kTargetSeconds) ++misses;
}

void cmu_case(int runs, int& misses) {
  ks::Result<ks::LibraryAnalysis> lib = ks::analyze_library({"/usr/share/assimp/models/BVH"});
  if (!lib) {
    std::fprintf(stderr, "heatmap_benchmark: CMU: %s\n", lib.error().message.c_str());
    ++misses;
    return;
  }
  ks::Result<std::vector<ks::StyleVectors>> v =
      ks::library_style_vectors(lib->canonical, lib->style_stats);
  ks::Result<std::vector<ks::HeatmapCandidate>> c = ks::pair_candidates(lib->candidates, 1, 2);
  if (!v || !c) {
    ++misses;
    return;
  }
  ks::PairHeatmapInput in;
  in.a = &lib->canonical[1];
  in.b = &lib->canonical[2];
  in.clip_a = 1;
  in.clip_b = 2;
  in.style_a = &(*v)[1];
  in.style_b = &(*v)[2];
  in.distance_min = lib->distance_min;
  in.distance_max = lib->distance_max;
  in.candidates = std::move(*c);
  measure("CMU " + lib->clips[1].name + " x " + lib->clips[2].name + " (P and S)", in, runs,
          misses);
}

void hand_made_cases(int runs, int& misses) {
  for (int frames : {2000, 7200}) {
    const ks::CanonicalMotion a = ks::test::synthetic_motion(11, frames, 0.002);
    const ks::CanonicalMotion b = ks::test::synthetic_motion(12, frames, 0.002);
    ks::PairHeatmapInput in;
    in.a = &a;
    in.b = &b;
    in.distance_max = 50.0;
    measure("hand-made " + std::to_string(frames) + " x " + std::to_string(frames) + " (P only)",
            in, runs, misses);
  }
}

void bandai_cases(int runs, int& misses) {
  const std::string dir = std::string(KS_SHARED_MOCAP) + "/bandai1/data/";
  std::vector<ks::CanonicalMotion> clips;
  for (const char* f :
       {"dataset-1_dance-short_normal_001.bvh", "dataset-1_walk_not-confident_001.bvh"}) {
    ks::Result<ks::LoadedClip> l = ks::load_clip(dir + f);
    if (!l) {
      std::printf("Bandai-1 skipped: %s\n", l.error().message.c_str());
      return;
    }
    clips.push_back(ks::canonical_motion(l->clip, l->map));
  }
  ks::Result<ks::LibraryStyle> style = ks::analyze_library_style(clips);
  if (!style) {
    ++misses;
    return;
  }
  for (size_t b : {0u, 1u}) {
    ks::PairHeatmapInput in;
    in.a = &clips[0];
    in.b = &clips[b];
    in.same_clip = b == 0;
    in.style_a = &style->vectors[0];
    in.style_b = &style->vectors[b];
    in.distance_max = 50.0;
    measure("Bandai-1 " + std::to_string(clips[0].frame_count) + " x " +
                std::to_string(clips[b].frame_count) + " frames (P and S)",
            in, runs, misses);
  }
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 5;
  if (argc == 3 && std::string(argv[1]) == "--runs") runs = std::max(1, std::atoi(argv[2]));
  if (argc != 1 && argc != 3) {
    std::fprintf(stderr, "usage: heatmap_benchmark [--runs R]\n");
    return 2;
  }
  int misses = 0;
  std::printf("similarity map, median of %d runs (target: under 1 s each)\n", runs);
  cmu_case(runs, misses);
  hand_made_cases(runs, misses);
  bandai_cases(runs, misses);
  return misses == 0 ? 0 : 1;
}
