#include "core/io/plan_file.h"

#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/base/atomic_file.h"
#include "core/base/read_file.h"
#include "core/io/json_fields.h"

namespace ks {

namespace fs = std::filesystem;
using json = nlohmann::json;
using ordered_json = nlohmann::ordered_json;

namespace {

// The longest plan duration a file may state: 3·10⁸ frames at 30 fps, so that every frame count
// stays within 32 bits. The dance's own limit (a day) is checked when the plan is resolved.
constexpr double kMaxPlanSeconds = 1e7;
constexpr int64_t kMaxPlanFrame = std::numeric_limits<int32_t>::max();
constexpr int64_t kMaxBlendFrames = 60;

// Stores a checked read's value in `out`, or passes its error on.
template <class T, class Out>
Status assign(Result<T> r, Out& out) {
  if (!r) return r.error();
  out = std::move(*r);
  return Ok{};
}

// A non-empty string: a clip name, an example path or a glob.
Result<std::string> read_name(const json& j, const std::string& ptr, const char* what) {
  Result<std::string> s = read_json_string(j, ptr);
  if (s && s->empty()) return field_error(ptr, std::string("expected ") + what + ", got \"\"");
  return s;
}

// An integer frame (or cut) in [lo, 2³¹ − 1].
Result<int32_t> read_frame(const json& j, const std::string& ptr, int64_t lo) {
  Result<int64_t> v = read_json_integer(j, ptr, lo, kMaxPlanFrame);
  if (!v) return v.error();
  return static_cast<int32_t>(*v);
}

Status read_version(const json& root) {
  if (!root.contains("version")) return Ok{};
  Result<int64_t> v =
      read_json_integer(root["version"], "/version", 1, std::numeric_limits<int32_t>::max());
  if (!v) return v.error();
  if (*v > kPlanFormatVersion) {
    return field_error("/version", "format version " + std::to_string(*v) +
                                       " is newer than this Kinesphere reads (" +
                                       std::to_string(kPlanFormatVersion) + "); update Kinesphere");
  }
  return Ok{};
}

Status read_duration(const json& root, PlanSpec& p) {
  if (root.contains("seconds") && root.contains("transitions")) {
    return field_error("/transitions", "give seconds or transitions, not both");
  }
  if (root.contains("seconds")) {
    Result<double> seconds = read_json_positive(root["seconds"], "/seconds", kMaxPlanSeconds);
    if (!seconds) return seconds.error();
    p.seconds = *seconds;
  }
  if (root.contains("transitions")) {
    return assign(read_frame(root["transitions"], "/transitions", 0), p.transitions);
  }
  return Ok{};
}

Status read_start(const json& j, PlanSpec& p) {
  if (Status s = check_json_object(j, "/start", {"clip", "frame"}); !s) return s;
  if (!j.contains("clip")) return field_error("/start/clip", "missing");
  PlanStartSpec start;
  if (Status s = assign(read_name(j["clip"], "/start/clip", "a clip name"), start.clip); !s) {
    return s;
  }
  if (j.contains("frame")) {
    if (Status s = assign(read_frame(j["frame"], "/start/frame", 0), start.frame); !s) return s;
  }
  p.start = std::move(start);
  return Ok{};
}

Result<PlanTargetSpec> read_target(const json& j, const std::string& ptr) {
  if (Status s = check_json_object(j, ptr, {"clip", "example", "own", "seconds"}); !s) {
    return s.error();
  }
  const int sources = static_cast<int>(j.contains("clip")) +
                      static_cast<int>(j.contains("example")) + static_cast<int>(j.contains("own"));
  if (sources == 0) return field_error(ptr, "needs one of clip, example and own");
  if (sources > 1) return field_error(ptr, "give one of clip, example and own, not several");
  PlanTargetSpec t;
  if (j.contains("clip")) {
    t.kind = PlanTargetKind::clip;
    const std::string cp = json_child(ptr, "clip");
    if (Status s = assign(read_name(j["clip"], cp, "a clip name"), t.source); !s) {
      return s.error();
    }
  } else if (j.contains("example")) {
    t.kind = PlanTargetKind::example;
    const std::string ep = json_child(ptr, "example");
    if (Status s = assign(read_name(j["example"], ep, "a BVH file's path"), t.source); !s) {
      return s.error();
    }
  } else if (j["own"] != json(true)) {
    return field_error(json_child(ptr, "own"), "expected true, got " + j["own"].dump());
  }
  const std::string sp = json_child(ptr, "seconds");
  if (!j.contains("seconds"))
    return field_error(sp, "missing (every schedule entry needs seconds)");
  if (Status s = assign(read_json_positive(j["seconds"], sp, kMaxPlanSeconds), t.seconds); !s) {
    return s.error();
  }
  return t;
}

// An array whose elements `read` turns into values of `out`.
template <class T, class Read>
Status read_array(const json& j, const std::string& ptr, std::vector<T>& out, Read read) {
  if (Status s = check_json_array(j, ptr); !s) return s;
  for (size_t k = 0; k < j.size(); ++k) {
    Result<T> v = read(j[k], json_child(ptr, k));
    if (!v) return v.error();
    out.push_back(std::move(*v));
  }
  return Ok{};
}

Result<PlanMustSpec> read_must(const json& j, const std::string& ptr) {
  if (Status s = check_json_object(j, ptr, {"clip", "from", "to"}); !s) return s.error();
  if (!j.contains("clip")) return field_error(json_child(ptr, "clip"), "missing");
  PlanMustSpec m;
  if (Status s = assign(read_name(j["clip"], json_child(ptr, "clip"), "a clip name"), m.clip); !s) {
    return s.error();
  }
  if (!j.contains("from") && !j.contains("to")) return m;
  for (const char* key : {"from", "to"}) {
    if (!j.contains(key)) {
      return field_error(json_child(ptr, key), "missing (a passage needs both from and to)");
    }
  }
  PlanFrames f;
  if (Status s = assign(read_frame(j["from"], json_child(ptr, "from"), 0), f.from); !s) {
    return s.error();
  }
  if (Status s = assign(read_frame(j["to"], json_child(ptr, "to"), 0), f.to); !s) {
    return s.error();
  }
  if (f.to < f.from) {
    return field_error(
        json_child(ptr, "to"),
        "frame " + std::to_string(f.to) + " is before from (" + std::to_string(f.from) + ")");
  }
  m.frames = f;
  return m;
}

Result<PlanCutBlendSpec> read_cut_blend(const json& j, const std::string& ptr) {
  if (Status s = check_json_object(j, ptr, {"cut", "frames"}); !s) return s.error();
  for (const char* key : {"cut", "frames"}) {
    if (!j.contains(key)) return field_error(json_child(ptr, key), "missing");
  }
  PlanCutBlendSpec b;
  if (Status s = assign(read_frame(j["cut"], json_child(ptr, "cut"), 1), b.cut); !s) {
    return s.error();
  }
  Result<int64_t> frames =
      read_json_integer(j["frames"], json_child(ptr, "frames"), 1, kMaxBlendFrames);
  if (!frames) return frames.error();
  b.frames = static_cast<int>(*frames);
  return b;
}

// Each cut at most once: a second blend for one cut is a contradiction.
Status check_cuts_once(const std::vector<PlanCutBlendSpec>& blends) {
  for (size_t k = 0; k < blends.size(); ++k) {
    for (size_t i = 0; i < k; ++i) {
      if (blends[i].cut == blends[k].cut) {
        return field_error(json_child(json_child("/cut_blends", k), "cut"),
                           "cut " + std::to_string(blends[k].cut) + " is already given at " +
                               json_child("/cut_blends", i));
      }
    }
  }
  return Ok{};
}

// The settings of the dance as a whole: version, duration, seed, policy, start, blend.
Status read_settings(const json& root, PlanSpec& p) {
  if (Status s = read_version(root); !s) return s;
  if (Status s = read_duration(root, p); !s) return s;
  if (root.contains("seed")) {
    if (Status s = assign(read_json_unsigned(root["seed"], "/seed"), p.seed); !s) return s;
  }
  if (root.contains("policy")) {
    Result<std::string> name = read_json_string(root["policy"], "/policy");
    if (!name) return name.error();
    Result<PolicyKind> kind = parse_policy(*name);
    if (!kind) return field_error("/policy", kind.error().message);
    p.policy = *kind;
  }
  if (root.contains("start")) {
    if (Status s = read_start(root["start"], p); !s) return s;
  }
  if (root.contains("blend")) {
    Result<int64_t> b = read_json_integer(root["blend"], "/blend", 1, kMaxBlendFrames);
    if (!b) return b.error();
    p.blend = static_cast<int>(*b);
  }
  return Ok{};
}

Status read_lists(const json& root, PlanSpec& p) {
  auto member = [&](const char* key, auto& out, auto read) -> Status {
    if (!root.contains(key)) return Ok{};
    return read_array(root[key], std::string("/") + key, out, read);
  };
  auto glob = [](const json& j, const std::string& ptr) { return read_name(j, ptr, "a glob"); };
  if (Status s = member("schedule", p.schedule, read_target); !s) return s;
  if (Status s = member("include", p.include, glob); !s) return s;
  if (Status s = member("exclude", p.exclude, glob); !s) return s;
  if (Status s = member("must", p.must, read_must); !s) return s;
  if (Status s = member("cut_blends", p.cut_blends, read_cut_blend); !s) return s;
  return check_cuts_once(p.cut_blends);
}

Status read_plan(const json& root, PlanSpec& p) {
  if (Status s =
          check_json_object(root, "",
                            {"version", "seconds", "transitions", "seed", "policy", "start",
                             "schedule", "include", "exclude", "must", "blend", "cut_blends"});
      !s) {
    return s;
  }
  if (Status s = read_settings(root, p); !s) return s;
  return read_lists(root, p);
}

ordered_json target_json(const PlanTargetSpec& t) {
  ordered_json j = ordered_json::object();
  switch (t.kind) {
    case PlanTargetKind::clip:
      j["clip"] = t.source;
      break;
    case PlanTargetKind::example:
      j["example"] = t.source;
      break;
    case PlanTargetKind::own:
      j["own"] = true;
      break;
  }
  j["seconds"] = t.seconds;
  return j;
}

ordered_json plan_json(const PlanSpec& p) {
  ordered_json j = {{"version", kPlanFormatVersion}};
  if (p.seconds) j["seconds"] = *p.seconds;
  if (p.transitions) j["transitions"] = *p.transitions;
  if (p.seed) j["seed"] = *p.seed;
  if (p.policy) j["policy"] = policy_name(*p.policy);
  if (p.start) {
    j["start"] = {{"clip", p.start->clip}};
    if (p.start->frame) j["start"]["frame"] = *p.start->frame;
  }
  for (const PlanTargetSpec& t : p.schedule) j["schedule"].push_back(target_json(t));
  for (const std::string& g : p.include) j["include"].push_back(g);
  for (const std::string& g : p.exclude) j["exclude"].push_back(g);
  for (const PlanMustSpec& m : p.must) {
    ordered_json e = {{"clip", m.clip}};
    if (m.frames) {
      e["from"] = m.frames->from;
      e["to"] = m.frames->to;
    }
    j["must"].push_back(std::move(e));
  }
  if (p.blend) j["blend"] = *p.blend;
  for (const PlanCutBlendSpec& b : p.cut_blends) {
    j["cut_blends"].push_back({{"cut", b.cut}, {"frames", b.frames}});
  }
  return j;
}

fs::path plan_folder(const std::string& path) {
  return fs::absolute(fs::path(path)).lexically_normal().parent_path();
}

}  // namespace

std::string plan_example_path(const PlanSpec& plan, const PlanTargetSpec& target) {
  const fs::path p(target.source);
  if (p.is_absolute() || plan.path.empty()) return target.source;
  return (plan_folder(plan.path) / p).lexically_normal().string();
}

std::string plan_name(const PlanSpec& plan) {
  return plan.path.empty() ? "plan" : plan.path;
}

Result<PlanSpec> parse_plan(const std::string& text, const std::string& path) {
  PlanSpec p;
  p.path = path;
  Result<json> root = parse_checked_json(text);
  if (!root) return Error{plan_name(p) + ": " + root.error().message};
  if (Status s = read_plan(*root, p); !s) return Error{plan_name(p) + ": " + s.error().message};
  return p;
}

Result<PlanSpec> read_plan_file(const std::string& path) {
  constexpr std::uintmax_t kMaxPlanBytes = 16u << 20;
  Result<std::string> text = read_file(path, kMaxPlanBytes);
  if (!text) return text.error();
  return parse_plan(*text, path);
}

Status validate_plan(const PlanSpec& plan) {
  Result<std::string> text = encode_plan(plan);
  if (!text) return text.error();
  return Ok{};
}

Result<std::string> encode_plan(const PlanSpec& plan) {
  std::string text = plan_json(plan).dump(2) + "\n";
  // The same checks as reading, so a file this writes always reads back.
  Result<PlanSpec> back = parse_plan(text, plan.path);
  if (!back) return back.error();
  return text;
}

Status save_plan(const PlanSpec& plan, const std::string& path) {
  PlanSpec saved = plan;
  saved.path = path;
  if (plan.path.empty() || plan_folder(plan.path) != plan_folder(path)) {
    for (PlanTargetSpec& t : saved.schedule) {
      if (t.kind == PlanTargetKind::example) {
        t.source = fs::absolute(plan_example_path(plan, t)).lexically_normal().string();
      }
    }
  }
  Result<std::string> text = encode_plan(saved);
  if (!text) return text.error();
  return write_file_atomically(path, *text);
}

}  // namespace ks
