#include "app/desktop/desktop_options.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

namespace ks::desktop {
namespace {

// A whole number in [low, high] that fills all of `text`.
bool parse_int(std::string_view text, int low, int high, int& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size() && value >= low && value <= high;
}

constexpr int kMaxWindowSide = 16384;

// A project is a .json file (any case); everything else is a clip or a folder of clips.
bool is_project_file(std::string_view arg) {
  if (arg.size() <= 5) return false;
  std::string ext(arg.substr(arg.size() - 5));
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".json";
}

// The member an option naming a file sets, or nullptr for another option.
std::optional<std::string>* file_option(std::string_view arg, DesktopOptions& options) {
  if (arg == "--state-out") return &options.state_out;
  if (arg == "--screenshot") return &options.screenshot;
  if (arg == "--plan") return &options.plan;
  if (arg == "--music") return &options.music;
  if (arg == "--dump-state") return &options.dump_state;
  if (arg == "--compare") return &options.compare;
  if (arg == "--ab-study") return &options.ab_study;
  return nullptr;
}

}  // namespace

const char* usage() {
  return "usage: kinesphere [PROJECT.json | INPUT...] [--screenshot OUT.png] [--frames N]\n"
         "                  [--window WxH] [--sweep-sliders] [--state-out FILE]\n"
         "                  [--autosave-seconds S] [--plan P.json] [--dump-state FILE]\n"
         "                  [--soak SECONDS --soak-folder DIR] [--compare A,B]\n"
         "                  [--ab-study RESULTS.csv] [--music TRACK]\n"
         "  PROJECT.json       a project to open (its library, sliders and dances)\n"
         "  INPUT              BVH files or folders (searched for *.bvh); default: the CMU\n"
         "                     samples in /usr/share/assimp/models/BVH\n"
         "  --screenshot FILE  wait for the analysis, render N frames, save the window as a\n"
         "                     PNG and exit\n"
         "  --frames N         frames to render before the screenshot (default 60); without\n"
         "                     --screenshot, close the window after N frames\n"
         "  --window WxH       window size in screen coordinates (default 1280x720)\n"
         "  --sweep-sliders    move the Posture and Style sliders every frame and report how\n"
         "                     long the graph rebuilds took\n"
         "  --state-out FILE   write what the window shows (title, messages, prompt, dance,\n"
         "                     where some controls are) to FILE as JSON whenever it changes\n"
         "  --autosave-seconds S  autosave a changed session every S seconds (default 30)\n"
         "  --plan P.json      follow this plan (the format synth --plan reads) once the\n"
         "                     library is analysed\n"
         "  --music TRACK      play the dance to this audio file (WAV, FLAC, OGG, MP3) and\n"
         "                     show its waveform and beats on the timeline\n"
         "  --dump-state FILE  at exit, write the session (each dancer's method, rule, plan\n"
         "                     and segments, the sliders) to FILE as JSON\n"
         "  --soak SECONDS     drive the program for SECONDS (sliders, composing, saving,\n"
         "                     reopening, exporting) and report memory, descriptors, frame\n"
         "                     times and GL errors; its files go into --soak-folder DIR\n"
         "  --compare A,B      start with two dancers side by side: two methods (mg,lmamg)\n"
         "                     or two plan files (A.json,B.json)\n"
         "  --ab-study FILE    start the blind A/B study, appending its answers to FILE (CSV)\n";
}

Result<DesktopOptions> parse_options(int argc, const char* const* argv) {
  DesktopOptions options;
  bool frames_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    // The argument after an option is its value.
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (arg == "-h" || arg == "--help") {
      options.help = true;
    } else if (arg == "--sweep-sliders") {
      options.sweep_sliders = true;
    } else if (std::optional<std::string>* file = file_option(arg, options)) {
      const char* path = value();
      if (path == nullptr) return Error{std::string(arg) + " needs a file name"};
      *file = path;
    } else if (arg == "--autosave-seconds" || arg == "--soak") {
      const char* text = value();
      const std::string_view t = text == nullptr ? "" : text;
      double seconds = 0.0;
      const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), seconds);
      if (t.empty() || ec != std::errc() || end != t.data() + t.size() || !std::isfinite(seconds) ||
          seconds < 0.0) {
        return Error{std::string(arg) + ": expected a number of seconds of at least 0, got '" +
                     std::string(t) + "'"};
      }
      (arg == "--soak" ? options.soak_seconds : options.autosave_seconds) = seconds;
    } else if (arg == "--soak-folder") {
      const char* path = value();
      if (path == nullptr) return Error{"--soak-folder needs a folder"};
      options.soak_folder = path;
    } else if (arg == "--frames") {
      const char* text = value();
      if (text == nullptr) return Error{"--frames needs a number"};
      int frames = 0;
      if (!parse_int(text, 1, 1'000'000'000, frames)) {
        return Error{"--frames: expected a whole number of at least 1, got '" + std::string(text) +
                     "'"};
      }
      options.frames = frames;
      frames_given = true;
    } else if (arg == "--window") {
      const char* text = value();
      if (text == nullptr) return Error{"--window needs a size such as 1280x720"};
      const std::string_view size = text;
      const size_t x = size.find('x');
      if (x == std::string_view::npos ||
          !parse_int(size.substr(0, x), 1, kMaxWindowSide, options.window_width) ||
          !parse_int(size.substr(x + 1), 1, kMaxWindowSide, options.window_height)) {
        return Error{"--window: expected WIDTHxHEIGHT with each from 1 to " +
                     std::to_string(kMaxWindowSide) + ", got '" + std::string(size) + "'"};
      }
    } else if (arg.starts_with("-") && arg != "-") {
      return Error{"unknown option '" + std::string(arg) + "'"};
    } else if (is_project_file(arg)) {
      if (options.project) {
        return Error{"only one project can be opened, got '" + *options.project + "' and '" +
                     std::string(arg) + "'"};
      }
      options.project = std::string(arg);
    } else {
      options.inputs.emplace_back(arg);
    }
  }
  if (options.project && !options.inputs.empty()) {
    return Error{"a project brings its own library: give '" + *options.project +
                 "' without clips (add them from File > Add clips...)"};
  }
  if (options.soak_seconds > 0.0 && options.soak_folder.empty()) {
    return Error{"--soak needs --soak-folder DIR for its project, exports and samples"};
  }
  if (options.compare && options.ab_study) {
    return Error{"--compare and --ab-study each start a mode of their own: give one of them"};
  }
  if (options.compare && options.compare->find(',') == std::string::npos) {
    return Error{"--compare: expected two methods or plan files such as mg,lmamg, got '" +
                 *options.compare + "'"};
  }
  options.close_after_frames = frames_given && !options.screenshot;
  return options;
}

}  // namespace ks::desktop
