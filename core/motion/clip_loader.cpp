#include "core/motion/clip_loader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/motion/resample.h"
#include "core/motion/unit_scale.h"

namespace ks {

Result<LoadedClip> load_clip(const std::string& path, const LoadOptions& options) {
  Result<BvhData> data = read_bvh(path, options.limits);
  if (!data) return data.error();
  LoadedClip out;
  out.source_frames = data->frame_count;
  out.source_fps = data->fps();
  out.channel_count = data->skeleton.channel_count();
  out.warnings = data->warnings;

  Result<JointMap> map = map_joints(data->skeleton, options.overrides);
  if (!map) return Error{path + ": " + map.error().message};
  out.map = *map;

  Clip clip = clip_from_bvh(*data, path);
  const double scale = options.scale > 0 ? options.scale : automatic_scale(clip, out.map);
  scale_clip(clip, scale);
  clip.source_scale = scale;
  if (options.up == UpAxis::z) z_up_to_y_up(clip);
  if (options.fps > 0) {
    const int64_t frames = resampled_frame_count(clip, options.fps);
    if (frames * clip.joint_count() > options.limits.max_samples)
      return Error{path + ": " + std::to_string(frames) + " frames at " +
                   std::to_string(options.fps) + " fps would exceed the limit of " +
                   std::to_string(options.limits.max_samples) + " joint samples"};
    clip = resample(clip, options.fps);
  }
  out.clip = std::move(clip);
  return out;
}

std::vector<std::string> find_bvh_files(const std::vector<std::string>& inputs,
                                        std::vector<std::string>& errors) {
  namespace fs = std::filesystem;
  auto is_bvh = [](const fs::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext == ".bvh";
  };
  std::vector<std::string> out;
  for (const std::string& input : inputs) {
    std::error_code ec;
    if (fs::is_directory(input, ec)) {
      std::vector<std::string> found;
      for (fs::recursive_directory_iterator
               it(input, fs::directory_options::skip_permission_denied, ec),
           end;
           !ec && it != end; it.increment(ec)) {
        if (it->is_regular_file(ec) && is_bvh(it->path())) found.push_back(it->path().string());
      }
      if (ec) errors.push_back(input + ": cannot list folder: " + ec.message());
      std::sort(found.begin(), found.end());
      out.insert(out.end(), found.begin(), found.end());
    } else if (fs::exists(input, ec)) {
      out.push_back(input);
    } else {
      errors.push_back(input + ": no such file or folder");
    }
  }
  return out;
}

}  // namespace ks
