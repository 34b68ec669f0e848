#pragma once
// The export modal: where the dance goes (.glb or .bvh, chosen with the file dialog before),
// with or without the skinned mesh (glTF only), which frames of the dance and at which rate.
// The panel only asks; the program bakes and writes through core/io/clip_export.

#include <optional>
#include <string>

#include "ui/panel_settings.h"

namespace ks::ui {

/// One modal export dialog; open() it, draw() it every frame, finish() each export it asked for.
class ExportDialog {
 public:
  /// Shows the dialog for a dance of `frame_count` frames at `fps`, to be written to `path`
  /// (the whole dance is selected first; mesh, rate and units are kept from the last export).
  /// `source_units_per_metre` is the source clips' unit (100 for centimetres).
  void open(const std::string& path, bool gltf, int frame_count, int fps,
            double source_units_per_metre = 1.0);
  /// True while the dialog is shown.
  bool is_open() const { return open_; }
  /// The settings: mesh, rate and units are the choices kept from one export to the next (the
  /// path and frames are each export's own).
  const ExportSettings& settings() const { return settings_; }
  /// Sets the kept choices (a reopened project's); the rate is clamped to 1 … 240.
  void keep_choices(bool mesh, int fps, bool source_units);
  /// Draws the dialog when open; returns the settings in the frame the user presses Export.
  std::optional<ExportSettings> draw();
  /// Tells the dialog how the export it asked for went: on success it closes, on failure it
  /// stays open showing `message`.
  void finish(bool ok, const std::string& message);
  /// What the selected frames are, e.g. "778 frames, 25.93 s of the dance" (the length at the
  /// dance's own rate, as the timeline shows it).
  std::string selection_text() const;
  /// Which unit a BVH export writes its lengths in, e.g. "Lengths in centimetres, the source
  /// clips' unit" or "Lengths in metres".
  std::string units_text() const;

 private:
  ExportSettings settings_;
  int frame_count_ = 0;
  int dance_fps_ = 30;
  double source_units_ = 1.0;
  std::string error_;
  bool open_ = false;
  bool opening_ = false;
  bool closing_ = false;
};

}  // namespace ks::ui
