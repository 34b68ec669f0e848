#pragma once
// The playhead of the viewport: which frame of the current clip is shown, whether it plays,
// loops, and how fast. The playback panel and the keyboard shortcuts both drive it.

namespace ks::ui {

/// Playback state of one clip. Frames are those of the clip as loaded (30 fps).
class Transport {
 public:
  /// Starts playing a clip of `frame_count` frames at `fps` from its first frame; looping and
  /// speed stay as the user left them.
  void load(int frame_count, double fps);
  /// Swaps in a changed clip of `frame_count` frames (an edited dance): the playhead stays
  /// where it was (clamped to the new length), and so do play, loop and speed.
  void reload(int frame_count, double fps);
  /// Moves the playhead by `seconds` of wall-clock time (times the speed) when playing; at the
  /// end it wraps when looping and stops otherwise.
  void advance(double seconds);

  /// Plays or pauses; playing a clip stopped at its end (not looping) starts it over.
  void toggle_playing();
  /// Pauses and moves by `frames` (negative goes back), staying inside the clip.
  void step(int frames);
  /// Jumps to a frame (clamped to the clip), keeping play or pause.
  void seek(int frame);

  /// Marks frame A (the playhead, usually) of an A–B loop; while A and B are both set, with A
  /// before B, playing past B goes back to A (whether Loop is on or not). A frame after B
  /// clears B.
  void set_loop_a(int frame);
  /// Marks frame B of an A–B loop; a frame before A clears A.
  void set_loop_b(int frame);
  /// Forgets A and B.
  void clear_loop_range() { loop_a_ = loop_b_ = -1; }
  /// Frame A, or −1.
  int loop_a() const { return loop_a_; }
  /// Frame B, or −1.
  int loop_b() const { return loop_b_; }
  /// True while A and B are both set.
  bool has_loop_range() const { return loop_a_ >= 0 && loop_b_ > loop_a_; }
  /// Turns looping on or off.
  void set_loop(bool loop) { loop_ = loop; }
  /// Sets the speed factor (1 is as recorded); clamped to [0.05, 4].
  void set_speed(double speed);

  /// The frame to show.
  int frame() const;
  /// Number of frames in the clip (0 when none is loaded).
  int frame_count() const { return frame_count_; }
  /// Frame rate of the clip.
  double fps() const { return fps_; }
  /// Time of the shown frame in seconds from the start.
  double time() const { return fps_ > 0.0 ? frame() / fps_ : 0.0; }
  /// Duration of the clip in seconds (first to last frame).
  double duration() const { return frame_count_ > 1 ? (frame_count_ - 1) / fps_ : 0.0; }
  /// How long the clip plays, frame_count / fps (see ks::play_seconds): the length shown.
  double length() const;
  /// How far along the clip the shown frame is, from 0 to 1.
  float phase() const;
  /// True while playing.
  bool playing() const { return playing_; }
  /// True when the end wraps to the start.
  bool loop() const { return loop_; }
  /// Speed factor, 1 as recorded.
  double speed() const { return speed_; }

 private:
  int frame_count_ = 0;
  double fps_ = 30.0;
  double position_ = 0.0;  // in frames, fractional between displayed frames
  bool playing_ = true;
  bool loop_ = true;
  double speed_ = 1.0;
  int loop_a_ = -1, loop_b_ = -1;
};

}  // namespace ks::ui
