// End to end: the desktop program plays a dance to a recorded track under Xvfb, where there is
// no audio device. It must say once that the music plays on a silent clock, report the track,
// its beats and the music's time in --state-out, and draw the waveform under the timeline.

#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <stb/stb_image.h>
#include <nlohmann/json.hpp>

#include "tests/test_support.h"

namespace {

namespace fs = std::filesystem;

const fs::path kMusicTestDir = fs::path(KS_APP_TEST_DIR) / "music";

// Runs kinesphere under Xvfb with `arguments` and its own cache, stderr to `log`; the exit
// status, or -1.
int run_with_music(const std::string& arguments, const fs::path& log) {
  const std::string command = "XDG_CACHE_HOME='" + (kMusicTestDir / "cache").string() +
                              "' xvfb-run -a -s '-screen 0 1280x720x24' '" KS_DESKTOP_APP "' " +
                              arguments + " 2> '" + log.string() + "'";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string text_of(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int count_of(const std::string& text, const std::string& part) {
  int n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// Pixels of the waveform's colour (ui/timeline_panel.cpp) in the lower third of the picture.
int waveform_pixels(const fs::path& png) {
  int width = 0, height = 0, channels = 0;
  unsigned char* rgb = stbi_load(png.string().c_str(), &width, &height, &channels, 3);
  if (rgb == nullptr) return -1;
  int n = 0;
  for (int y = 2 * height / 3; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const unsigned char* p = rgb + (static_cast<size_t>(y) * width + x) * 3;
      n += p[0] == 90 && p[1] == 140 && p[2] == 200;
    }
  }
  stbi_image_free(rgb);
  return n;
}

}  // namespace

TEST_CASE("with no audio device the dance plays to the track on a silent clock, said once") {
  KS_REQUIRE_MUSIC();
  fs::create_directories(kMusicTestDir);
  const fs::path state = kMusicTestDir / "state.json", log = kMusicTestDir / "silent.log";
  fs::remove(state);
  const int status = run_with_music(
      "--music '" + ks::test::music_track() + "' --frames 120 --state-out '" + state.string() + "'",
      log);
  const std::string errors = text_of(log);
  REQUIRE_MESSAGE(status == 0, "kinesphere exited with " << status << ": " << errors);
  const nlohmann::json s = nlohmann::json::parse(text_of(state));
  CHECK(s["music_track"] == ks::test::music_track());
  CHECK(s["music_beats"].get<int>() > 100);  // about two a second over the whole track
  CHECK(s["music_bpm"].get<double>() > 60.0);
  CHECK(s["music_seconds"].get<double>() > 0.0);  // the music's time went on
  CHECK(s["dance_frames"].get<int64_t>() > 0);
  if (s["music_clock"] == "silent") {
    CHECK_MESSAGE(count_of(errors, "the music plays on a silent clock") == 1, errors);
  } else {
    MESSAGE("this machine has an audio device: " << errors);
  }
  // One line for the clock: no probe messages of the sound libraries.
  CHECK_MESSAGE(count_of(errors, "ALSA lib") == 0, errors);
  CHECK_MESSAGE(count_of(errors, "jack server") == 0, errors);
}

TEST_CASE("a screenshot of the dance to music: the waveform shows, the time is the frames'") {
  KS_REQUIRE_MUSIC();
  fs::create_directories(kMusicTestDir);
  const fs::path state = kMusicTestDir / "shot.json", png = kMusicTestDir / "music.png",
                 log = kMusicTestDir / "shot.log";
  fs::remove(png);
  const int status =
      run_with_music("--music '" + ks::test::music_track() + "' --screenshot '" + png.string() +
                         "' --frames 90 --state-out '" + state.string() + "'",
                     log);
  REQUIRE_MESSAGE(status == 0, "kinesphere exited with " << status << ": " << text_of(log));
  const nlohmann::json s = nlohmann::json::parse(text_of(state));
  // A screenshot steps the clock by 1/60 s a frame: 90 frames are 1.5 s of music.
  CHECK(s["music_seconds"].get<double>() == doctest::Approx(1.5).epsilon(0.01));
  CHECK(s["music_clock"] == "silent");
  CHECK(waveform_pixels(png) > 2000);
}

int main(int argc, char** argv) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0) {
    std::puts("skipped: xvfb-run is not installed (Debian package xvfb)");
    return 77;
  }
  doctest::Context context(argc, argv);
  return context.run();
}
