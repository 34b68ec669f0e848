#include "tests/app/x_session.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <doctest/doctest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>
#include <utility>

#include "core/io/project_file.h"
#include "tests/test_support.h"

extern char** environ;

namespace ks::test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Lets the program draw a frame or two, so that ImGui sees a move before a press and a press
// before a release (it reads input once per frame; llvmpipe on a busy machine draws a frame in
// up to ~100 ms).
void pause_a_frame() {
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// This process's environment less the variables that start with one of `dropped`.
std::vector<std::string> environment_without(const std::vector<std::string>& dropped) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string var = *e;
    bool keep = true;
    for (const std::string& d : dropped) keep = keep && var.rfind(d, 0) != 0;
    if (keep) env.push_back(var);
  }
  return env;
}

// Starts `argv` with `env`, stdin from /dev/null and stdout, stderr to `output` ("" for
// /dev/null); returns the pid or -1.
pid_t spawn(const std::vector<std::string>& argv, const std::vector<std::string>& env,
            const std::string& output) {
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
  const std::string out = output.empty() ? "/dev/null" : output;
  posix_spawn_file_actions_addopen(&files, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, 1, 2);
  std::vector<char*> args, vars;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  for (const std::string& v : env) vars.push_back(const_cast<char*>(v.c_str()));
  vars.push_back(nullptr);
  pid_t pid = -1;
  const int failed = posix_spawnp(&pid, args[0], &files, nullptr, args.data(), vars.data());
  posix_spawn_file_actions_destroy(&files);
  return failed == 0 ? pid : -1;
}

