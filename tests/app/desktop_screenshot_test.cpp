// End to end: the desktop program renders the default CMU library under Xvfb and saves a
// screenshot; the dancer must be in it, in the bone colour, inside the viewport and well framed,
// and the timeline must show the composed dance as segments of several colours with cut markers.
// The analysis finishes (or is loaded from the saved one) before the screenshot; the program
// survives broken files, tiny windows and being closed while the analysis runs.

#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <stb/stb_image.h>

#include "render/skeleton_drawer.h"
#include "tests/test_support.h"
#include "ui/panel_layout.h"
#include "ui/segment_colours.h"

namespace {

namespace fs = std::filesystem;

bool have_xvfb() {
  return std::system("command -v xvfb-run > /dev/null 2>&1") == 0;
}

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

// Runs a shell command and returns its exit status (or -1 when it did not exit normally).
int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The folder for saved analyses of the tests that do not set their own, so that no test reads
// or writes the user's cache.
const fs::path kTestCache = fs::path(KS_APP_TEST_DIR) / "cache";

// The main menu bar's height at UI scale 1: the 15 px DejaVu font plus ImGui's frame padding.
constexpr float kMenuBarHeight = 21.0f;

// Runs kinesphere under Xvfb with `arguments` (and `environment` assignments before the
// command), saving stderr to `log`; returns the exit status.
int run_under_xvfb(const std::string& arguments, const fs::path& log,
                   const std::string& environment) {
  return run(environment + "xvfb-run -a -s '-screen 0 1600x900x24' " + quoted(KS_DESKTOP_APP) +
             " " + arguments + " 2> " + quoted(log.string()));
}

// As run_under_xvfb, saving the screenshot after 30 frames to `png`.
int run_app_under_xvfb(const std::string& arguments, const fs::path& png, const fs::path& log,
                       const std::string& environment = "XDG_CACHE_HOME=" +
                                                        quoted(kTestCache.string()) + " ") {
  fs::remove(png);
  return run_under_xvfb(arguments + " --screenshot " + quoted(png.string()) + " --frames 30", log,
                        environment);
}

size_t ksa_files(const fs::path& folder) {
  std::error_code ec;
  size_t n = 0;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().extension() == ".ksa") ++n;
  }
  return n;
}

using ks::test::contains;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Image {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* at(int x, int y) const {
    return &rgb[(static_cast<size_t>(y) * width + x) * 3];
  }
};

Image load_png(const fs::path& path) {
  Image image;
  int channels = 0;
  unsigned char* data = stbi_load(path.string().c_str(), &image.width, &image.height, &channels, 3);
  if (data == nullptr) return {};
  image.rgb.assign(data, data + static_cast<size_t>(image.width) * image.height * 3);
  stbi_image_free(data);
  return image;
}

// Hue in degrees, saturation and value in [0, 1].
void hsv(float r, float g, float b, float& h, float& s, float& v) {
  const float hi = std::max({r, g, b}), lo = std::min({r, g, b});
  v = hi;
  s = hi > 0.0f ? (hi - lo) / hi : 0.0f;
  if (hi == lo) {
    h = 0.0f;
  } else if (hi == r) {
    h = 60.0f * std::fmod((g - b) / (hi - lo) + 6.0f, 6.0f);
  } else if (hi == g) {
    h = 60.0f * ((b - r) / (hi - lo) + 2.0f);
  } else {
    h = 60.0f * ((r - g) / (hi - lo) + 4.0f);
  }
}

// The lights are grey, so shading changes a bone's brightness but keeps its hue and most of
// its saturation; nothing else in the viewport (grey floor, teal path, pale joints) shares it.
struct BoneColour {
  float hue, saturation;
  BoneColour() {
    const glm::vec3 c = ks::render::SkeletonStyle{}.bone_colour;
    float value = 0.0f;
    hsv(c.r, c.g, c.b, hue, saturation, value);
  }
  bool matches(const unsigned char* p) const {
    float h, s, v;
    hsv(p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, h, s, v);
    const float dh = std::min(std::abs(h - hue), 360.0f - std::abs(h - hue));
    return dh < 10.0f && s > 0.6f * saturation && v > 0.12f;
  }
};

// Where the bone-coloured pixels are.
struct BonePixels {
  int inside = 0;   // inside the viewport
  int outside = 0;  // anywhere else in the window
  float min_x = INFINITY, max_x = -INFINITY, min_y = INFINITY, max_y = -INFINITY;
};

