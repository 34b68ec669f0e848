// Two dancers compared: side by side (each with its method and seed, the figures of what it has
// played) and the blind A/B study (pairs in a seeded order, answers to a CSV file), wired to the
// viewport, the timeline's place and the Compare menu.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/desktop/desktop_app.h"
#include "ui/ab_panel.h"
#include "ui/compare_lanes.h"

namespace ks::desktop {
namespace {

// Where the study's answers go when it is started from the menu: beside the project, or in the
// home folder for a session not saved yet.
std::string default_ab_file(const std::string& project) {
  if (!project.empty()) {
    std::filesystem::path p(project);
    return (p.parent_path() / (p.stem().string() + "_ab_study.csv")).string();
  }
  const char* home = std::getenv("HOME");
  return (std::filesystem::path(home != nullptr ? home : ".") / "kinesphere_ab_study.csv").string();
}

std::string figures_text(const CompareFigures& f) {
  char text[160];
  if (f.labelled > 0) {
    std::snprintf(text, sizeof text, "same style %.0f %% of %lld cuts · ",
                  100.0 * f.same_style_share, static_cast<long long>(f.labelled));
  } else {
    std::snprintf(text, sizeof text, "%d cut%s · ", f.cuts, f.cuts == 1 ? "" : "s");
  }
  std::string out = text;
  if (f.has_drift) {
    std::snprintf(text, sizeof text, "drift %.3f · ", f.drift);
    out += text;
  }
  std::snprintf(text, sizeof text, "repeats %.0f %%", 100.0 * f.repeat_share);
  return out + text;
}

}  // namespace

// --compare and --ab-study: read now, entered once the graphs are built.
void DesktopApp::ask_to_compare() {
  if (options_.compare) {
    Result<std::array<CompareSideSpec, 2>> sides = parse_compare_sides(*options_.compare);
    if (!sides) {
      compare_message_ = sides.error().message;
      project_.show_status(compare_message_, true);
      std::fprintf(stderr, "kinesphere: %s\n", compare_message_.c_str());
      return;
    }
    compare_sides_ = std::move(*sides);
    compare_asked_ = CompareMode::side_by_side;
  }
  if (options_.ab_study) compare_asked_ = CompareMode::ab_study;
}

void DesktopApp::start_comparing(CompareMode mode) {
  if (!right_stage_) {
    Result<Stage> stage = Stage::create();
    if (!stage) {
      project_.show_status(stage.error().message, true);
      return;
    }
    right_stage_.emplace(std::move(*stage));
  }
  if (mode == CompareMode::ab_study) {
    const std::string path = options_.ab_study.value_or(default_ab_file(project_.path()));
    if (ab_.path() != path) {
      if (Status s = ab_.open(path, dance_.settings().seed); !s) {
        project_.show_status(s.error().message, true);
        std::fprintf(stderr, "kinesphere: %s\n", s.error().message.c_str());
        return;
      }
    }
  }
  compare_mode_ = mode;
  compose_compared();
}

void DesktopApp::leave_comparing() {
  compare_mode_ = CompareMode::off;
  compare_.clear();
  compare_message_.clear();
  if (const Clip* clip = dance_.shown_clip()) show(*clip, true);
}

// Composes both dancers (the pair shown, in the study) and plays them from their start.
void DesktopApp::compose_compared() {
  CompareRequest request;
  request.policy = dance_.policy_options();
  request.transitions = dance_.settings().transitions;
  request.blend = dance_.blend();
  request.weights = dance_.settings().params.weights;
  request.sides = compare_sides_;
  if (compare_mode_ == CompareMode::ab_study) request = ab_.request(request);
  compare_tried_ = dance_.composer().graph_version();
  const Status s = compare_.compose(dance_.composer(), request);
  compare_message_ = s ? "" : s.error().message;
  // A pair not composed cannot be answered: the study waits instead of showing the last one.
  if (!s && compare_mode_ == CompareMode::ab_study) compare_.clear();
  if (!s || !compare_.ready()) return;
  const std::array<CompareDancer, 2>& d = compare_.dancers();
  stage_.prepare(*d[0].clip);
  right_stage_->prepare(*d[1].clip);
  transport_.load(static_cast<int>(compare_.frame_count()), d[0].clip->fps);
  frame_dancer(0, 30);
  followed_root_ = stage_.root_position(0);
  ab_shown_at_ = glfwGetTime();
}

void DesktopApp::apply_compare_menu(const ui::CompareMenuRequest& asked) {
  const auto toggle = [&](CompareMode mode) {
    if (compare_mode_ == mode) {
      leave_comparing();
    } else {
      start_comparing(mode);
    }
  };
  if (asked.leave) leave_comparing();
  if (asked.side_by_side) toggle(CompareMode::side_by_side);
  if (asked.ab_study) toggle(CompareMode::ab_study);
}

// In the timeline's place while comparing: the two lanes; in the study, its panel too.
void DesktopApp::draw_compare() {
  const DanceComposer& composer = dance_.composer();
  if (compare_asked_ != CompareMode::off && composer.has_graphs() && !dance_.preparing()) {
    const CompareMode mode = compare_asked_;
    compare_asked_ = CompareMode::off;
    start_comparing(mode);
  }
  if (!comparing()) return;
  // Moved sliders rebuilt the graphs: both dancers are composed on the new ones.
  if (composer.has_graphs() && compare_tried_ != composer.graph_version()) {
    compose_compared();
  }
  const bool blind = compare_mode_ == CompareMode::ab_study;
  std::vector<std::string> labels;
  if (const CachedAnalysis* analysis = composer.analysis()) {
    labels = evaluation_.labels_in_analysis_order(*analysis);
  }
  compare_.update_figures(transport_.frame(), composer, labels, dance_.settings().params.weights);
  ui::CompareLanesView view;
  view.blind = blind;
  view.message = compare_message_;
  for (size_t k = 0; k < 2; ++k) {
    const CompareDancer& d = compare_.dancers()[k];
    ui::CompareLane& lane = view.lanes[k];
    lane.title = blind ? (k == 0 ? "Left" : "Right") : (k == 0 ? "Left: " : "Right: ") + d.name;
    if (!compare_.ready()) lane.title = k == 0 ? "Left" : "Right";
    lane.figures = figures_text(d.figures);
    lane.starts = d.starts;
    lane.method = compare_sides_[k].method == GraphMethod::mg ? 0 : 1;
    lane.seed = static_cast<int>(compare_sides_[k].seed);
  }
  const ui::CompareLanesRequest asked =
      ui::draw_compare_lanes(transport_, view, layout_.timeline, relayout_);
  if (asked.recompose && !blind) {
    for (size_t k = 0; k < 2; ++k) {
      compare_sides_[k].method = asked.methods[k] == 0 ? GraphMethod::mg : GraphMethod::lmamg;
      compare_sides_[k].seed = static_cast<uint64_t>(asked.seeds[k]);
    }
    compose_compared();
  }
  if (blind) draw_ab_study();
  if (asked.leave) leave_comparing();
}

void DesktopApp::draw_ab_study() {
  ui::AbPanelView view;
  view.pair = ab_.pair().pair;
  view.path = ab_.path();
  view.summary = summarize_ab(ab_.answers());
  view.waiting = !compare_.ready();
  view.message = compare_message_;
  // Over the lower middle of the 3D view, between the two dancers' feet.
  const ui::Rect& v = layout_.viewport;
  const ui::Rect rect{v.x + 0.25f * v.width, v.y + 0.7f * v.height, 0.5f * v.width,
                      0.3f * v.height};
  const ui::AbPanelRequest asked = ui::draw_ab_panel(view, rect, relayout_);
  if (!asked.answered) return;
  if (Status s = ab_.answer(asked.choice, glfwGetTime() - ab_shown_at_); !s) {
    compare_message_ = s.error().message;
    project_.show_status(compare_message_, true);
    return;
  }
  compose_compared();  // the next pair
}

// The two dancers, each in its half of the 3D view, seen by the same camera: the right one's
// camera keeps the same place relative to its dancer as the left one's to its own.
void DesktopApp::draw_compared_dancers(float scale_x, float scale_y, int framebuffer_height) {
  const std::array<CompareDancer, 2>& d = compare_.dancers();
  const int frame = transport_.frame();
  const glm::vec3 left_root = stage_.root_position(frame);
  const glm::vec3 right_root = right_stage_->root_position(frame);
  const ui::Rect& view = layout_.viewport;
  for (int k = 0; k < 2; ++k) {
    const float half = 0.5f * view.width;
    const int x = static_cast<int>((view.x + k * half) * scale_x);
    const int w = static_cast<int>(half * scale_x);
    const int h = static_cast<int>(view.height * scale_y);
    const int y = framebuffer_height - static_cast<int>((view.y + view.height) * scale_y);
    if (w <= 0 || h <= 0) continue;
    glViewport(x, y, w, h);
    render::OrbitCamera camera = camera_;
    if (k == 1) {
      const glm::vec3 moved(right_root.x - left_root.x, 0.0f, right_root.z - left_root.z);
      camera.set_target(camera_.target() + moved);
    }
    Stage& stage = k == 0 ? stage_ : *right_stage_;
    stage.draw(*d[static_cast<size_t>(k)].clip, frame, transport_.phase(),
               camera.matrices(static_cast<float>(w) / static_cast<float>(h)));
  }
}

}  // namespace ks::desktop
