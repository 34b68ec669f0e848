#include "app/cli/terminal_progress.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace ks::cli {

namespace {

std::string bar(const char* name, const StageProgress& stage) {
  constexpr int kWidth = 16;
  const int filled = static_cast<int>(stage.fraction() * kWidth + 0.5);
  return std::string(name) + " [" + std::string(filled, '#') + std::string(kWidth - filled, '.') +
         "]";
}

}  // namespace

TerminalProgress::TerminalProgress(const AnalysisProgress& progress, bool enabled)
    : progress_(progress) {
  if (!enabled || !::isatty(STDERR_FILENO)) return;
  thread_ = std::thread([this] {
    try {
      while (!stop_.load()) {
        draw();
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
      }
    } catch (...) {
      // The bar is a courtesy: out of memory for its text, it stops drawing (an exception
      // leaving the thread would abort the whole program).
    }
    std::fprintf(stderr, "\r\033[K");
  });
}

TerminalProgress::~TerminalProgress() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

void TerminalProgress::draw() const {
  const std::string line = bar("load", progress_.load) + "  " + bar("posture", progress_.posture) +
                           "  " + bar("lma", progress_.lma);
  std::fprintf(stderr, "\r%s", line.c_str());
  std::fflush(stderr);
}

}  // namespace ks::cli