BonePixels find_bones(const Image& image, const ks::ui::Rect& viewport) {
  const BoneColour bone;
  BonePixels found;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (!bone.matches(image.at(x, y))) continue;
      if (!viewport.contains(static_cast<float>(x), static_cast<float>(y))) {
        ++found.outside;
        continue;
      }
      ++found.inside;
      found.min_x = std::min(found.min_x, static_cast<float>(x));
      found.max_x = std::max(found.max_x, static_cast<float>(x));
      found.min_y = std::min(found.min_y, static_cast<float>(y));
      found.max_y = std::max(found.max_y, static_cast<float>(y));
    }
  }
  return found;
}

// A screenshot of a dancer: many colours, bones inside the viewport and none elsewhere, the
// figure big enough and near the middle of the viewport.
void check_dancer_is_shown(const fs::path& png) {
  const Image image = load_png(png);
  REQUIRE_MESSAGE(image.width > 0, png.string() << " is missing or not a PNG");
  REQUIRE(image.height > 0);

  std::set<unsigned> colours;
  for (size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
    colours.insert(image.rgb[i] << 16 | image.rgb[i + 1] << 8 | image.rgb[i + 2]);
  }
  CHECK_MESSAGE(colours.size() > 100, "the screenshot is (nearly) blank");

  const ks::ui::Rect viewport =
      ks::ui::default_layout(static_cast<float>(image.width), static_cast<float>(image.height),
                             1.0f, kMenuBarHeight)
          .viewport;
  const BonePixels bones = find_bones(image, viewport);
  MESSAGE("bone pixels: " << bones.inside << " in the viewport, " << bones.outside << " outside");
  REQUIRE_MESSAGE(bones.inside > 2000, "the skeleton is not drawn in the viewport");
  CHECK_MESSAGE(bones.outside < bones.inside / 100, "bone-coloured pixels outside the viewport");

  const float height = bones.max_y - bones.min_y;
  const float centre_x = (bones.min_x + bones.max_x) * 0.5f;
  const float centre_y = (bones.min_y + bones.max_y) * 0.5f;
  MESSAGE("dancer: " << height << " px tall, centred at (" << centre_x << ", " << centre_y
                     << ") in a viewport at (" << viewport.x << ", " << viewport.y << ") of "
                     << viewport.width << " x " << viewport.height);
  CHECK_MESSAGE(height > 0.3f * viewport.height, "the dancer is too small in the viewport");
  CHECK(std::abs(centre_x - (viewport.x + 0.5f * viewport.width)) < 0.25f * viewport.width);
  CHECK(std::abs(centre_y - (viewport.y + 0.5f * viewport.height)) < 0.25f * viewport.height);
}

// The finished analysis fills the panel's three stage bars (ImGui's progress colour).
void check_analysis_bars_are_full(const fs::path& png) {
  const Image image = load_png(png);
  REQUIRE(image.width > 0);
  const ks::ui::Rect panel = ks::ui::default_layout(static_cast<float>(image.width),
                                                    static_cast<float>(image.height), 1.0f)
                                 .analysis;
  int bar_pixels = 0;
  for (int y = static_cast<int>(panel.y); y < static_cast<int>(panel.y + panel.height); ++y) {
    for (int x = static_cast<int>(panel.x); x < static_cast<int>(panel.x + panel.width); ++x) {
      const unsigned char* p = image.at(x, y);
      // ImGuiCol_PlotHistogram of the dark style: (0.90, 0.70, 0.00).
      if (std::abs(p[0] - 230) < 12 && std::abs(p[1] - 179) < 12 && p[2] < 20) ++bar_pixels;
    }
  }
  MESSAGE("analysis bar pixels: " << bar_pixels);
  CHECK_MESSAGE(bar_pixels > 3 * 150 * 12, "the analysis panel does not show three full bars");
}

