// make_benchmark_library: writes the large benchmark libraries of docs/PERFORMANCE.md from the
// Bandai corpus: OUT/54k, OUT/108k, OUT/216k and OUT/432k (or the sizes asked for), each a folder
// of BVH files holding at least that many frames at 30 fps.
//
// The clips are new motion, never exact copies (which would put D = 0 ties all over the
// candidate table): in this order, every loadable clip as it is, its left/right mirror, both
// time-warped to 0.8, 0.9, 1.1 and 1.25 times the speed (resampled to 30 fps), then those warps
// resampled half a frame later. A size takes the clips in that order until it has its frames, so
// every library holds the smaller ones; each distinct clip is written once, into OUT/clips, and
// the size folders link to it.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/motion/bvh.h"
#include "core/motion/clip_loader.h"
#include "core/motion/mirror.h"
#include "core/motion/resample.h"

namespace {

namespace fs = std::filesystem;

constexpr int kWindowFrames = 35;

struct Variant {
  bool mirror = false;
  double speed = 1.0;
  bool half_frame = false;  // sampled half a frame later than the 30 fps grid
};

// The variants in the order sizes take them.
std::vector<Variant> variants() {
  std::vector<Variant> out = {{false, 1.0, false}, {true, 1.0, false}};
  for (bool half : {false, true})
    for (bool mirror : {false, true})
      for (double speed : {0.8, 0.9, 1.1, 1.25}) out.push_back({mirror, speed, half});
  return out;
}

std::string variant_tag(const Variant& v) {
  char tag[32];
  std::snprintf(tag, sizeof tag, "%s_x%03d%s", v.mirror ? "m" : "o",
                static_cast<int>(v.speed * 100 + 0.5), v.half_frame ? "_h" : "");
  return tag;
}

// Drops the clip's first frame.
void drop_first_frame(ks::Clip& clip) {
  const auto joints = static_cast<std::ptrdiff_t>(clip.joint_count());
  clip.translations.erase(clip.translations.begin(), clip.translations.begin() + joints);
  clip.rotations.erase(clip.rotations.begin(), clip.rotations.begin() + joints);
  --clip.frame_count;
}

// The 30 fps clip `base` played at `v.speed`, resampled to 30 fps (half a frame later when
// asked: through 60 fps, its first frame dropped, so every other 60 fps frame is exact).
ks::Clip warp(const ks::Clip& base, const Variant& v) {
  ks::Clip c = base;
  c.fps = 30.0 * v.speed;
  if (!v.half_frame) return v.speed == 1.0 ? base : ks::resample(c, 30.0);
  c = ks::resample(c, 60.0);
  drop_first_frame(c);
  return ks::resample(c, 30.0);
}

int usage() {
  std::fprintf(stderr,
               "usage: make_benchmark_library OUT [--data DIR] [--sizes 54000,108000,...]\n"
               "  writes OUT/clips and one folder of links per size (OUT/54k, ...)\n");
  return 2;
}

bool parse_sizes(const std::string& text, std::vector<long long>& sizes) {
  sizes.clear();
  size_t at = 0;
  while (at <= text.size()) {
    const size_t comma = std::min(text.find(',', at), text.size());
    char* end = nullptr;
    const std::string piece = text.substr(at, comma - at);
    const long long v = std::strtoll(piece.c_str(), &end, 10);
    if (piece.empty() || *end != '\0' || v <= 0) return false;
    sizes.push_back(v);
    at = comma + 1;
  }
  std::sort(sizes.begin(), sizes.end());
  return true;
}

std::string size_name(long long frames) {
  return frames % 1000 == 0 ? std::to_string(frames / 1000) + "k" : std::to_string(frames);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const fs::path out = argv[1];
  std::string data = std::string(KS_SHARED_MOCAP) + "/bandai1/data";
  std::vector<long long> sizes = {54000, 108000, 216000, 432000};
  for (int k = 2; k < argc; ++k) {
    const std::string a = argv[k];
    if (k + 1 >= argc) return usage();
    if (a == "--data") {
      data = argv[++k];
    } else if (a == "--sizes") {
      if (!parse_sizes(argv[++k], sizes)) return usage();
    } else {
      return usage();
    }
  }
  std::vector<std::string> missing;
  const std::vector<std::string> files = ks::find_bvh_files({data}, missing);
  if (files.empty()) {
    std::fprintf(stderr, "make_benchmark_library: no BVH file under %s\n", data.c_str());
    return 1;
  }
  ks::LoadOptions load;
  load.fps = 30.0;
  std::vector<ks::LoadedClip> originals, mirrors;
  for (const std::string& f : files) {
    ks::Result<ks::LoadedClip> c = ks::load_clip(f, load);
    if (!c || c->clip.frame_count < kWindowFrames) continue;
    ks::Result<ks::LoadedClip> m = ks::mirror_loaded_clip(*c);
    if (!m) continue;  // every variant needs the mirror too, so the sizes stay balanced
    originals.push_back(std::move(*c));
    mirrors.push_back(std::move(*m));
  }
  std::printf("%zu clips of %zu files load with a mirror\n", originals.size(), files.size());
  std::error_code ec;
  fs::create_directories(out / "clips", ec);
  std::vector<std::string> written;  // clip file names, in the order sizes take them
  std::vector<long long> ends;       // frames in all after each of them
  long long frames = 0;
  for (const Variant& v : variants()) {
    for (size_t c = 0; c < originals.size() && frames < sizes.back(); ++c) {
      const ks::LoadedClip& from = v.mirror ? mirrors[c] : originals[c];
      ks::Clip clip = warp(from.clip, v);
      if (clip.frame_count < kWindowFrames) continue;
      const std::string name =
          variant_tag(v) + "_" + fs::path(originals[c].clip.path).stem().string() + ".bvh";
      ks::BvhWriteOptions w;
      w.units_per_metre = 1.0 / from.clip.source_scale;
      if (ks::Status s = ks::save_bvh(clip, (out / "clips" / name).string(), w); !s) {
        std::fprintf(stderr, "make_benchmark_library: %s\n", s.error().message.c_str());
        return 1;
      }
      frames += clip.frame_count;
      written.push_back(name);
      ends.push_back(frames);
    }
  }
  for (long long size : sizes) {
    const fs::path dir = out / size_name(size);
    fs::remove_all(dir, ec);
    fs::create_directories(dir, ec);
    long long have = 0;
    for (size_t k = 0; k < written.size() && have < size; ++k) {
      fs::create_symlink(fs::path("..") / "clips" / written[k], dir / written[k], ec);
      if (ec) {
        std::fprintf(stderr, "make_benchmark_library: %s: %s\n", (dir / written[k]).c_str(),
                     ec.message().c_str());
        return 1;
      }
      have = ends[k];
    }
    std::printf("%s: %lld frames%s\n", dir.c_str(), have,
                have < size ? " (all the variants hold no more)" : "");
  }
  return 0;
}
