// The playhead the timeline and the keyboard drive: looping, stopping at the end,
// stepping and seeking stay inside the clip.

#include <doctest/doctest.h>

#include "ui/transport.h"

using ks::ui::Transport;

TEST_CASE("a transport without a clip stays at frame 0") {
  Transport t;
  t.advance(1.0);
  t.step(5);
  t.seek(12);
  CHECK(t.frame() == 0);
  CHECK(t.frame_count() == 0);
  CHECK(t.duration() == 0.0);
  CHECK(t.phase() == 0.0f);
}

TEST_CASE("playing advances by wall time times speed") {
  Transport t;
  t.load(100, 30.0);
  CHECK(t.playing());
  t.advance(0.5);
  CHECK(t.frame() == 15);
  t.set_speed(2.0);
  t.advance(0.5);
  CHECK(t.frame() == 45);
  CHECK(t.time() == doctest::Approx(1.5));
}

TEST_CASE("looping wraps to the start, showing the last frame for one frame's time") {
  Transport t;
  t.load(10, 10.0);
  t.advance(0.95);
  CHECK(t.frame() == 9);
  t.advance(0.1);
  CHECK(t.frame() == 0);
  CHECK(t.playing());
}

TEST_CASE("without looping playback stops on the last frame and play starts over") {
  Transport t;
  t.load(10, 10.0);
  t.set_loop(false);
  t.advance(5.0);
  CHECK(t.frame() == 9);
  CHECK_FALSE(t.playing());
  t.toggle_playing();
  CHECK(t.playing());
  CHECK(t.frame() == 0);
}

TEST_CASE("stepping pauses and stays inside the clip") {
  Transport t;
  t.load(5, 30.0);
  t.step(1);
  CHECK_FALSE(t.playing());
  CHECK(t.frame() == 1);
  t.step(-3);
  CHECK(t.frame() == 0);
  t.step(10);
  CHECK(t.frame() == 4);
  t.advance(1.0);
  CHECK(t.frame() == 4);
}

TEST_CASE("seeking clamps and keeps play or pause, a new clip plays from its beginning") {
  Transport t;
  t.load(50, 30.0);
  t.seek(70);
  CHECK(t.frame() == 49);
  CHECK(t.phase() == doctest::Approx(1.0f));
  CHECK(t.playing());
  t.seek(-3);
  CHECK(t.frame() == 0);
  t.set_speed(100.0);
  CHECK(t.speed() == doctest::Approx(4.0));
  t.step(20);
  CHECK_FALSE(t.playing());
  t.load(8, 120.0);
  CHECK(t.playing());
  CHECK(t.frame() == 0);
  CHECK(t.fps() == 120.0);
  CHECK(t.speed() == doctest::Approx(4.0));
}

TEST_CASE("reloading an edited clip keeps the playhead, play state, loop and speed") {
  ks::ui::Transport t;
  t.load(300, 30.0);
  t.set_loop(false);
  t.set_speed(0.5);
  t.seek(120);
  t.toggle_playing();  // paused
  t.reload(400, 30.0);
  CHECK(t.frame() == 120);
  CHECK_FALSE(t.playing());
  CHECK_FALSE(t.loop());
  CHECK(t.speed() == doctest::Approx(0.5));
  CHECK(t.frame_count() == 400);
  t.reload(100, 30.0);  // shorter than the playhead: it moves to the new end
  CHECK(t.frame() == 99);
  t.reload(0, 30.0);
  CHECK(t.frame() == 0);
}

TEST_CASE("an A-B loop plays from A to B again and again, whether Loop is on or not") {
  Transport t;
  t.load(100, 30.0);
  t.set_loop(false);
  t.seek(20);
  t.set_loop_a(20);
  t.set_loop_b(29);  // a passage of 10 frames, 20 to 29
  REQUIRE(t.has_loop_range());
  t.advance(9.5 / 30.0);
  CHECK(t.frame() == 29);  // B is shown for one frame's time
  t.advance(1.0 / 30.0);   // position 30.5: 10.5 frames past A wraps to 20.5
  CHECK(t.frame() == 20);
  t.advance(25.0 / 30.0);  // 20.5 + 25 = 45.5: 25.5 past A, modulo 10, is 5.5
  CHECK(t.frame() == 25);
  CHECK(t.playing());

  // A playhead after B (sought there) plays on to the end; marks in the wrong order clear the
  // other one; a new clip forgets them.
  t.seek(50);
  t.advance(10.0 / 30.0);
  CHECK(t.frame() == 60);
  t.set_loop_b(10);  // before A
  CHECK(t.loop_a() == -1);
  CHECK(t.loop_b() == 10);
  CHECK_FALSE(t.has_loop_range());
  t.set_loop_a(5);
  CHECK(t.has_loop_range());
  t.reload(8, 30.0);  // the dance got shorter than B
  CHECK(t.loop_b() == -1);
  CHECK(t.loop_a() == 5);
  t.load(100, 30.0);
  CHECK(t.loop_a() == -1);
}
