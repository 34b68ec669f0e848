// kinesphere-cli distance: the Kovar window distance (LMA_SPEC §9.2) of every pair of valid
// 35-frame windows of two clips, with the alignment, as CSV. Computed by the double-precision
// reference of core/analysis/posture_distance, so the numbers are exact rather than tiled.

#include <charconv>
#include <cstdio>
#include <string>

#include "app/cli/args.h"
#include "app/cli/command_steps.h"
#include "app/cli/csv.h"
#include "app/cli/reporting.h"
#include "core/analysis/posture_distance.h"
#include "core/jobs/thread_pool.h"
#include "core/motion/clip_loader.h"

namespace ks::cli {

namespace {

// Loads a clip at 30 fps as canonical joints, or prints one error line naming the file.
bool load_motion(const std::string& path, CanonicalMotion& out) {
  std::optional<LoadedClip> loaded = load_clip_reporting(path);
  if (!loaded) return false;
  out = canonical_motion(loaded->clip, loaded->map);
  if (Status s = validate_posture_motion(out, path); !s) {
    std::fprintf(stderr, "%s\n", s.error().message.c_str());
    return false;
  }
  return true;
}

// Largest matrix written: 20 M pairs, about 2 GB of matrix and CSV together (two 2.5-minute
// clips at 30 fps).
constexpr int64_t kMaxPairs = 20'000'000;

}  // namespace

int distance_command(const Args& args) {
  auto parsed = parse_args("distance", args, {}, {"-o"});
  if (!parsed) return 2;
  const auto output = parsed->get("-o");
  if (parsed->positional.size() != 2 || !output) {
    return report_failure(usage_line_failure("distance"));
  }
  CanonicalMotion a, b;
  if (!load_motion(parsed->positional[0], a) || !load_motion(parsed->positional[1], b)) return 1;

  // The matrix and its CSV (about 100 bytes per pair in all) are held in memory: refuse sizes
  // that would not fit rather than dying half-way.
  const int64_t pairs = int64_t{anchor_count(a.frame_count)} * anchor_count(b.frame_count);
  if (pairs > kMaxPairs) {
    std::fprintf(stderr,
                 "kinesphere-cli distance: %lld window pairs is more than the %lld this command "
                 "writes; use shorter clips (e.g. convert --frames FIRST:LAST)\n",
                 static_cast<long long>(pairs), static_cast<long long>(kMaxPairs));
    return 1;
  }
  // Every pair is compared, also when A and B are the same file: the same-clip band is a rule
  // of the motion graph, not of the distance.
  Result<WindowDistanceMatrix> m =
      brute_force_window_distances(a, b, /*same_clip=*/false, &shared_thread_pool());
  if (!m) {
    std::fprintf(stderr, "%s\n", m.error().message.c_str());
    return 1;
  }
  std::string csv = "i,j,d,theta,x0,z0\n";
  csv.reserve(csv.size() + static_cast<size_t>(m->rows) * m->cols * 64);
  for (int r = 0; r < m->rows; ++r) {
    for (int c = 0; c < m->cols; ++c) {
      const size_t k = m->index(r, c);
      append_number(csv, first_anchor() + r);
      csv += ',';
      append_number(csv, first_anchor() + c);
      csv += ',';
      append_number(csv, m->distance[k]);
      csv += ',';
      append_number(csv, m->theta[k]);
      csv += ',';
      append_number(csv, m->x0[k]);
      csv += ',';
      append_number(csv, m->z0[k]);
      csv += '\n';
    }
  }
  return save_reporting(*output, csv);
}

}  // namespace ks::cli