// The first line a shell command prints, or empty.
std::string first_line(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return "";
  char line[512] = {};
  const bool read = std::fgets(line, sizeof line, pipe) != nullptr;
  pclose(pipe);
  std::string s = read ? line : "";
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

// Ends `pid` (SIGTERM, then SIGKILL after `grace` seconds) and reaps it.
void stop(pid_t pid, double grace) {
  if (pid <= 0) return;
  kill(pid, SIGTERM);
  const Clock::time_point start = Clock::now();
  while (waitpid(pid, nullptr, WNOHANG) == 0) {
    if (seconds_since(start) > grace) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace

bool XSession::available() {
  return std::system("command -v Xvfb > /dev/null 2>&1 && command -v xdotool > /dev/null 2>&1") ==
         0;
}

XSession::XSession(const std::string& program, XSessionOptions options)
    : options_(std::move(options)) {
  fs::create_directories(options_.folder);
  if (options_.cache.empty()) options_.cache = options_.folder / "cache";
  state_file_ = options_.folder / "state.json";
  log_file_ = options_.folder / "kinesphere.log";
  fs::remove(state_file_);
  if (start_server()) start_program(program);
}

XSession::~XSession() {
  if (program_ > 0 && exit_code_ < 0) stop(program_, 3.0);
  stop(server_, 3.0);
}

// Xvfb picks a free display and writes its number to the pipe (-displayfd).
bool XSession::start_server() {
  int fds[2];
  if (pipe(fds) != 0) {
    failure_ = "cannot make a pipe for Xvfb";
    return false;
  }
  server_ = spawn({"Xvfb", "-displayfd", std::to_string(fds[1]), "-screen", "0", "1600x900x24",
                   "-nolisten", "tcp"},
                  environment_without({}), "");
  close(fds[1]);
  std::string number;
  pollfd wait{fds[0], POLLIN, 0};
  char c = 0;
  while (server_ > 0 && poll(&wait, 1, 10000) > 0 && read(fds[0], &c, 1) == 1 && c != '\n') {
    number += c;
  }
  close(fds[0]);
  if (number.empty()) {
    failure_ = "Xvfb did not start (no display number within 10 s)";
    return false;
  }
  display_ = ":" + number;
  return true;
}

bool XSession::start_program(const std::string& program) {
  std::vector<std::string> env =
      environment_without({"DISPLAY=", "HOME=", "XDG_CACHE_HOME=", "XDG_CONFIG_HOME="});
  env.push_back("DISPLAY=" + display_);
  env.push_back("HOME=" + options_.folder.string());
  env.push_back("XDG_CACHE_HOME=" + options_.cache.string());
  std::vector<std::string> argv{program};
  argv.insert(argv.end(), options_.arguments.begin(), options_.arguments.end());
  argv.insert(argv.end(), {"--state-out", state_file_.string()});
  program_ = spawn(argv, env, log_file_.string());
  if (program_ <= 0) {
    failure_ = "cannot start " + program;
    return false;
  }
  // The window, for focus and for the clicks' coordinates.
  const Clock::time_point start = Clock::now();
  while (window_.empty() && seconds_since(start) < 15.0 && running()) {
    window_ =
        first_line("DISPLAY=" + display_ + " xdotool search --name '^Kinesphere' 2>/dev/null");
    if (window_.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (window_.empty()) {
    failure_ = "the program's window did not appear within 15 s; its log:\n" + log();
    return false;
  }
  xdotool("windowfocus " + window_);  // no window manager: the keyboard goes where focus is
  return true;
}

nlohmann::json XSession::state() const {
  std::ifstream in(state_file_);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return j.is_object() ? j : nlohmann::json::object();
}

bool XSession::wait_for(const std::string& what,
                        const std::function<bool(const nlohmann::json&)>& holds, double seconds) {
  const Clock::time_point start = Clock::now();
  while (seconds_since(start) < seconds) {
    if (holds(state())) return true;
    if (!running()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (holds(state())) return true;
  nlohmann::json last = state();
  last.erase("items");
  const std::string why = running() ? "not within " + std::to_string(seconds) + " s"
                                    : "the program exited with code " + std::to_string(exit_code_);
  FAIL_CHECK("waited for " << what << ": " << why << "\nlast state: " << last.dump()
                           << "\nprogram log:\n"
                           << log());
  return false;
}

std::string XSession::window_title() const {
  if (window_.empty()) return "";
  return first_line("DISPLAY=" + display_ + " xdotool getwindowname " + window_ + " 2>/dev/null");
}

bool XSession::xdotool(const std::string& arguments) const {
  return std::system(
             ("DISPLAY=" + display_ + " xdotool " + arguments + " > /dev/null 2>&1").c_str()) == 0;
}

// Held down for a frame: ImGui reads the keys' state once per frame, so a press and release
// between two frames would go unseen.
bool XSession::key(const std::string& keys) {
  bool sent = xdotool("keydown " + quoted(keys));
  pause_a_frame();
  sent &= xdotool("keyup " + quoted(keys));
  pause_a_frame();
  return sent;
}

bool XSession::type(const std::string& text) {
  const bool sent = xdotool("type --delay 30 " + quoted(text));
  pause_a_frame();
  return sent;
}

// Where the program drew `item`, once it has stayed there for a frame (a popup's first frame
// measures it off its final place); false when it has not within 5 s.
bool XSession::settled_place(const std::string& item, int& x, int& y) {
  int last_x = -1, last_y = -1;
  const Clock::time_point start = Clock::now();
  while (seconds_since(start) < 5.0) {
    const nlohmann::json items = state().value("items", nlohmann::json::object());
    int now_x = -1, now_y = -1;
    if (items.contains(item)) {
      now_x = static_cast<int>(items[item][0].get<double>());
      now_y = static_cast<int>(items[item][1].get<double>());
    }
    if (now_x >= 0 && now_x == last_x && now_y == last_y) {
      x = now_x;
      y = now_y;
      return true;
    }
    last_x = now_x;
    last_y = now_y;
    pause_a_frame();
  }
  return false;
}

bool XSession::click(const std::string& item, bool ctrl) {
  int x = 0, y = 0;
  if (!settled_place(item, x, y)) {
    FAIL_CHECK("the program has not drawn '" << item << "' in one place within 5 s (noted: "
                                             << state().value("items", nlohmann::json()).dump()
                                             << ")");
    return false;
  }
  bool sent =
      xdotool("mousemove --window " + window_ + " " + std::to_string(x) + " " + std::to_string(y));
  pause_a_frame();
  if (ctrl) sent &= xdotool("keydown ctrl");
  pause_a_frame();
  sent &= xdotool("mousedown 1");
  pause_a_frame();
  sent &= xdotool("mouseup 1");
  pause_a_frame();
  if (ctrl) sent &= xdotool("keyup ctrl");
  pause_a_frame();
  return sent;
}

bool XSession::set_slider(const std::string& item, const std::string& value) {
  return click(item, true) && key("ctrl+a") && type(value) && key("Return");
}

bool XSession::running() {
  if (program_ <= 0 || exit_code_ >= 0) return false;
  int status = 0;
  if (waitpid(program_, &status, WNOHANG) != program_) return true;
  exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return false;
}

int XSession::wait_for_exit(double seconds) {
  const Clock::time_point start = Clock::now();
  while (running() && seconds_since(start) < seconds) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return running() ? -1 : exit_code_;
}

std::string XSession::log() const {
  std::ifstream in(log_file_);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path cmu_project_folder(const std::string& name) {
  const fs::path folder = fs::path(KS_APP_TEST_DIR) / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  Project p;
  p.library = {cmu_bvh("01_01.bvh"), cmu_bvh("01_03.bvh")};
  REQUIRE(save_project(p, (folder / "p.json").string()).ok());
  return folder;
}

}  // namespace ks::test
