#include "app/desktop/music_playback.h"

#include <algorithm>
#include <cmath>

namespace ks::desktop {

MusicPlayback::MusicPlayback(std::shared_ptr<const AudioTrack> track, double start, double end)
    : track_(std::move(track)) {
  const double length = track_ != nullptr ? track_->seconds() : 0.0;
  start_ = std::clamp(start, 0.0, length);
  end_ = std::clamp(end, start_, length);
  anchor_.position = start_;
}

double MusicPlayback::position_at(const Anchor& a, double clock) const {
  if (!a.playing) return a.position;
  const double moved = a.position + std::max(0.0, clock - a.clock) * a.speed;
  const double length = end_ - start_;
  if (moved < end_) return moved;
  if (!a.loop || length <= 0.0) return end_;
  return start_ + std::fmod(moved - start_, length);
}

// Every change starts from where the music is when it happens.
void MusicPlayback::re_anchor(double clock) {
  anchor_.position = position_at(anchor_, clock);
  if (anchor_.playing && !anchor_.loop && anchor_.position >= end_) anchor_.playing = false;
  anchor_.clock = clock;
}

void MusicPlayback::play(double clock) {
  std::lock_guard lock(mutex_);
  re_anchor(clock);
  if (anchor_.position >= end_) anchor_.position = start_;
  anchor_.playing = end_ > start_;
}

void MusicPlayback::pause(double clock) {
  std::lock_guard lock(mutex_);
  re_anchor(clock);
  anchor_.playing = false;
}

void MusicPlayback::seek(double track_seconds, double clock) {
  std::lock_guard lock(mutex_);
  re_anchor(clock);
  anchor_.position = std::clamp(track_seconds, start_, end_);
}

void MusicPlayback::set_speed(double speed, double clock) {
  std::lock_guard lock(mutex_);
  re_anchor(clock);
  anchor_.speed = std::clamp(speed, 0.05, 4.0);
}

void MusicPlayback::set_loop(bool loop, double clock) {
  std::lock_guard lock(mutex_);
  re_anchor(clock);
  anchor_.loop = loop;
}

double MusicPlayback::position(double clock) const {
  std::lock_guard lock(mutex_);
  return position_at(anchor_, clock);
}

bool MusicPlayback::playing(double clock) const {
  std::lock_guard lock(mutex_);
  if (!anchor_.playing) return false;
  return anchor_.loop || position_at(anchor_, clock) < end_;
}

void MusicPlayback::render(std::span<float> out, int rate, double clock) const {
  Anchor a;
  {
    std::lock_guard lock(mutex_);
    a = anchor_;
  }
  std::fill(out.begin(), out.end(), 0.0f);
  if (!a.playing || track_ == nullptr || rate <= 0 || track_->sample_rate <= 0) return;
  const std::vector<float>& samples = track_->samples;
  const double last = static_cast<double>(samples.size()) - 1.0;
  for (size_t i = 0; i < out.size(); ++i) {
    const double at = clock + static_cast<double>(i) / rate;
    if (!a.loop && position_at(a, at) >= end_) break;
    const double index = position_at(a, at) * track_->sample_rate;
    if (index < 0.0 || index > last) continue;
    const size_t below = static_cast<size_t>(index);
    const double t = index - static_cast<double>(below);
    const float next = below + 1 < samples.size() ? samples[below + 1] : samples[below];
    out[i] = static_cast<float>(samples[below] * (1.0 - t) + next * t);
  }
}

}  // namespace ks::desktop
