#include "ui/timeline_keys.h"

namespace ks::ui {

TimelineCommand timeline_command(const KeyPress& p) {
  if (p.ctrl) {
    if (p.repeat) return TimelineCommand::none;
    if (p.key == TimelineKey::z) return p.shift ? TimelineCommand::redo : TimelineCommand::undo;
    if (p.key == TimelineKey::y && !p.shift) return TimelineCommand::redo;
    return TimelineCommand::none;
  }
  switch (p.key) {
    case TimelineKey::left:
      return p.shift ? TimelineCommand::jump_back : TimelineCommand::step_back;
    case TimelineKey::right:
      return p.shift ? TimelineCommand::jump_forward : TimelineCommand::step_forward;
    default:
      break;
  }
  if (p.repeat || p.shift) return TimelineCommand::none;
  switch (p.key) {
    case TimelineKey::space:
      return TimelineCommand::play_pause;
    case TimelineKey::home:
      return TimelineCommand::first_frame;
    case TimelineKey::end:
      return TimelineCommand::last_frame;
    default:
      return TimelineCommand::none;
  }
}

}  // namespace ks::ui
