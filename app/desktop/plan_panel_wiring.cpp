// The Plan panel wired to the dance controller, the plan file of --plan, and the session dump
// of --dump-state.
#include <cstdio>
#include <string>

#include "app/desktop/desktop_app.h"
#include "app/desktop/session_dump.h"
#include "core/io/plan_file.h"
#include "core/synthesis/composition.h"
#include "ui/plan_panel.h"

namespace ks::desktop {

void DesktopApp::follow_plan_file(const std::string& path) {
  Result<PlanSpec> read = read_plan_file(path);
  if (!read) {
    plan_message_ = read.error().message;
    project_.show_status(plan_message_, true);
    std::fprintf(stderr, "kinesphere: %s\n", plan_message_.c_str());
    return;
  }
  plan_panel_.spec = *read;
  plan_panel_.file = path;
  plan_panel_.folded_at_start = false;  // the user asked for a plan: show it
  const Status s = dance_.use_plan(*read);
  plan_message_ = s ? "" : s.error().message;
}

void DesktopApp::draw_plan() {
  // A plan taken elsewhere (an opened project, --plan) shows in the panel.
  if (dance_.plan() != plan_shown_) {
    plan_shown_ = dance_.plan();
    if (plan_shown_) plan_panel_.spec = *plan_shown_;
  }
  ui::PlanPanelView view;
  view.clip_names = dance_.clip_names();
  view.followed = dance_.plan_followed();
  view.message = plan_message_;
  const Composition& c = dance_.composer().composition();
  if (dance_.showing_dance() && !c.empty()) {
    const CompositionLocation at = locate_frame(c, dance_.composer().segment_starts(), frame());
    if (at.segment >= 0) {
      const CompositionSegment& s = c.segments[static_cast<size_t>(at.segment)];
      view.playhead_clip = at.clip;
      view.playhead_frame = at.frame;
      view.segment_clip = s.clip;
      view.segment_first = s.first;
      view.segment_last = s.last;
    }
  }
  // Over the left half of the 3D view, below the evaluation's title bar; folded at first.
  const ui::Rect& v = layout_.viewport;
  const ui::Rect rect{v.x, v.y + 0.08f * v.height, 0.5f * v.width, 0.9f * v.height};
  const ui::PlanPanelRequest asked = ui::draw_plan_panel(plan_panel_, view, rect, relayout_);
  if (asked.open) {
    Result<PlanSpec> read = read_plan_file(plan_panel_.file);
    plan_message_ = read ? "" : read.error().message;
    if (read) plan_panel_.spec = std::move(*read);
  }
  if (asked.save) {
    const Status saved = save_plan(plan_panel_.spec, plan_panel_.file);
    plan_message_ = saved ? "" : saved.error().message;
    if (saved) plan_panel_.spec.path = plan_panel_.file;
    if (saved) project_.show_status("Saved the plan to " + plan_panel_.file, false);
  }
  if (asked.compose) {
    const Status s = dance_.use_plan(plan_panel_.spec);
    plan_message_ = s ? "" : s.error().message;
    dance_.sync_dance();
  }
  if (asked.stop) dance_.clear_plan();
}

void DesktopApp::dump_state() {
  if (!options_.dump_state) return;
  if (Status s = write_session(dance_, *options_.dump_state, &compare_); !s) {
    std::fprintf(stderr, "kinesphere: %s\n", s.error().message.c_str());
  }
}

}  // namespace ks::desktop
