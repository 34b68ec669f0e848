// --soak: the program drives itself through the steps a busy session takes (see soak_run.h),
// through the same controller calls as the panels and the menu make.

#include <cstdio>
#include <filesystem>

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/desktop/desktop_app.h"

namespace ks::desktop {
namespace {

// The project controller's last message as a step's outcome.
Status project_outcome(const ProjectController& project) {
  if (project.status_failed()) return Error{project.status()};
  return Ok{};
}

}  // namespace

void DesktopApp::soak_frame(double now) {
  const double frame_ms = 1000.0 * (now - soak_last_frame_);
  soak_last_frame_ = now;
  int gl_errors = 0;
  while (glGetError() != GL_NO_ERROR) ++gl_errors;
  const bool ready = dance_.graph_view().ready && dance_.composer().dance() != nullptr;
  if (!soak_) {
    if (!ready) return;  // the soak begins with the first dance of the library
    soak_.emplace(options_.soak_seconds);
    soak_start_ = now;
  }
  const double t = now - soak_start_;
  soak_->record_frame(frame_ms, gl_errors);
  const SoakSteps steps = soak_->due(t);
  if (steps.sample) soak_->record_sample(t);
  if (soak_->finished(t)) {
    const std::string samples = (std::filesystem::path(options_.soak_folder) / "samples.csv");
    if (Status written = soak_->write_samples(samples); !written) {
      std::fprintf(stderr, "kinesphere: %s\n", written.error().message.c_str());
    }
    std::fputs(soak_->report().c_str(), stderr);
    soak_done_ = true;
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
    return;
  }
  telemetry_.sweep_sliders(dance_);
  if (!ready) return;  // a reopened project is still loading: the steps wait for it
  // Reopening replaces the session, dance included: it comes last.
  const std::filesystem::path folder = options_.soak_folder;
  if (steps.compose) {
    dance_.generate_dance();
    soak_->record_step(
        "compose",
        dance_.dance_message().empty() ? Status{Ok{}} : Status{Error{dance_.dance_message()}}, t);
  }
  if (steps.save) {
    project_.write_project((folder / "soak.json").string());
    soak_->record_step("save", project_outcome(project_), t);
  }
  if (steps.export_glb) {
    ui::ExportSettings e;
    e.path = (folder / "soak.glb").string();
    const Clip* dance = dance_.composer().dance();
    e.last = dance != nullptr ? static_cast<int>(dance->frame_count) - 1 : 0;
    soak_->record_step("export", project_.export_dance(e), t);  // fails without a dance
  }
  if (steps.reopen) {
    project_.open_project((folder / "soak.json").string(), false);
    soak_->record_step("reopen", project_outcome(project_), t);
  }
}

}  // namespace ks::desktop
