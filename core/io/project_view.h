#pragma once
// What a project keeps besides the work (format version 5): the view (the 3D camera and the
// timeline's zoom) as the user left it, and the export dialog's choices; their JSON under the
// project's "view" and "export" keys.

#include <array>
#include <nlohmann/json.hpp>
#include <string>

#include "core/base/result.h"

namespace ks {

/// How the user left the view. Saved with the project, but moving the view alone leaves the
/// project unmodified (it is not the work).
struct ProjectView {
  /// Whether the camera fields hold a camera; without one the program frames the dancer.
  bool has_camera = false;
  /// The camera's turn about the vertical axis, radians.
  float yaw = 0.0f;
  /// The camera's angle above the horizontal, radians, within ±1.55.
  float pitch = 0.0f;
  /// From the eye to the point looked at, metres, > 0.
  float distance = 1.0f;
  /// The point looked at, relative to the dancer's place on the floor (the camera follows the
  /// dancer, so the absolute point depends on the frame shown).
  std::array<float, 3> target{0.0f, 0.0f, 0.0f};
  /// The timeline strip's zoom, 1 (the whole dance) or more.
  float timeline_zoom = 1.0f;
  /// Pixels of the zoomed strip left of the panel's edge, >= 0.
  float timeline_scroll = 0.0f;
  /// Whether every field is equal.
  bool operator==(const ProjectView&) const = default;
};

/// The export dialog's choices, kept from one export to the next. Saved with the project, but
/// changing them alone leaves the project unmodified.
struct ProjectExport {
  /// BVH: lengths in the source clips' unit (true) or in metres.
  bool source_units = true;
  /// glTF: with the skinned bone mesh.
  bool mesh = true;
  /// Frame rate of the exported file, 1 … 240.
  int fps = 30;
  /// Whether every field is equal.
  bool operator==(const ProjectExport&) const = default;
};

/// Reads the view at JSON pointer `pointer`: {"camera": null | {"yaw", "pitch", "distance",
/// "target": [x, y, z]}, "timeline": {"zoom", "scroll"}}. Errors name the field.
Result<ProjectView> read_project_view(const nlohmann::json& j, const std::string& pointer);

/// The JSON read_project_view reads.
nlohmann::ordered_json project_view_json(const ProjectView& view);

/// Reads the export choices at JSON pointer `pointer`: {"units": "source" | "metres", "mesh",
/// "fps"}. Errors name the field.
Result<ProjectExport> read_project_export(const nlohmann::json& j, const std::string& pointer);

/// The JSON read_project_export reads.
nlohmann::ordered_json project_export_json(const ProjectExport& choices);

}  // namespace ks