// The timeline shows the composed dance: segments in at least two of the clips' colours (each a
// sizeable area) and at least two cut markers (columns of the marker colour as tall as the
// strip). `clip_names` are the analysed clips in order, which decide the colours.
void check_timeline_shows_the_dance(const fs::path& png,
                                    const std::vector<std::string>& clip_names) {
  const Image image = load_png(png);
  REQUIRE(image.width > 0);
  const ks::ui::Rect panel = ks::ui::default_layout(static_cast<float>(image.width),
                                                    static_cast<float>(image.height), 1.0f)
                                 .timeline;
  const ks::ui::ClipColours colours = ks::ui::clip_colours(clip_names);
  std::vector<int> pixels(colours.colours.size(), 0);
  std::vector<int> marker_column(static_cast<size_t>(image.width), 0);
  const int x0 = static_cast<int>(panel.x), x1 = static_cast<int>(panel.x + panel.width);
  const int y0 = static_cast<int>(panel.y), y1 = static_cast<int>(panel.y + panel.height);
  for (int y = y0; y < y1 && y < image.height; ++y) {
    for (int x = x0; x < x1 && x < image.width; ++x) {
      const unsigned char* p = image.at(x, y);
      for (size_t c = 0; c < colours.colours.size(); ++c) {
        const ks::ui::SegmentColour& want = colours.colours[c];
        if (std::abs(p[0] - want.r * 255.0f) < 4.0f && std::abs(p[1] - want.g * 255.0f) < 4.0f &&
            std::abs(p[2] - want.b * 255.0f) < 4.0f) {
          ++pixels[c];
        }
      }
      // Markers are (235, 235, 240), or (255, 236, 120) for the selected cut; text is pure grey.
      if ((std::abs(p[0] - 235) < 3 && std::abs(p[1] - 235) < 3 && std::abs(p[2] - 240) < 3) ||
          (p[0] > 250 && std::abs(p[1] - 236) < 3 && std::abs(p[2] - 120) < 3)) {
        ++marker_column[static_cast<size_t>(x)];
      }
    }
  }
  int coloured_segments = 0;
  for (size_t c = 0; c < pixels.size(); ++c) {
    MESSAGE("timeline pixels of " << clip_names[c] << ": " << pixels[c]);
    if (pixels[c] > 1500) ++coloured_segments;
  }
  CHECK_MESSAGE(coloured_segments >= 2, "the timeline does not show segments of two clips");
  int markers = 0;
  for (int x = x0 + 1; x < x1 && x < image.width; ++x) {
    const bool tall = marker_column[static_cast<size_t>(x)] >= 25;
    const bool was_tall = marker_column[static_cast<size_t>(x) - 1] >= 25;
    if (tall && !was_tall) ++markers;
  }
  MESSAGE("cut markers on the timeline: " << markers);
  CHECK_MESSAGE(markers >= 2, "the timeline shows no cut markers");
}

}  // namespace

TEST_CASE("the default library shows a dancer in the viewport") {
  if (!have_xvfb()) return;
  REQUIRE_MESSAGE(fs::exists(fs::path(KS_CMU_BVH) / "01_01.bvh"),
                  "the default library " KS_CMU_BVH " is missing (assimp-testmodels)");
  const fs::path png = fs::path(KS_APP_TEST_DIR) / "default_library.png";
  const fs::path log = fs::path(KS_APP_TEST_DIR) / "default_library.log";
  const int status = run_app_under_xvfb("", png, log);
  const std::string errors = read_text(log);
  CHECK_MESSAGE(status == 0, "kinesphere exited with " << status << ": " << errors);
  check_dancer_is_shown(png);
  check_analysis_bars_are_full(png);
  // The dancer plays the composed dance, shown on the timeline.
  CHECK_MESSAGE(contains(errors, "composed a dance of 12 transitions"), errors);
  CHECK_MESSAGE(!contains(errors, "cannot be played"), errors);
  CHECK_MESSAGE(contains(errors, "graphs rebuilt in"), errors);
  check_timeline_shows_the_dance(png, {"01_01", "01_03", "Boxing_Toes"});
}

TEST_CASE("the analysis is saved, and the next start loads it instead of analysing again") {
  if (!have_xvfb()) return;
  const fs::path cache = fs::path(KS_APP_TEST_DIR) / "cache_reuse";
  fs::remove_all(cache);
  const std::string environment = "XDG_CACHE_HOME=" + quoted(cache.string()) + " ";
  const fs::path png = fs::path(KS_APP_TEST_DIR) / "cache_reuse.png";
  const fs::path log = fs::path(KS_APP_TEST_DIR) / "cache_reuse.log";

  int status = run_app_under_xvfb("", png, log, environment);
  std::string errors = read_text(log);
  CHECK_MESSAGE(status == 0, errors);
  CHECK_MESSAGE(contains(errors, "analysed 3 clips"), errors);
  CHECK(ksa_files(cache) == 1);

  status = run_app_under_xvfb("", png, log, environment);
  errors = read_text(log);
  CHECK_MESSAGE(status == 0, errors);
  CHECK_MESSAGE(contains(errors, "loaded the saved analysis of 3 clips"), errors);
  check_analysis_bars_are_full(png);

  // A damaged file is reported and made again.
  for (const auto& entry : fs::recursive_directory_iterator(cache)) {
    if (entry.path().extension() == ".ksa") std::ofstream(entry.path()) << "damaged";
  }
  status = run_app_under_xvfb("", png, log, environment);
  errors = read_text(log);
  CHECK_MESSAGE(status == 0, errors);
  CHECK_MESSAGE(contains(errors, "could not be used"), errors);
  CHECK_MESSAGE(contains(errors, "analysed 3 clips"), errors);
  check_dancer_is_shown(png);
  fs::remove_all(cache);
}

