// The timeline's keyboard mapping.

#include "ui/timeline_keys.h"

#include <doctest/doctest.h>

using ks::ui::KeyPress;
using ks::ui::TimelineCommand;
using ks::ui::TimelineKey;

namespace {

TimelineCommand command(TimelineKey key, bool ctrl = false, bool shift = false,
                        bool repeat = false) {
  return ks::ui::timeline_command(KeyPress{key, ctrl, shift, repeat});
}

}  // namespace

TEST_CASE("playback keys") {
  CHECK(command(TimelineKey::space) == TimelineCommand::play_pause);
  CHECK(command(TimelineKey::left) == TimelineCommand::step_back);
  CHECK(command(TimelineKey::right) == TimelineCommand::step_forward);
  CHECK(command(TimelineKey::left, false, true) == TimelineCommand::jump_back);
  CHECK(command(TimelineKey::right, false, true) == TimelineCommand::jump_forward);
  CHECK(command(TimelineKey::home) == TimelineCommand::first_frame);
  CHECK(command(TimelineKey::end) == TimelineCommand::last_frame);
}

TEST_CASE("stepping repeats while held, the rest acts once per press") {
  CHECK(command(TimelineKey::left, false, false, true) == TimelineCommand::step_back);
  CHECK(command(TimelineKey::right, false, true, true) == TimelineCommand::jump_forward);
  CHECK(command(TimelineKey::space, false, false, true) == TimelineCommand::none);
  CHECK(command(TimelineKey::home, false, false, true) == TimelineCommand::none);
  CHECK(command(TimelineKey::z, true, false, true) == TimelineCommand::none);
}

TEST_CASE("undo and redo") {
  CHECK(command(TimelineKey::z, true) == TimelineCommand::undo);
  CHECK(command(TimelineKey::z, true, true) == TimelineCommand::redo);
  CHECK(command(TimelineKey::y, true) == TimelineCommand::redo);
  CHECK(command(TimelineKey::z) == TimelineCommand::none);  // a plain Z is just a letter
  CHECK(command(TimelineKey::y) == TimelineCommand::none);
}

TEST_CASE("Ctrl with playback keys belongs to other tools") {
  CHECK(command(TimelineKey::space, true) == TimelineCommand::none);
  CHECK(command(TimelineKey::left, true) == TimelineCommand::none);
  CHECK(command(TimelineKey::home, true) == TimelineCommand::none);
  CHECK(command(TimelineKey::space, false, true) == TimelineCommand::none);
}
