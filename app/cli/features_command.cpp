// kinesphere-cli features: the raw LMA measurements phi1..phi114 (LMA_SPEC §5) of every valid
// 35-frame window of one clip at 30 fps, as CSV, before any z-scoring.

#include <charconv>
#include <cstdio>
#include <string>

#include "app/cli/args.h"
#include "app/cli/command_steps.h"
#include "app/cli/csv.h"
#include "app/cli/reporting.h"
#include "core/analysis/lma_features.h"
#include "core/motion/clip_loader.h"

namespace ks::cli {

int features_command(const Args& args) {
  auto parsed = parse_args("features", args, {}, {"-o"});
  if (!parsed) return 2;
  const auto output = parsed->get("-o");
  if (parsed->positional.size() != 1 || !output) {
    return report_failure(usage_line_failure("features"));
  }
  const std::string& path = parsed->positional[0];
  std::optional<LoadedClip> loaded = load_clip_reporting(path);
  if (!loaded) return 1;
  Result<LmaFeatures> f = compute_lma_features(canonical_motion(loaded->clip, loaded->map));
  if (!f) {
    std::fprintf(stderr, "%s: %s\n", path.c_str(), f.error().message.c_str());
    return 1;
  }
  std::string csv = "frame";
  for (int k = 0; k < kLmaFeatureCount; ++k) {
    csv += ',';
    csv += lma_feature_name(k);
  }
  csv += '\n';
  csv.reserve(csv.size() + static_cast<size_t>(f->rows()) * kLmaFeatureCount * 24);
  for (int r = 0; r < f->rows(); ++r) {
    append_number(csv, f->anchors[r]);
    for (int k = 0; k < kLmaFeatureCount; ++k) {
      csv += ',';
      append_number(csv, f->at(r, k));
    }
    csv += '\n';
  }
  return save_reporting(*output, csv);
}

}  // namespace ks::cli
