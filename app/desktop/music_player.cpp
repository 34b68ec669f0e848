#include "app/desktop/music_player.h"

#include <algorithm>
#include <cmath>

namespace ks::desktop {
namespace {

// The tempo of the grid a track without beats to find is danced on.
constexpr double kFallbackBpm = 120.0;

// The beats of `track`: tracked, or, when none are found and no tempo is given, a fixed grid
// (`notice` then says so).
Result<MusicTiming> timing_or_fixed_grid(const AudioTrack& track, const MusicDanceOptions& o,
                                         std::string& notice) {
  Result<MusicTiming> timing = music_timing(track, o);
  if (timing || o.beats.bpm) return timing;
  MusicDanceOptions fixed = o;
  fixed.beats.bpm = kFallbackBpm;
  Result<MusicTiming> grid = music_timing(track, fixed);
  if (!grid) return timing;  // the first message says what is wrong with the track
  notice = timing.error().message + ": no beats found — using a fixed BPM grid (120 BPM)";
  return grid;
}

}  // namespace

std::vector<float> waveform_peaks(const std::vector<float>& samples, int rate, double start,
                                  double end, int buckets) {
  std::vector<float> peaks(static_cast<size_t>(std::max(buckets, 0)), 0.0f);
  if (rate <= 0 || buckets <= 0 || !(end > start)) return peaks;
  const double per_bucket = (end - start) / buckets;
  for (int b = 0; b < buckets; ++b) {
    const auto from = static_cast<int64_t>(std::floor((start + b * per_bucket) * rate));
    const auto to = static_cast<int64_t>(std::floor((start + (b + 1) * per_bucket) * rate));
    const int64_t size = static_cast<int64_t>(samples.size());
    float peak = 0.0f;
    for (int64_t i = std::max<int64_t>(from, 0); i < std::min(to, size); ++i) {
      peak = std::max(peak, std::abs(samples[static_cast<size_t>(i)]));
    }
    peaks[static_cast<size_t>(b)] = peak;
  }
  return peaks;
}

Status MusicPlayer::open(const std::string& path, const MusicDanceOptions& options,
                         MusicClockKind clock) {
  Result<AudioTrack> read = read_audio_file(path);
  if (!read) return read.error();
  auto track = std::make_shared<const AudioTrack>(std::move(*read));
  std::string notice;
  Result<MusicTiming> timing = timing_or_fixed_grid(*track, options, notice);
  if (!timing) return timing.error();
  clock_.reset();  // the old device stops before its playback goes
  track_ = std::move(track);
  options_ = options;
  timing_ = std::move(*timing);
  notice_ = notice;
  clock_kind_ = clock;
  start_playback();
  return Ok{};
}

Status MusicPlayer::retime(const MusicDanceOptions& options) {
  if (!open()) return Error{"no track is open"};
  std::string notice;
  Result<MusicTiming> timing = timing_or_fixed_grid(*track_, options, notice);
  if (!timing) return timing.error();
  clock_.reset();
  options_ = options;
  timing_ = std::move(*timing);
  if (!notice.empty()) notice_ = notice;
  start_playback();
  return Ok{};
}

// A new playback of the section from its start, and the clock it plays on; the notice about
// the clock is given once per track.
void MusicPlayer::start_playback() {
  playback_ = std::make_unique<MusicPlayback>(track_, timing_.start, timing_.end);
  if (clock_kind_ == MusicClockKind::stepped) {
    clock_ = std::make_unique<SteppedClock>();
  } else {
    clock_ = open_audio_clock(*playback_);
  }
  const std::string about_clock = "music: " + clock_->description();
  notice_ = notice_.empty() ? about_clock : notice_ + "; " + about_clock;
  peaks_ = waveform_peaks(track_->samples, track_->sample_rate, timing_.start, timing_.end,
                          static_cast<int>(std::ceil(timing_.seconds() * kPeaksPerSecond)));
  seen_ = Seen{};
}

void MusicPlayer::close() {
  clock_.reset();
  playback_.reset();
  track_.reset();
  peaks_.clear();
  timing_ = {};
  notice_.clear();
}

void MusicPlayer::follow(ui::Transport& transport, double frame_seconds) {
  if (!open() || transport.frame_count() == 0) return;
  // The user's changes happened before this frame's time step.
  const double now = clock_->seconds();
  const double fps = transport.fps();
  if (transport.loop() != seen_.loop) playback_->set_loop(transport.loop(), now);
  if (transport.speed() != seen_.speed) playback_->set_speed(transport.speed(), now);
  if (transport.frame() != seen_.frame) {
    playback_->seek(timing_.start + transport.frame() / fps, now);
  }
  if (transport.playing() != seen_.playing) {
    if (transport.playing()) {
      playback_->play(now);
    } else {
      playback_->pause(now);
    }
  }
  clock_->step(frame_seconds);
  const double after = clock_->seconds();
  // The dance shows the frame the music is at (held at the dance's last frame when the music
  // goes on longer), and stops where the music stops.
  const double dance = playback_->position(after) - timing_.start;
  transport.seek(static_cast<int>(std::floor(dance * fps + 1e-6)));
  if (transport.playing() && !playback_->playing(after)) transport.toggle_playing();
  seen_ = Seen{transport.playing(), transport.loop(), transport.speed(), transport.frame()};
}

double MusicPlayer::dance_seconds() const {
  if (!open()) return 0.0;
  return playback_->position(clock_->seconds()) - timing_.start;
}

std::string MusicPlayer::take_notice() {
  std::string notice;
  notice.swap(notice_);
  return notice;
}

}  // namespace ks::desktop
