#pragma once
// The real kinesphere program on a private Xvfb server, driven with real X input (xdotool),
// for tests of what a user does: keys, clicks, typing into fields. A test waits on what the
// program shows (its --state-out file, app/desktop/state_report.h, and its window title) and
// fails with a clear message, the last state and the program's log when it does not come.
//
// Each session starts its own X server on a free display (Xvfb -displayfd), so sessions never
// share a display; CTest still runs these tests under RESOURCE_LOCK xvfb with the other GL
// tests, which keeps the machine's two cores for one drawing program at a time.

#include <sys/types.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ks::test {

/// What a session's program is started with.
struct XSessionOptions {
  /// The program's arguments before --state-out (a project, clips, --window, ...).
  std::vector<std::string> arguments;
  /// The folder for the state file, the log, and HOME and XDG_CACHE_HOME of the program (so it
  /// never reads or writes the user's own files); created when missing.
  std::filesystem::path folder;
  /// The saved-analysis folder (XDG_CACHE_HOME), shared between sessions so an analysis is made
  /// once; empty: inside `folder`.
  std::filesystem::path cache;
};

/// One program on its own X server.
class XSession {
 public:
  /// True when Xvfb and xdotool are installed; the tests skip (exit code 77) when not.
  static bool available();

  /// Starts the server and the program (`program` is the kinesphere executable). Check ok().
  XSession(const std::string& program, XSessionOptions options);
  /// Ends the program (if it still runs) and the server.
  ~XSession();
  XSession(const XSession&) = delete;
  XSession& operator=(const XSession&) = delete;

  /// True when the server and the program started; else why not is in failure().
  bool ok() const { return failure_.empty(); }
  /// Why the session could not start, or empty.
  const std::string& failure() const { return failure_; }

  /// The program's last state (an empty object before the first).
  nlohmann::json state() const;
  /// Waits up to `seconds` until `holds` is true of the state; on timeout records a test failure
  /// that names `what`, with the last state and the end of the program's log, and returns false.
  bool wait_for(const std::string& what, const std::function<bool(const nlohmann::json&)>& holds,
                double seconds = 15.0);
  /// The window's title as X has it (xdotool getwindowname), or empty.
  std::string window_title() const;

  /// Presses keys as xdotool names them, e.g. "ctrl+s" or "Escape", holding them for a frame.
  bool key(const std::string& keys);
  /// Types `text` as keystrokes into the focused field.
  bool type(const std::string& text);
  /// Moves the mouse to the control the program noted as `item` (see ui/item_probe.h) and
  /// clicks it, holding Ctrl with `ctrl` (which turns an ImGui slider into a text field). Waits
  /// until the item stays in one place for a frame; fails the test when it does not within 5 s.
  bool click(const std::string& item, bool ctrl = false);
  /// Ctrl+clicks slider `item`, selects its text and types `value` with Return.
  bool set_slider(const std::string& item, const std::string& value);

  /// Waits up to `seconds` for the program to exit; its exit code, or -1 when it did not.
  int wait_for_exit(double seconds = 10.0);
  /// True while the program runs.
  bool running();
  /// The program's stderr so far.
  std::string log() const;

 private:
  bool xdotool(const std::string& arguments) const;
  bool settled_place(const std::string& item, int& x, int& y);
  bool start_server();
  bool start_program(const std::string& program);

  XSessionOptions options_;
  std::filesystem::path state_file_, log_file_;
  std::string display_;  // ":N"
  std::string window_;   // the program's X window id
  pid_t server_ = -1, program_ = -1;
  int exit_code_ = -1;
  std::string failure_;
};

/// A fresh folder `name` in the tests' binary folder (removed first if a run left it) holding
/// p.json, a saved project of the CMU clips 01_01 and 01_03 and no dance yet.
std::filesystem::path cmu_project_folder(const std::string& name);

}  // namespace ks::test
