// kinesphere-cli info: what Kinesphere reads from each BVH file (skeleton, frames, frame rate,
// channels, unit scale, canonical joint map). Folders are searched recursively.

#include <cstdio>

#include <nlohmann/json.hpp>

#include "app/cli/args.h"
#include "app/cli/command_steps.h"
#include "app/cli/command_table.h"
#include "core/motion/bvh.h"
#include "core/motion/clip_loader.h"
#include "core/motion/joint_map.h"
#include "core/motion/unit_scale.h"

namespace ks::cli {

int info_command(const Args& args) {
  auto parsed = parse_args("info", args, {"--json"}, {"--scale", "--joint-map"});
  if (!parsed) return 2;
  if (parsed->positional.empty()) {
    return report_failure(usage_failure(
        "info", std::string("no input files (usage: ") + command_usage("info") + ")"));
  }
  double scale_override = 0;
  if (auto s = parsed->get("--scale")) {
    if (!parse_number("info", "--scale", *s, scale_override)) return 2;
    if (scale_override <= 0) {
      std::fprintf(stderr, "kinesphere-cli info: --scale must be positive\n");
      return 2;
    }
  }
  JointMapOverrides overrides;
  if (auto m = parsed->get("--joint-map")) {
    auto read = read_joint_map_overrides(*m);
    if (!read) {
      std::fprintf(stderr, "%s\n", read.error().message.c_str());
      return 1;
    }
    overrides = *read;
  }

  const bool json = parsed->has("--json");
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  int status = 0;
  std::vector<std::string> missing;
  const std::vector<std::string> paths = find_bvh_files(parsed->positional, missing);
  for (const std::string& m : missing) std::fprintf(stderr, "%s\n", m.c_str());
  if (!missing.empty()) status = 1;
  for (const std::string& path : paths) {
    Result<BvhData> data = read_bvh(path);
    if (!data) {
      std::fprintf(stderr, "%s\n", data.error().message.c_str());
      status = 1;
      continue;
    }
    for (const std::string& w : data->warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    const Skeleton& skeleton = data->skeleton;
    Result<JointMap> mapped = map_joints(skeleton, overrides);
    JointMap map = mapped ? *mapped : guess_joint_map(skeleton, overrides);
    if (!mapped) {
      std::fprintf(stderr, "%s: %s\n", path.c_str(), mapped.error().message.c_str());
      status = 1;
    }
    const double scale =
        scale_override > 0 ? scale_override : automatic_scale(clip_from_bvh(*data, path), map);
    const double fps = data->fps();

    nlohmann::ordered_json roles = nlohmann::ordered_json::object();
    for (int r = 0; r < kRoleCount; ++r) {
      const int j = map.joint[r];
      roles[role_name(static_cast<Role>(r))] =
          j >= 0 ? nlohmann::ordered_json(skeleton.joints[j].name) : nullptr;
    }
    nlohmann::ordered_json file = {
        {"path", path},    {"joints", skeleton.joints.size()},     {"frames", data->frame_count},
        {"fps", fps},      {"channels", skeleton.channel_count()}, {"scale", scale},
        {"mapping", roles}};
    if (!data->warnings.empty()) file["warnings"] = data->warnings;
    if (json) {
      files.push_back(std::move(file));
      continue;
    }
    std::printf("%s\n  joints %zu, frames %d (header %d), %.3f fps, %d channels, %.6g m per unit\n",
                path.c_str(), skeleton.joints.size(), data->frame_count, data->declared_frames, fps,
                skeleton.channel_count(), scale);
    for (int r = 0; r < kRoleCount; ++r) {
      const int j = map.joint[r];
      std::printf("  %-10s %s\n", role_name(static_cast<Role>(r)),
                  j >= 0 ? skeleton.joints[j].name.c_str() : "(not found)");
    }
  }
  if (json)
    std::printf("%s\n", nlohmann::ordered_json({{"files", files}})
                            .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)
                            .c_str());
  return status;
}

}  // namespace ks::cli
