#include "ui/transport.h"

#include <algorithm>
#include <cmath>

#include "core/motion/clip.h"

namespace ks::ui {

double Transport::length() const {
  return play_seconds(frame_count_, fps_);
}

void Transport::load(int frame_count, double fps) {
  frame_count_ = std::max(frame_count, 0);
  fps_ = fps > 0.0 ? fps : 30.0;
  position_ = 0.0;
  playing_ = true;
  clear_loop_range();  // marks of another clip
}

void Transport::reload(int frame_count, double fps) {
  frame_count_ = std::max(frame_count, 0);
  fps_ = fps > 0.0 ? fps : 30.0;
  position_ = std::clamp(position_, 0.0, static_cast<double>(std::max(frame_count_ - 1, 0)));
  if (loop_b_ >= frame_count_) loop_b_ = -1;
  if (loop_a_ >= frame_count_) loop_a_ = -1;
}

void Transport::set_loop_a(int frame) {
  loop_a_ = std::clamp(frame, 0, std::max(frame_count_ - 1, 0));
  if (loop_b_ >= 0 && loop_b_ <= loop_a_) loop_b_ = -1;
}

void Transport::set_loop_b(int frame) {
  loop_b_ = std::clamp(frame, 0, std::max(frame_count_ - 1, 0));
  if (loop_a_ >= 0 && loop_a_ >= loop_b_) loop_a_ = -1;
}

void Transport::advance(double seconds) {
  if (!playing_ || frame_count_ == 0) return;
  const double before = position_;
  position_ += seconds * fps_ * speed_;
  // Past B (from at or before it) goes back to A, B shown for one frame's time like the end.
  if (has_loop_range() && before < loop_b_ + 1.0 && position_ >= loop_b_ + 1.0) {
    position_ =
        loop_a_ + std::fmod(position_ - loop_a_, static_cast<double>(loop_b_ - loop_a_ + 1));
    return;
  }
  const double last = frame_count_ - 1;
  if (position_ < last + 1.0) return;
  if (loop_) {
    // Each frame is shown for one frame's time, the last one included, then the start again.
    position_ = std::fmod(position_, static_cast<double>(frame_count_));
  } else {
    position_ = last;
    playing_ = false;
  }
}

void Transport::toggle_playing() {
  if (!playing_ && !loop_ && frame_count_ > 0 && frame() == frame_count_ - 1) position_ = 0.0;
  playing_ = !playing_;
}

void Transport::step(int frames) {
  playing_ = false;
  seek(frame() + frames);
}

void Transport::seek(int frame) {
  position_ = std::clamp(frame, 0, std::max(frame_count_ - 1, 0));
}

void Transport::set_speed(double speed) {
  speed_ = std::clamp(speed, 0.05, 4.0);
}

int Transport::frame() const {
  if (frame_count_ == 0) return 0;
  return std::clamp(static_cast<int>(std::floor(position_)), 0, frame_count_ - 1);
}

float Transport::phase() const {
  return frame_count_ > 1 ? static_cast<float>(frame()) / static_cast<float>(frame_count_ - 1)
                          : 0.0f;
}

}  // namespace ks::ui
