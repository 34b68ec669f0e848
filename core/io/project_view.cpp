#include "core/io/project_view.h"

#include "core/io/json_fields.h"

namespace ks {

namespace {

constexpr double kFar = 1e6;  // metres or radians: far beyond any real view

// A float field of `j` in [lo, hi], its pointer under `pointer`.
Result<float> view_number(const nlohmann::json& j, const std::string& pointer, const char* key,
                          double lo, double hi) {
  if (!j.contains(key)) return field_error(json_child(pointer, key), "missing");
  Result<double> v = read_json_number(j[key], json_child(pointer, key), lo, hi);
  if (!v) return v.error();
  return static_cast<float>(*v);
}

Status read_camera(const nlohmann::json& c, const std::string& pointer, ProjectView& v) {
  if (Status s = check_json_object(c, pointer, {"yaw", "pitch", "distance", "target"}); !s)
    return s;
  Result<float> yaw = view_number(c, pointer, "yaw", -kFar, kFar);
  if (!yaw) return yaw.error();
  Result<float> pitch = view_number(c, pointer, "pitch", -1.55, 1.55);
  if (!pitch) return pitch.error();
  Result<float> distance = view_number(c, pointer, "distance", 1e-3, kFar);
  if (!distance) return distance.error();
  const std::string tp = json_child(pointer, "target");
  if (!c.contains("target")) return field_error(tp, "missing");
  const nlohmann::json& t = c["target"];
  if (Status s = check_json_array(t, tp); !s) return s;
  if (t.size() != 3) return field_error(tp, "expected 3 numbers (x, y, z)");
  for (size_t k = 0; k < 3; ++k) {
    Result<double> x = read_json_number(t[k], json_child(tp, k), -kFar, kFar);
    if (!x) return x.error();
    v.target[k] = static_cast<float>(*x);
  }
  v.has_camera = true;
  v.yaw = *yaw;
  v.pitch = *pitch;
  v.distance = *distance;
  return Ok{};
}

}  // namespace

Result<ProjectView> read_project_view(const nlohmann::json& j, const std::string& pointer) {
  if (Status s = check_json_object(j, pointer, {"camera", "timeline"}); !s) return s.error();
  ProjectView v;
  if (j.contains("camera") && !j["camera"].is_null()) {
    if (Status s = read_camera(j["camera"], json_child(pointer, "camera"), v); !s) return s.error();
  }
  if (j.contains("timeline")) {
    const nlohmann::json& t = j["timeline"];
    const std::string tp = json_child(pointer, "timeline");
    if (Status s = check_json_object(t, tp, {"zoom", "scroll"}); !s) return s.error();
    if (t.contains("zoom")) {
      Result<float> zoom = view_number(t, tp, "zoom", 1.0, 1000.0);
      if (!zoom) return zoom.error();
      v.timeline_zoom = *zoom;
    }
    if (t.contains("scroll")) {
      Result<float> scroll = view_number(t, tp, "scroll", 0.0, 1e9);
      if (!scroll) return scroll.error();
      v.timeline_scroll = *scroll;
    }
  }
  return v;
}

nlohmann::ordered_json project_view_json(const ProjectView& v) {
  nlohmann::ordered_json camera = nullptr;
  if (v.has_camera) {
    camera = {{"yaw", v.yaw},
              {"pitch", v.pitch},
              {"distance", v.distance},
              {"target", {v.target[0], v.target[1], v.target[2]}}};
  }
  return {{"camera", std::move(camera)},
          {"timeline", {{"zoom", v.timeline_zoom}, {"scroll", v.timeline_scroll}}}};
}

Result<ProjectExport> read_project_export(const nlohmann::json& j, const std::string& pointer) {
  if (Status s = check_json_object(j, pointer, {"units", "mesh", "fps"}); !s) return s.error();
  ProjectExport e;
  if (j.contains("units")) {
    Result<std::string> units = read_json_string(j["units"], json_child(pointer, "units"));
    if (!units) return units.error();
    if (*units != "source" && *units != "metres")
      return field_error(json_child(pointer, "units"),
                         "expected \"source\" or \"metres\", got \"" + *units + "\"");
    e.source_units = *units == "source";
  }
  if (j.contains("mesh")) {
    if (!j["mesh"].is_boolean())
      return field_error(json_child(pointer, "mesh"),
                         std::string("expected true or false, got ") + json_type_name(j["mesh"]));
    e.mesh = j["mesh"].get<bool>();
  }
  if (j.contains("fps")) {
    Result<int64_t> fps = read_json_integer(j["fps"], json_child(pointer, "fps"), 1, 240);
    if (!fps) return fps.error();
    e.fps = static_cast<int>(*fps);
  }
  return e;
}

nlohmann::ordered_json project_export_json(const ProjectExport& e) {
  return {{"units", e.source_units ? "source" : "metres"}, {"mesh", e.mesh}, {"fps", e.fps}};
}

}  // namespace ks
