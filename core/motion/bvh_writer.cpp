// BVH writing: the clip's skeleton, each joint with the channels it needs to reproduce the
// motion exactly (positions only where the translation moves, rotations in the joint's order).

#include <charconv>
#include <cmath>

#include "core/base/atomic_file.h"
#include "core/motion/bvh.h"
#include "core/motion/euler.h"

namespace ks {

namespace {

void append_number(std::string& out, double v, int decimals) {
  char buf[512];  // fixed notation of the largest double needs 309 digits
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;  // no "-0.000000"
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  out.append(buf, ec == std::errc() ? end : buf);
}

// How one joint is written.
struct JointLayout {
  bool positions = false;  // Xposition Yposition Zposition
  bool rotations = false;  // three rotation channels in `axes` order
  std::array<int, 3> axes{2, 0, 1};
};

std::vector<JointLayout> layout(const Clip& clip) {
  const int joints = clip.joint_count();
  std::vector<JointLayout> out(joints);
  for (int j = 0; j < joints; ++j) {
    const Joint& joint = clip.skeleton.joints[j];
    JointLayout& l = out[j];
    std::array<int, 3> axes{};
    int n = 0;
    for (Channel c : joint.channels)
      if (is_rotation(c) && n < 3) axes[n++] = channel_axis(c);
    if (n == 3) l.axes = axes;
    l.positions = j == 0;
    l.rotations = j == 0 || n > 0;
    for (int f = 0; f < clip.frame_count && !(l.positions && l.rotations); ++f) {
      if (!clip.translation(f, j).isApprox(clip.translation(0, j), 1e-12) ||
          (clip.translation(f, j) - joint.offset).norm() > 1e-9)
        l.positions = true;
      if (clip.rotation(f, j).angularDistance(Quat::Identity()) > 1e-12) l.rotations = true;
    }
  }
  return out;
}

void write_hierarchy(std::string& out, const Clip& clip, const std::vector<JointLayout>& lay,
                     double scale) {
  const auto& joints = clip.skeleton.joints;
  const int n = static_cast<int>(joints.size());
  auto indent = [&](int depth) { out.append(static_cast<size_t>(depth), '\t'); };
  auto offset = [&](const Vec3& v) {
    out += "OFFSET";
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      append_number(out, v[k] * scale, 6);
    }
    out += '\n';
  };
  out += "HIERARCHY\n";
  const std::vector<int> order = clip.skeleton.depth_first_order();
  std::vector<int> depth(n, 0);
  for (int k = 0; k < n; ++k) {
    const int j = order[k];
    const Joint& joint = joints[j];
    depth[j] = joint.parent < 0 ? 0 : depth[joint.parent] + 1;
    indent(depth[j]);
    out += (j == 0 ? "ROOT " : "JOINT ") + joint.name + "\n";
    indent(depth[j]);
    out += "{\n";
    indent(depth[j] + 1);
    offset(joint.offset);
    const JointLayout& l = lay[j];
    int count = (l.positions ? 3 : 0) + (l.rotations ? 3 : 0);
    indent(depth[j] + 1);
    out += "CHANNELS " + std::to_string(count);
    if (l.positions) out += " Xposition Yposition Zposition";
    if (l.rotations)
      for (int a : l.axes) out += std::string(" ") + "XYZ"[a] + "rotation";
    out += '\n';
    if (joint.end_site) {
      indent(depth[j] + 1);
      out += "End Site\n";
      indent(depth[j] + 1);
      out += "{\n";
      indent(depth[j] + 2);
      offset(*joint.end_site);
      indent(depth[j] + 1);
      out += "}\n";
    }
    // Close this joint and every ancestor whose subtree ends here: the next joint in depth-first
    // order says how many scopes end.
    const int next_depth = k + 1 < n ? depth[joints[order[k + 1]].parent] + 1 : 0;
    for (int d = depth[j]; d >= next_depth; --d) {
      indent(d);
      out += "}\n";
    }
  }
}

}  // namespace

Result<std::string> write_bvh(const Clip& clip, const BvhWriteOptions& options) {
  if (Status valid = validate_skeleton(clip.skeleton); !valid)
    return Error{"cannot write BVH: " + valid.error().message};
  if (!(options.units_per_metre > 0))
    return Error{"cannot write BVH: units per metre must be positive"};
  const double scale = options.units_per_metre;
  const std::vector<int> order = clip.skeleton.depth_first_order();
  const std::vector<JointLayout> lay = layout(clip);
  std::string out;
  write_hierarchy(out, clip, lay, scale);
  out += "MOTION\nFrames: " + std::to_string(clip.frame_count) + "\nFrame Time: ";
  append_number(out, 1.0 / clip.fps, 9);
  out += '\n';
  const int joints = clip.joint_count();
  std::vector<std::optional<std::array<double, 3>>> previous(joints);
  for (int f = 0; f < clip.frame_count; ++f) {
    bool first = true;
    for (const int j : order) {
      const JointLayout& l = lay[j];
      if (l.positions) {
        const Vec3& t = clip.translation(f, j);
        for (int k = 0; k < 3; ++k) {
          if (!first) out += ' ';
          first = false;
          append_number(out, t[k] * scale, 6);
        }
      }
      if (l.rotations) {
        previous[j] = quat_to_euler(clip.rotation(f, j), l.axes, previous[j]);
        for (double a : *previous[j]) {
          if (!first) out += ' ';
          first = false;
          append_number(out, a, 6);
        }
      }
    }
    out += '\n';
  }
  return out;
}

Status save_bvh(const Clip& clip, const std::string& path, const BvhWriteOptions& options) {
  Result<std::string> text = write_bvh(clip, options);
  if (!text) return Error{path + ": " + text.error().message};
  return write_file_atomically(path, *text);
}

}  // namespace ks
