// kinesphere-cli convert: one BVH clip, read the way Kinesphere sees it (metres, y up, 30 fps),
// written as glTF 2.0 binary (.glb) or as BVH. Frame numbers are Kinesphere's 30 fps frames, as
// in every other command; --fps resamples what is written.

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <string>

#include "app/cli/args.h"
#include "app/cli/command_steps.h"
#include "core/io/gltf_export.h"
#include "core/motion/bvh.h"
#include "core/motion/joint_map.h"
#include "core/motion/resample.h"
#include "core/motion/unit_scale.h"

namespace ks::cli {

namespace {

enum class Format { glb, bvh, unknown };

Format format_of(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == "glb" ? Format::glb : ext == "bvh" ? Format::bvh : Format::unknown;
}

// Parses "FIRST:LAST" (two non-negative integers); false on any other text.
bool parse_range(const std::string& text, FrameSelection& out) {
  const size_t colon = text.find(':');
  if (colon == std::string::npos) return false;
  auto whole = [](const char* begin, const char* end, int& value) {
    auto [ptr, ec] = std::from_chars(begin, end, value);
    return ec == std::errc() && ptr == end && begin != end && value >= 0;
  };
  const char* s = text.data();
  return whole(s, s + colon, out.first) && whole(s + colon + 1, s + text.size(), out.last);
}

// Reads a BVH file into a clip in metres at 30 fps. Unlike the analysis, conversion needs no
// complete joint map: the unit is guessed from whatever roles are found, or given by --scale.
Result<Clip> read_clip(const std::string& path, double scale) {
  Result<BvhData> data = read_bvh(path);
  if (!data) return data.error();
  for (const std::string& w : data->warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  Clip clip = clip_from_bvh(*data, path);
  if (scale <= 0) scale = detect_scale(rest_height(clip.skeleton, guess_joint_map(clip.skeleton)));
  scale_clip(clip, scale);
  clip.source_scale = scale;
  return resample(clip, 30.0);
}

}  // namespace

int convert_command(const Args& args) {
  auto parsed = parse_args("convert", args, {"--no-mesh"},
                           {"-o", "--frames", "--fps", "--units-per-metre", "--scale"});
  if (!parsed) return 2;
  const auto output = parsed->get("-o");
  if (parsed->positional.size() != 1 || !output) {
    return report_failure(usage_line_failure("convert"));
  }
  const Format format = format_of(*output);
  if (format == Format::unknown) {
    std::fprintf(stderr, "kinesphere-cli convert: %s: the output must end in .glb or .bvh\n",
                 output->c_str());
    return 2;
  }
  FrameSelection frames;
  if (auto r = parsed->get("--frames"); r && !parse_range(*r, frames)) {
    std::fprintf(stderr, "kinesphere-cli convert: --frames expects FIRST:LAST, got '%s'\n",
                 r->c_str());
    return 2;
  }
  // A positive number option: false (usage error) when given and not positive.
  auto positive = [&](const std::string& option, double& value) {
    auto text = parsed->get(option);
    if (!text) return true;
    if (!parse_number("convert", option, *text, value)) return false;
    if (value > 0) return true;
    std::fprintf(stderr, "kinesphere-cli convert: %s must be positive\n", option.c_str());
    return false;
  };
  double units_per_metre = 1.0, scale = 0.0;
  if (!positive("--fps", frames.fps) || !positive("--units-per-metre", units_per_metre) ||
      !positive("--scale", scale))
    return 2;
  if (format == Format::glb && parsed->get("--units-per-metre")) {
    std::fprintf(stderr,
                 "kinesphere-cli convert: --units-per-metre is for .bvh (glTF is metres)\n");
    return 2;
  }
  if (format == Format::bvh && parsed->has("--no-mesh")) {
    std::fprintf(stderr, "kinesphere-cli convert: --no-mesh is for .glb\n");
    return 2;
  }

  const std::string& input = parsed->positional[0];
  Result<Clip> clip = read_clip(input, scale);
  if (!clip) {
    std::fprintf(stderr, "%s\n", clip.error().message.c_str());
    return 1;
  }
  Result<Clip> selected = select_frames(*clip, frames, input);
  if (!selected) {
    std::fprintf(stderr, "%s\n", selected.error().message.c_str());
    return 1;
  }
  Status saved = Ok{};
  if (format == Format::glb) {
    GltfExportOptions options;
    options.mesh = !parsed->has("--no-mesh");
    saved = save_glb(*selected, *output, options);
  } else {
    saved = save_bvh(*selected, *output, {units_per_metre});
  }
  if (!saved) {
    std::fprintf(stderr, "%s\n", saved.error().message.c_str());
    return 1;
  }
  std::printf("%s: %d joints, %d frames at %g fps (%.3f s)\n", output->c_str(),
              selected->joint_count(), selected->frame_count, selected->fps, selected->duration());
  return 0;
}

}  // namespace ks::cli
