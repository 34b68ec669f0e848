// kinesphere-cli info: what Kinesphere reads from each BVH file (skeleton, frames, frame rate,
// channels, unit scale, canonical joint map). Folders are searched recursively.

#include "app/cli/info_command.h"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "app/cli/args.h"
#include "app/cli/command_table.h"
#include "core/motion/bvh.h"
#include "core/motion/clip_loader.h"
#include "core/motion/unit_scale.h"

namespace ks::cli {

namespace {

constexpr const char* kInfoName = "info";

// What one file holds, as read with the options' scale and joint map corrections.
FileInfo read_file_info(const InfoOptions& o, const std::string& path) {
  FileInfo info;
  info.path = path;
  Result<BvhData> data = read_bvh(path);
  if (!data) {
    info.problems.push_back(data.error().message);
    info.failed = true;
    return info;
  }
  info.readable = true;
  for (const std::string& w : data->warnings) info.problems.push_back("warning: " + w);
  const Skeleton& skeleton = data->skeleton;
  Result<JointMap> mapped = map_joints(skeleton, o.overrides);
  const JointMap map = mapped ? *mapped : guess_joint_map(skeleton, o.overrides);
  if (!mapped) {
    info.problems.push_back(path + ": " + mapped.error().message);
    info.failed = true;
  }
  info.joints = skeleton.joints.size();
  info.frames = data->frame_count;
  info.declared_frames = data->declared_frames;
  info.fps = data->fps();
  info.channels = skeleton.channel_count();
  info.scale = o.scale > 0 ? o.scale : automatic_scale(clip_from_bvh(*data, path), map);
  for (int r = 0; r < kRoleCount; ++r) {
    const int j = map.joint[r];
    info.roles.push_back(j >= 0 ? std::optional(skeleton.joints[j].name) : std::nullopt);
  }
  info.warnings = data->warnings;
  return info;
}

nlohmann::ordered_json file_json(const FileInfo& f) {
  nlohmann::ordered_json roles = nlohmann::ordered_json::object();
  for (int r = 0; r < kRoleCount; ++r) {
    roles[role_name(static_cast<Role>(r))] =
        f.roles[r] ? nlohmann::ordered_json(*f.roles[r]) : nullptr;
  }
  nlohmann::ordered_json file = {{"path", f.path},  {"joints", f.joints},     {"frames", f.frames},
                                 {"fps", f.fps},    {"channels", f.channels}, {"scale", f.scale},
                                 {"mapping", roles}};
  if (!f.warnings.empty()) file["warnings"] = f.warnings;
  return file;
}

void print_file_text(const FileInfo& f) {
  std::printf("%s\n  joints %zu, frames %d (header %d), %.3f fps, %d channels, %.6g m per unit\n",
              f.path.c_str(), f.joints, f.frames, f.declared_frames, f.fps, f.channels, f.scale);
  for (int r = 0; r < kRoleCount; ++r) {
    std::printf("  %-10s %s\n", role_name(static_cast<Role>(r)),
                f.roles[r] ? f.roles[r]->c_str() : "(not found)");
  }
}

}  // namespace

int InfoReport::exit_code() const {
  if (!missing.empty()) return 1;
  for (const FileInfo& f : files) {
    if (f.failed) return 1;
  }
  return 0;
}

Outcome<InfoOptions> parse_info_options(const Args& args) {
  Result<ParsedArgs> parsed = read_args(args, {"--json"}, {"--scale", "--joint-map"});
  if (!parsed) return usage_failure(kInfoName, parsed.error().message);
  if (parsed->positional.empty()) {
    return usage_failure(kInfoName,
                         std::string("no input files (usage: ") + command_usage(kInfoName) + ")");
  }
  InfoOptions o;
  o.inputs = parsed->positional;
  o.json = parsed->has("--json");
  if (auto s = parsed->get("--scale")) {
    Result<double> scale = read_number("--scale", *s);
    if (!scale) return usage_failure(kInfoName, scale.error().message);
    if (*scale <= 0) return usage_failure(kInfoName, "--scale must be positive");
    o.scale = *scale;
  }
  if (auto m = parsed->get("--joint-map")) {
    Result<JointMapOverrides> read = read_joint_map_overrides(*m);
    if (!read) return file_failure(read.error().message);
    o.overrides = std::move(*read);
  }
  return o;
}

InfoReport run_info(const InfoOptions& o) {
  InfoReport report;
  for (const std::string& path : find_bvh_files(o.inputs, report.missing)) {
    report.files.push_back(read_file_info(o, path));
  }
  return report;
}

void print_info(const InfoOptions& o, const InfoReport& report) {
  for (const std::string& m : report.missing) std::fprintf(stderr, "%s\n", m.c_str());
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  for (const FileInfo& f : report.files) {
    for (const std::string& p : f.problems) std::fprintf(stderr, "%s\n", p.c_str());
    if (!f.readable) continue;
    if (o.json) {
      files.push_back(file_json(f));
    } else {
      print_file_text(f);
    }
  }
  if (o.json) {
    std::printf("%s\n", nlohmann::ordered_json({{"files", files}})
                            .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)
                            .c_str());
  }
}

int info_command(const Args& args) {
  Outcome<InfoOptions> options = parse_info_options(args);
  if (const Failure* f = std::get_if<Failure>(&options)) return report_failure(*f);
  const InfoReport report = run_info(std::get<InfoOptions>(options));
  print_info(std::get<InfoOptions>(options), report);
  return report.exit_code();
}

}  // namespace ks::cli
