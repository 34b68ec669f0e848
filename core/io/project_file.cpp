#include "core/io/project_file.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "core/base/atomic_file.h"
#include "core/base/read_file.h"
#include "core/io/json_fields.h"
#include "core/io/project_view.h"
#include "core/io/transition_json.h"

namespace ks {

namespace fs = std::filesystem;
using json = nlohmann::json;
using ordered_json = nlohmann::ordered_json;

const ProjectComposition* Project::find(const std::string& name) const {
  for (const ProjectComposition& c : compositions)
    if (c.name == name) return &c;
  return nullptr;
}

ProjectComposition* Project::find(const std::string& name) {
  for (ProjectComposition& c : compositions)
    if (c.name == name) return &c;
  return nullptr;
}

namespace {

constexpr const char* kFormatName = "kinesphere-project";

// A field that failed validation, as "POINTER: what" (core/io/json_fields). Thrown only inside
// this file and turned into an Error by the entry points.
struct FieldError {
  FieldError(const std::string& pointer, const std::string& what)
      : message(field_error(pointer, what).message) {}
  explicit FieldError(Error e) : message(std::move(e.message)) {}
  std::string message;
};

// The value of a checked read, or the FieldError it failed with.
template <class T>
T checked(Result<T> r) {
  if (!r) throw FieldError(r.error());
  return std::move(*r);
}

// Short names for the pointer helpers.
std::string child(const std::string& pointer, const std::string& key) {
  return json_child(pointer, key);
}

std::string child(const std::string& pointer, size_t index) {
  return json_child(pointer, index);
}

// ---- Reading ----------------------------------------------------------------------------------

void require_object(const json& j, const std::string& ptr, const std::set<std::string>& keys) {
  checked(check_json_object(j, ptr, keys));
}

const json& require_array(const json& j, const std::string& ptr) {
  checked(check_json_array(j, ptr));
  return j;
}

double read_number(const json& j, const std::string& ptr, double lo, double hi) {
  return checked(read_json_number(j, ptr, lo, hi));
}

int64_t read_integer(const json& j, const std::string& ptr, int64_t lo, int64_t hi) {
  return checked(read_json_integer(j, ptr, lo, hi));
}

std::string read_string(const json& j, const std::string& ptr) {
  return checked(read_json_string(j, ptr));
}

bool read_bool(const json& j, const std::string& ptr) {
  if (!j.is_boolean())
    throw FieldError{ptr, std::string("expected true or false, got ") + json_type_name(j)};
  return j.get<bool>();
}

std::string resolve(const std::string& stored, const fs::path& folder) {
  const fs::path p(stored);
  return (p.is_absolute() ? p : folder / p).lexically_normal().string();
}

// A path a project stores, resolved; a relative one leading out of `folder` is noted in
// `outside` as "POINTER: STORED leads out of the project's folder, to RESOLVED".
std::string resolve_noting(const std::string& stored, const fs::path& folder,
                           const std::string& ptr, std::vector<std::string>& outside) {
  const std::string resolved = resolve(stored, folder);
  if (fs::path(stored).is_relative()) {
    const fs::path rel = fs::path(resolved).lexically_relative(folder);
    if (rel.empty() || *rel.begin() == "..")
      outside.push_back(
          field_error(ptr, stored + " leads out of the project's folder, to " + resolved).message);
  }
  return resolved;
}

std::string read_path(const json& j, const std::string& ptr, const fs::path& folder,
                      std::vector<std::string>& outside) {
  const std::string s = read_string(j, ptr);
  if (s.empty()) throw FieldError{ptr, "expected a path, got an empty string"};
  return resolve_noting(s, folder, ptr, outside);
}

// Clip indices are checked against the analysis when a dance is used; here every clip is
// taken as long enough, so validate_composition checks the structure alone.
void check_structure(const Composition& c, const std::string& ptr) {
  int32_t clips = 0;
  for (const CompositionSegment& s : c.segments) clips = std::max(clips, s.clip + 1);
  const std::vector<int32_t> counts(clips, std::numeric_limits<int32_t>::max());
  if (Status s = validate_composition(c, counts); !s) throw FieldError{ptr, s.error().message};
}

Composition read_composition(const json& j, const std::string& ptr) {
  require_object(j, ptr, {"segments", "transitions"});
  Composition c;
  constexpr int64_t kMaxIndex = std::numeric_limits<int32_t>::max();
  if (j.contains("segments")) {
    const std::string sp = child(ptr, "segments");
    const json& a = require_array(j["segments"], sp);
    for (size_t k = 0; k < a.size(); ++k) {
      const std::string p = child(sp, k);
      require_object(a[k], p, {"clip", "first", "last"});
      for (const char* key : {"clip", "first", "last"})
        if (!a[k].contains(key)) throw FieldError{child(p, key), "missing"};
      CompositionSegment s;
      s.clip = static_cast<int32_t>(read_integer(a[k]["clip"], child(p, "clip"), 0, kMaxIndex));
      s.first = static_cast<int32_t>(read_integer(a[k]["first"], child(p, "first"), 0, kMaxIndex));
      s.last = static_cast<int32_t>(read_integer(a[k]["last"], child(p, "last"), 0, kMaxIndex));
      if (s.last < s.first) throw FieldError{child(p, "last"), "is before /first"};
      c.segments.push_back(s);
    }
  }
  if (j.contains("transitions")) {
    const std::string tp = child(ptr, "transitions");
    const json& a = require_array(j["transitions"], tp);
    for (size_t k = 0; k < a.size(); ++k) {
      const std::string p = child(tp, k);
      require_object(a[k], p,
                     {"candidate_row", "src_clip", "src_frame", "dst_clip", "dst_frame", "theta",
                      "x0", "z0", "score"});
      for (const char* key : {"src_clip", "src_frame", "dst_clip", "dst_frame"})
        if (!a[k].contains(key)) throw FieldError{child(p, key), "missing"};
      const json& t = a[k];
      CompositionTransition x;
      if (t.contains("candidate_row"))
        x.candidate_row = read_integer(t["candidate_row"], child(p, "candidate_row"), -1,
                                       std::numeric_limits<int64_t>::max());
      x.src_clip =
          static_cast<int32_t>(read_integer(t["src_clip"], child(p, "src_clip"), 0, kMaxIndex));
      x.src_frame =
          static_cast<int32_t>(read_integer(t["src_frame"], child(p, "src_frame"), 0, kMaxIndex));
      x.dst_clip =
          static_cast<int32_t>(read_integer(t["dst_clip"], child(p, "dst_clip"), 0, kMaxIndex));
      x.dst_frame =
          static_cast<int32_t>(read_integer(t["dst_frame"], child(p, "dst_frame"), -1, kMaxIndex));
      constexpr double kBig = 1e9;
      if (t.contains("theta")) x.theta = read_number(t["theta"], child(p, "theta"), -kBig, kBig);
      if (t.contains("x0")) x.x0 = read_number(t["x0"], child(p, "x0"), -kBig, kBig);
      if (t.contains("z0")) x.z0 = read_number(t["z0"], child(p, "z0"), -kBig, kBig);
      x.score = std::numeric_limits<double>::quiet_NaN();  // null or absent: unknown
      if (t.contains("score") && !t["score"].is_null())
        x.score = read_number(t["score"], child(p, "score"), -kBig, kBig);
      c.transitions.push_back(x);
    }
  }
  check_structure(c, ptr);
  return c;
}

std::vector<Composition> read_snapshots(const json& j, const std::string& ptr) {
  std::vector<Composition> out;
  const json& a = require_array(j, ptr);
  for (size_t k = 0; k < a.size(); ++k) out.push_back(read_composition(a[k], child(ptr, k)));
  return out;
}

GraphParams read_graph(const json& j, const std::string& ptr) {
  require_object(j, ptr, {"method", "t_mg", "posture_norm", "t_lma", "weights"});
  GraphParams g;
  if (j.contains("method")) {
    Result<GraphMethod> m = parse_graph_method(read_string(j["method"], child(ptr, "method")));
    if (!m) throw FieldError{child(ptr, "method"), m.error().message};
    g.method = *m;
  }
  if (j.contains("t_mg")) g.t_mg = read_number(j["t_mg"], child(ptr, "t_mg"), 0, 1);
  if (j.contains("posture_norm")) {
    const std::string np = child(ptr, "posture_norm");
    Result<PostureNormalisation> n =
        parse_posture_normalisation(read_string(j["posture_norm"], np));
    if (!n) throw FieldError{np, n.error().message};
    g.posture_norm = *n;
  }
  if (j.contains("t_lma")) g.t_lma = read_number(j["t_lma"], child(ptr, "t_lma"), 0, 1);
  if (j.contains("weights")) {
    const std::string wp = child(ptr, "weights");
    const json& w = j["weights"];
    require_object(w, wp, {"body", "effort", "shape", "space"});
    constexpr double kMax = std::numeric_limits<double>::max();
    if (w.contains("body"))
      g.weights[StyleComponent::body] = read_number(w["body"], child(wp, "body"), 0, kMax);
    if (w.contains("effort"))
      g.weights[StyleComponent::effort] = read_number(w["effort"], child(wp, "effort"), 0, kMax);
    if (w.contains("shape"))
      g.weights[StyleComponent::shape] = read_number(w["shape"], child(wp, "shape"), 0, kMax);
    if (w.contains("space"))
      g.weights[StyleComponent::space] = read_number(w["space"], child(wp, "space"), 0, kMax);
  }
  if (Status s = validate_graph_ranges(g); !s) throw FieldError{ptr, s.error().message};
  return g;
}

PolicyOptions read_policy(const json& j, const std::string& ptr) {
  require_object(j, ptr,
                 {"kind", "seed", "min_interval", "max_interval", "avoid_recent", "lookahead",
                  "beam_width", "start_clip", "start_frame", "min_segment", "example"});
  PolicyOptions o;
  if (j.contains("kind")) {
    Result<PolicyKind> k = parse_policy(read_string(j["kind"], child(ptr, "kind")));
    if (!k) throw FieldError{child(ptr, "kind"), k.error().message};
    o.kind = *k;
  }
  if (j.contains("seed")) {
    o.seed = checked(read_json_unsigned(j["seed"], child(ptr, "seed")));
  }
  constexpr int64_t kMaxInt = std::numeric_limits<int>::max();
  auto integer = [&](const char* key, int64_t lo, auto& field) {
    if (j.contains(key))
      field = static_cast<std::decay_t<decltype(field)>>(
          read_integer(j[key], child(ptr, key), lo, kMaxInt));
  };
  integer("min_interval", 1, o.min_interval);
  integer("max_interval", 1, o.max_interval);
  integer("avoid_recent", 0, o.avoid_recent);
  integer("lookahead", 1, o.lookahead);
  integer("beam_width", 1, o.beam_width);
  integer("start_clip", -1, o.start_clip);
  integer("start_frame", -1, o.start_frame);
  integer("min_segment", 1, o.min_segment);  // absent in older projects: the default, 30
  // The guided policies need a guide, which is made when the policy runs, never stored.
  PolicyOptions numbers = o;
  numbers.kind = PolicyKind::highest;
  if (Status s = validate_policy_options(numbers); !s) throw FieldError{ptr, s.error().message};
  return o;
}

BlendOptions read_blend(const json& b) {
  require_object(b, "/blend", {"window", "cuts"});
  BlendOptions o;
  if (b.contains("window"))
    o.window = static_cast<int>(read_integer(b["window"], "/blend/window", 1, 60));
  if (b.contains("cuts")) {
    const json& a = require_array(b["cuts"], "/blend/cuts");
    for (size_t k = 0; k < a.size(); ++k) {
      const std::string p = child("/blend/cuts", k);
      require_object(a[k], p, {"cut", "window"});
      for (const char* key : {"cut", "window"})
        if (!a[k].contains(key)) throw FieldError{child(p, key), "missing"};
      constexpr int64_t kMaxCut = std::numeric_limits<int32_t>::max();
      o.cuts.push_back(
          {static_cast<int32_t>(read_integer(a[k]["cut"], child(p, "cut"), 0, kMaxCut)),
           static_cast<int>(read_integer(a[k]["window"], child(p, "window"), 1, 60))});
    }
  }
  if (Status s = validate_blend_options(o); !s) throw FieldError{"/blend", s.error().message};
  return o;
}

ProjectEvaluation read_evaluation(const json& j, const fs::path& folder,
                                  std::vector<std::string>& outside) {
  require_object(j, "/evaluation", {"distances", "runs", "transitions"});
  ProjectEvaluation e;
  if (j.contains("distances") && !j["distances"].is_null())
    e.distances = read_path(j["distances"], "/evaluation/distances", folder, outside);
  if (j.contains("runs"))
    e.runs = static_cast<int>(read_integer(j["runs"], "/evaluation/runs", 1, 1000));
  if (j.contains("transitions")) {
    e.transitions =
        static_cast<int>(read_integer(j["transitions"], "/evaluation/transitions", 1, 1000000));
  }
  return e;
}

// The plan under "plan" (version 4), read as a plan file is, its examples relative to the
// project's folder.
std::optional<PlanSpec> read_project_plan(const json& root) {
  if (!root.contains("plan") || root["plan"].is_null()) return std::nullopt;
  // Named "plan" in its errors, which become the project's: "p.json: /plan/seed: ...".
  Result<PlanSpec> plan = parse_plan(root["plan"].dump(), "plan");
  if (!plan) {
    const std::string& m = plan.error().message;
    throw FieldError(Error{m.rfind("plan: /", 0) == 0 ? "/plan/" + m.substr(7) : "/plan: " + m});
  }
  plan->path.clear();  // set to the project file's by parse_project
  return plan.value();
}

// Role -> joint name, as under "joint_map".
JointMapOverrides read_joint_picks(const json& m, const std::string& ptr) {
  if (!m.is_object())
    throw FieldError{ptr, std::string("expected an object, got ") + json_type_name(m)};
  JointMapOverrides picks;
  for (const auto& [key, value] : m.items()) {
    Role role;
    if (!parse_role(key, role)) throw FieldError{child(ptr, key), "unknown joint role"};
    const std::string name = read_string(value, child(ptr, key));
    if (name.empty()) throw FieldError{child(ptr, key), "empty joint name"};
    picks.joints[role] = name;
  }
  return picks;
}

// File -> its picks (version 5); the files are paths like the library's.
std::map<std::string, JointMapOverrides> read_joint_fixes(const json& m, const fs::path& folder,
                                                          std::vector<std::string>& outside) {
  if (!m.is_object())
    throw FieldError{"/joint_fixes", std::string("expected an object, got ") + json_type_name(m)};
  std::map<std::string, JointMapOverrides> fixes;
  for (const auto& [key, value] : m.items()) {
    const std::string ptr = child("/joint_fixes", key);
    fixes[read_path(json(key), ptr, folder, outside)] = read_joint_picks(value, ptr);
  }
  return fixes;
}

// The music under "music" (version 5), its track resolved against the project's folder.
std::optional<ProjectMusic> read_music(const json& root, const fs::path& folder,
                                       std::vector<std::string>& outside) {
  if (!root.contains("music") || root["music"].is_null()) return std::nullopt;
  ProjectMusic m = checked(read_project_music(root["music"], "/music"));
  m.track = resolve_noting(m.track, folder, "/music/track", outside);
  return m;
}

Project read_project(const json& root, const fs::path& folder) {
  require_object(root, "",
                 {"format", "version", "library", "analysis", "analysis_options", "joint_map",
                  "joint_fixes", "label_rule", "graph", "policy", "blend", "evaluation",
                  "dance_cuts", "plan", "music", "compositions", "view", "export"});
  if (!root.contains("version")) throw FieldError{"/version", "missing (not a project file?)"};
  const json& v = root["version"];
  if (!v.is_number_integer() || v.get<int64_t>() < 1)
    throw FieldError{"/version", "expected a positive integer, got " + v.dump()};
  if (v.get<int64_t>() > kProjectFormatVersion)
    throw FieldError{"/version",
                     "format version " + v.dump() + " is newer than this Kinesphere reads (" +
                         std::to_string(kProjectFormatVersion) + "); update Kinesphere"};
  if (root.contains("format") && read_string(root["format"], "/format") != kFormatName)
    throw FieldError{"/format", "expected \"" + std::string(kFormatName) + "\""};

  Project p;
  if (root.contains("library")) {
    const json& a = require_array(root["library"], "/library");
    for (size_t k = 0; k < a.size(); ++k)
      p.library.push_back(read_path(a[k], child("/library", k), folder, p.outside_paths));
  }
  if (root.contains("analysis") && !root["analysis"].is_null())
    p.analysis = read_path(root["analysis"], "/analysis", folder, p.outside_paths);
  if (root.contains("analysis_options")) {
    const json& a = root["analysis_options"];
    require_object(a, "/analysis_options", {"mirror"});
    if (a.contains("mirror")) p.mirror = read_bool(a["mirror"], "/analysis_options/mirror");
  }
  if (root.contains("joint_map")) p.joint_map = read_joint_picks(root["joint_map"], "/joint_map");
  if (root.contains("joint_fixes"))
    p.joint_fixes = read_joint_fixes(root["joint_fixes"], folder, p.outside_paths);
  if (root.contains("view")) p.view = checked(read_project_view(root["view"], "/view"));
  if (root.contains("export"))
    p.exporting = checked(read_project_export(root["export"], "/export"));
  if (root.contains("label_rule")) {
    p.label_rule = read_string(root["label_rule"], "/label_rule");
    if (p.label_rule.rfind("csv:", 0) == 0 && p.label_rule.size() > 4)
      p.label_rule =
          "csv:" + resolve_noting(p.label_rule.substr(4), folder, "/label_rule", p.outside_paths);
  }
  if (root.contains("graph")) p.graph = read_graph(root["graph"], "/graph");
  if (root.contains("policy")) {
    p.policy = read_policy(root["policy"], "/policy");
    const json& e = root["policy"].value("example", json());
    if (!e.is_null()) p.example = read_path(e, "/policy/example", folder, p.outside_paths);
  }
  if (root.contains("blend")) p.blend = read_blend(root["blend"]);
  if (root.contains("evaluation"))
    p.evaluation = read_evaluation(root["evaluation"], folder, p.outside_paths);
  if (root.contains("dance_cuts"))
    p.dance_cuts = static_cast<int>(read_integer(root["dance_cuts"], "/dance_cuts", 0, 200));
  p.plan = read_project_plan(root);
  p.music = read_music(root, folder, p.outside_paths);
  if (root.contains("compositions")) {
    const json& a = require_array(root["compositions"], "/compositions");
    for (size_t k = 0; k < a.size(); ++k) {
      const std::string cp = child("/compositions", k);
      require_object(a[k], cp, {"name", "composition", "history", "redo"});
      ProjectComposition c;
      if (!a[k].contains("name")) throw FieldError{child(cp, "name"), "missing"};
      c.name = read_string(a[k]["name"], child(cp, "name"));
      if (c.name.empty()) throw FieldError{child(cp, "name"), "empty name"};
      if (p.find(c.name)) throw FieldError{child(cp, "name"), "duplicate name \"" + c.name + "\""};
      if (a[k].contains("composition"))
        c.composition = read_composition(a[k]["composition"], child(cp, "composition"));
      if (a[k].contains("history"))
        c.history = read_snapshots(a[k]["history"], child(cp, "history"));
      if (a[k].contains("redo")) c.redo = read_snapshots(a[k]["redo"], child(cp, "redo"));
      p.compositions.push_back(std::move(c));
    }
  }
  return p;
}

fs::path folder_of(const std::string& path) {
  return fs::absolute(fs::path(path)).lexically_normal().parent_path();
}

// ---- Writing ----------------------------------------------------------------------------------

// The plan's JSON in a project at `folder`: example paths relative to the plan's own folder are
// made absolute when that is not the project's, so they name the same files.
ordered_json project_plan_json(const std::optional<PlanSpec>& plan, const fs::path& folder) {
  if (!plan) return nullptr;
  PlanSpec copy = *plan;
  const bool moved = plan->path.empty() || folder_of(plan->path) != folder;
  for (PlanTargetSpec& t : copy.schedule) {
    if (t.kind == PlanTargetKind::example && moved) t.source = plan_example_path(*plan, t);
  }
  copy.path = (folder / "plan").string();
  Result<std::string> text = encode_plan(copy);
  if (!text) throw FieldError{"/plan", text.error().message};
  return ordered_json::parse(*text);
}

std::string to_disk(const std::string& path, const fs::path& folder) {
  const fs::path p = fs::absolute(fs::path(path)).lexically_normal();
  const fs::path rel = p.lexically_relative(folder);
  if (!rel.empty() && *rel.begin() != "..") return rel.generic_string();
  return p.generic_string();
}

ordered_json composition_json(const Composition& c) {
  ordered_json segments = ordered_json::array();
  for (const CompositionSegment& s : c.segments)
    segments.push_back({{"clip", s.clip}, {"first", s.first}, {"last", s.last}});
  return {{"segments", std::move(segments)}, {"transitions", transitions_json(c)}};
}

ordered_json blend_json(const BlendOptions& b) {
  ordered_json out = {{"window", b.window}};
  for (const CutBlend& c : b.cuts) out["cuts"].push_back({{"cut", c.cut}, {"window", c.window}});
  return out;
}

ordered_json joint_picks_json(const JointMapOverrides& picks) {
  ordered_json out = ordered_json::object();
  for (const auto& [role, name] : picks.joints) out[role_name(role)] = name;
  return out;
}

ordered_json project_json(const Project& p, const fs::path& folder) {
  ordered_json library = ordered_json::array();
  for (const std::string& l : p.library) library.push_back(to_disk(l, folder));
  ordered_json joint_fixes = ordered_json::object();
  for (const auto& [file, picks] : p.joint_fixes)
    joint_fixes[to_disk(file, folder)] = joint_picks_json(picks);
  std::string label_rule = p.label_rule;
  if (label_rule.rfind("csv:", 0) == 0 && label_rule.size() > 4)
    label_rule = "csv:" + to_disk(label_rule.substr(4), folder);
  ordered_json compositions = ordered_json::array();
  for (const ProjectComposition& c : p.compositions) {
    ordered_json history = ordered_json::array(), redo = ordered_json::array();
    for (const Composition& h : c.history) history.push_back(composition_json(h));
    for (const Composition& r : c.redo) redo.push_back(composition_json(r));
    compositions.push_back({{"name", c.name},
                            {"composition", composition_json(c.composition)},
                            {"history", std::move(history)},
                            {"redo", std::move(redo)}});
  }
  const PolicyOptions& o = p.policy;
  return {{"format", kFormatName},
          {"version", kProjectFormatVersion},
          {"library", std::move(library)},
          {"analysis",
           p.analysis.empty() ? ordered_json(nullptr) : ordered_json(to_disk(p.analysis, folder))},
          {"analysis_options", {{"mirror", p.mirror}}},
          {"joint_map", joint_picks_json(p.joint_map)},
          {"joint_fixes", std::move(joint_fixes)},
          {"label_rule", label_rule},
          {"graph",
           {{"method", graph_method_name(p.graph.method)},
            {"t_mg", p.graph.t_mg},
            {"posture_norm", posture_normalisation_name(p.graph.posture_norm)},
            {"t_lma", p.graph.t_lma},
            {"weights",
             {{"body", p.graph.weights[StyleComponent::body]},
              {"effort", p.graph.weights[StyleComponent::effort]},
              {"shape", p.graph.weights[StyleComponent::shape]},
              {"space", p.graph.weights[StyleComponent::space]}}}}},
          {"policy",
           {{"kind", policy_name(o.kind)},
            {"seed", o.seed},
            {"min_interval", o.min_interval},
            {"max_interval", o.max_interval},
            {"avoid_recent", o.avoid_recent},
            {"lookahead", o.lookahead},
            {"beam_width", o.beam_width},
            {"start_clip", o.start_clip},
            {"start_frame", o.start_frame},
            {"min_segment", o.min_segment},
            {"example", p.example.empty() ? ordered_json(nullptr)
                                          : ordered_json(to_disk(p.example, folder))}}},
          {"blend", blend_json(p.blend)},
          {"evaluation",
           {{"distances", p.evaluation.distances.empty()
                              ? ordered_json(nullptr)
                              : ordered_json(to_disk(p.evaluation.distances, folder))},
            {"runs", p.evaluation.runs},
            {"transitions", p.evaluation.transitions}}},
          {"dance_cuts", p.dance_cuts},
          {"plan", project_plan_json(p.plan, folder)},
          {"music", p.music ? project_music_json(*p.music, to_disk(p.music->track, folder))
                            : ordered_json(nullptr)},
          {"compositions", std::move(compositions)},
          {"view", project_view_json(p.view)},
          {"export", project_export_json(p.exporting)}};
}

}  // namespace

Result<Project> parse_project(std::string_view text, const std::string& path) {
  Result<json> root = parse_checked_json(text);
  if (!root) return Error{path + ": " + root.error().message};
  try {
    Project p = read_project(*root, folder_of(path));
    if (p.plan) p.plan->path = path;
    for (std::string& line : p.outside_paths) line = path + ": " + line;
    return p;
  } catch (const FieldError& e) {
    return Error{path + ": " + e.message};
  }
}

Result<Project> load_project(const std::string& path) {
  constexpr std::uintmax_t kMaxProjectBytes = 1u << 30;
  Result<std::string> text = read_file(path, kMaxProjectBytes);
  if (!text) return text.error();
  return parse_project(*text, path);
}

Result<std::string> encode_project(const Project& project, const std::string& path) {
  const fs::path folder = folder_of(path);
  std::string text;
  try {
    text = project_json(project, folder).dump(2) + "\n";
  } catch (const FieldError& e) {  // a plan that would not read back
    return Error{path + ": " + e.message};
  }
  // The same checks as reading, so a file this writes always reads back.
  Result<Project> back = parse_project(text, path);
  if (!back) return back.error();
  return text;
}

Status save_project(const Project& project, const std::string& path) {
  Result<std::string> text = encode_project(project, path);
  if (!text) return text.error();
  return write_file_atomically(path, *text);
}

}  // namespace ks