TEST_CASE("a folder of broken BVH files beside a good clip: the analysis skips them") {
  if (!have_xvfb()) return;
  const fs::path png = fs::path(KS_APP_TEST_DIR) / "bad_corpus.png";
  const fs::path log = fs::path(KS_APP_TEST_DIR) / "bad_corpus.log";
  const int status = run_app_under_xvfb(
      quoted(KS_BAD_BVH) + " " + quoted((fs::path(KS_CMU_BVH) / "Boxing_Toes.bvh").string()), png,
      log);
  const std::string errors = read_text(log);
  CHECK_MESSAGE(status == 0, "kinesphere exited with " << status << ": " << errors);
  CHECK_MESSAGE(contains(errors, "truncated_data.bvh"), errors);
  CHECK_MESSAGE(contains(errors, " 1 clip ("), errors);
  check_dancer_is_shown(png);
  check_analysis_bars_are_full(png);
}

TEST_CASE("closing the window while the analysis runs cancels it and exits at once") {
  if (!have_xvfb()) return;
  // A library that takes seconds to analyse: the licensed dance corpus when it is here (read in
  // place), else the CMU samples sixteen times over (four times over, 12 clips, were analysed
  // and saved within the first frame on an idle machine: 1.3 s).
  const fs::path dance = fs::path(KS_SHARED_MOCAP) / "bandai1" / "data";
  std::string library;
  if (fs::is_directory(dance)) {
    library = quoted(dance.string());
  } else {
    for (int i = 0; i < 16; ++i) library += quoted(KS_CMU_BVH) + " ";
  }
  const fs::path cache = fs::path(KS_APP_TEST_DIR) / "cache_close";
  fs::remove_all(cache);
  const fs::path log = fs::path(KS_APP_TEST_DIR) / "close_while_running.log";
  const auto start = std::chrono::steady_clock::now();
  const int status = run_under_xvfb(library + " --frames 1", log,
                                    "XDG_CACHE_HOME=" + quoted(cache.string()) + " ");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string errors = read_text(log);
  MESSAGE("kinesphere ran for " << seconds << " s: " << errors);
  CHECK_MESSAGE(status == 0, "kinesphere exited with " << status << ": " << errors);
  CHECK_MESSAGE(contains(errors, "analysis cancelled"), errors);
  CHECK(ksa_files(cache) == 0);  // a cancelled analysis is never saved
  CHECK(seconds < 60.0);
  fs::remove_all(cache);
}

TEST_CASE("a tiny window still draws, and the program survives it") {
  if (!have_xvfb()) return;
  const fs::path png = fs::path(KS_APP_TEST_DIR) / "tiny_window.png";
  const fs::path log = fs::path(KS_APP_TEST_DIR) / "tiny_window.log";
  const int status = run_app_under_xvfb("--window 200x150", png, log);
  CHECK_MESSAGE(status == 0, "kinesphere exited with " << status << ": " << read_text(log));
  const Image image = load_png(png);
  REQUIRE_MESSAGE(image.width == 200, png.string() << " is missing or has the wrong size");
  CHECK(image.height == 150);
  std::set<unsigned> colours;
  for (size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
    colours.insert(image.rgb[i] << 16 | image.rgb[i + 1] << 8 | image.rgb[i + 2]);
  }
  CHECK_MESSAGE(colours.size() > 20, "the tiny window is blank");
}

TEST_CASE("a file that does not load is reported and the good clips still play") {
  if (!have_xvfb()) return;
  const fs::path folder = fs::path(KS_APP_TEST_DIR) / "bad_input";
  fs::create_directories(folder);
  const fs::path broken = folder / "broken.bvh";
  std::ofstream(broken) << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n";
  const fs::path missing = folder / "no_such_clip.bvh";
  const fs::path png = folder / "bad_input.png";
  const fs::path log = folder / "bad_input.log";

  const int status =
      run_app_under_xvfb(quoted(broken.string()) + " " + quoted(missing.string()) + " " +
                             quoted((fs::path(KS_CMU_BVH) / "Boxing_Toes.bvh").string()),
                         png, log);
  const std::string errors = read_text(log);
  CHECK_MESSAGE(status == 0, "kinesphere exited with " << status << ": " << errors);
  CHECK_MESSAGE(errors.find("broken.bvh") != std::string::npos, errors);
  CHECK_MESSAGE(errors.find("no_such_clip.bvh") != std::string::npos, errors);
  check_dancer_is_shown(png);
}

