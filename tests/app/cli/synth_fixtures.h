#pragma once
// Shared by the graph, synth and export CLI tests: analysed libraries made once per test
// process with `kinesphere-cli analyze` (two CMU clips of one skeleton; a few Bandai clips when
// the shared mocap folder is there), running synth into JSON, and reading a synth JSON back into a
// Composition.

#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/motion/forward_kinematics.h"
#include "core/synthesis/composition.h"
#include "tests/test_support.h"

namespace ks::test {

/// Analyses `inputs` into a temporary .ksa named `name` (once per process) and returns its path.
inline std::string analysed(const std::string& name, const std::vector<std::string>& inputs) {
  const std::string path = temp_path(name);
  if (exists(path)) return path;
  std::vector<std::string> args = {"analyze"};
  args.insert(args.end(), inputs.begin(), inputs.end());
  args.insert(args.end(), {"-o", path});
  const CommandResult r = run_cli(args);
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  return remove_at_exit(path);
}

/// CMU 01_01 and 01_03 (one 31-joint skeleton, 120 fps read at 30).
inline std::string cmu_library() {
  return analysed("synth_cmu.ksa", {cmu_bvh("01_01.bvh"), cmu_bvh("01_03.bvh")});
}

/// The Bandai clips the tests use (relative to the shared mocap folder).
inline std::vector<std::string> bandai_clips() {
  std::vector<std::string> out;
  for (const char* style : {"active", "angry", "childish", "chimpira", "feminine", "giant"})
    out.push_back(shared_mocap(std::string("bandai1/data/dataset-1_bow_") + style + "_001.bvh"));
  return out;
}

/// Six Bandai "bow" clips in six styles (call only when they exist).
inline std::string bandai_library() {
  return analysed("synth_bandai.ksa", bandai_clips());
}

/// The JSON that `kinesphere-cli synth ARGS... -o OUT.json` writes (the run must succeed).
inline nlohmann::json synth_output(const std::vector<std::string>& args) {
  const std::string out = temp_path("synth_out.json");
  std::vector<std::string> all = {"synth"};
  all.insert(all.end(), args.begin(), args.end());
  all.insert(all.end(), {"-o", out});
  const CommandResult r = run_cli(all);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(read_text(out));
  std::filesystem::remove(out);
  return j;
}

/// The composition a synth JSON describes.
inline Composition composition_from_json(const nlohmann::json& j) {
  Composition c;
  for (const nlohmann::json& s : j["segments"])
    c.segments.push_back(
        {s["clip"].get<int32_t>(), s["first"].get<int32_t>(), s["last"].get<int32_t>()});
  for (const nlohmann::json& t : j["transitions"]) {
    CompositionTransition x;
    x.candidate_row = t["candidate_row"];
    x.src_clip = t["src_clip"];
    x.src_frame = t["src_frame"];
    x.dst_clip = t["dst_clip"];
    x.dst_frame = t["dst_frame"];
    x.theta = t["theta"];
    x.x0 = t["x0"];
    x.z0 = t["z0"];
    x.score = t["score"].is_null() ? std::nan("") : t["score"].get<double>();
    c.transitions.push_back(x);
  }
  return c;
}

/// Largest distance between the joint world positions of two clips of equal size, metres.
inline double max_position_error(const Clip& a, const Clip& b) {
  REQUIRE(a.frame_count == b.frame_count);
  REQUIRE(a.joint_count() == b.joint_count());
  const std::vector<Vec3> pa = world_positions(a), pb = world_positions(b);
  double worst = 0;
  for (size_t i = 0; i < pa.size(); ++i) worst = std::max(worst, (pa[i] - pb[i]).norm());
  return worst;
}

}  // namespace ks::test