TEST_CASE("an OpenGL older than 3.3 core is refused with a message") {
  if (!have_xvfb()) return;
  // Xvfb's GLX is Mesa's; this makes it offer OpenGL 2.1 only.
  const fs::path png = fs::path(KS_APP_TEST_DIR) / "old_gl.png";
  const fs::path log = fs::path(KS_APP_TEST_DIR) / "old_gl.log";
  const int status = run_app_under_xvfb("", png, log, "MESA_GL_VERSION_OVERRIDE=2.1 ");
  const std::string errors = read_text(log);
  CHECK(status == 1);
  CHECK_MESSAGE(errors.find("cannot create an OpenGL 3.3 core window") != std::string::npos,
                errors);
  CHECK_FALSE(fs::exists(png));
}

TEST_CASE("without a display the program says so and fails") {
  const fs::path png = fs::path(KS_APP_TEST_DIR) / "no_display.png";
  const fs::path log = fs::path(KS_APP_TEST_DIR) / "no_display.log";
  fs::remove(png);
  const int status = run("env -u DISPLAY -u WAYLAND_DISPLAY " + quoted(KS_DESKTOP_APP) +
                         " --screenshot " + quoted(png.string()) + " 2> " + quoted(log.string()));
  const std::string errors = read_text(log);
  CHECK(status == 1);
  CHECK_MESSAGE(errors.find("cannot open a window") != std::string::npos, errors);
  CHECK_FALSE(fs::exists(png));
}

int main(int argc, char** argv) {
  doctest::Context context(argc, argv);
  const int result = context.run();
  if (context.shouldExit() || result != 0) return result;
  if (!have_xvfb()) {
    std::puts(
        "skipped: xvfb-run is not installed (Debian package xvfb), so the desktop program "
        "cannot draw here");
    return 77;
  }
  return 0;
}

TEST_CASE("a project made by kinesphere-cli synth opens with its dance and its history") {
  if (!have_xvfb()) return;
  const fs::path folder = fs::path(KS_APP_TEST_DIR) / "project_open";
  fs::remove_all(folder);
  fs::create_directories(folder);
  const fs::path ksa = folder / "cmu.ksa", project = folder / "duet.json";
  const std::string cli = quoted(KS_CLI) + " ";
  REQUIRE(run(cli + "analyze " + quoted(KS_CMU_BVH) + " -o " + quoted(ksa.string()) +
              " 2> /dev/null") == 0);
  // Two dances into the same composition: the first becomes its undo step.
  for (const char* seed : {"3", "4"}) {
    REQUIRE(run(cli + "synth " + quoted(ksa.string()) + " --transitions 5 --seed " + seed + " -o " +
                quoted((folder / "dance.json").string()) + " --project " +
                quoted(project.string()) + " 2> /dev/null") == 0);
  }
  const fs::path png = folder / "project_open.png";
  const fs::path log = folder / "project_open.log";
  const std::string environment = "XDG_CACHE_HOME=" + quoted(kTestCache.string()) +
                                  " XDG_CONFIG_HOME=" + quoted((folder / "config").string()) + " ";
  const int status = run_app_under_xvfb(quoted(project.string()), png, log, environment);
  const std::string errors = read_text(log);
  CHECK_MESSAGE(status == 0, "kinesphere exited with " << status << ": " << errors);
  CHECK_MESSAGE(contains(errors, "opened project " + project.string()), errors);
  CHECK_MESSAGE(contains(errors, "restored dance \"dance\" of the project: 5 transitions"), errors);
  CHECK_MESSAGE(contains(errors, "1 undo and 0 redo steps"), errors);
  CHECK_MESSAGE(contains(errors, "composed a dance of 5 transitions"), errors);
  CHECK_MESSAGE(!contains(errors, "cannot be played"), errors);
  check_dancer_is_shown(png);
  // A missing project is reported, and the program still starts.
  const fs::path missing = folder / "missing.json";
  CHECK(run_app_under_xvfb(quoted(missing.string()), png, log, environment) == 0);
  CHECK_MESSAGE(contains(read_text(log), "missing.json"), read_text(log));
}
