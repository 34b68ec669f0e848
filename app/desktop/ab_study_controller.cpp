#include "app/desktop/ab_study_controller.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "core/base/read_file.h"

namespace ks::desktop {

Status AbStudyController::open(const std::string& path, uint64_t study_seed) {
  if (path.empty()) return Error{"the A/B study needs a results file"};
  std::vector<AbAnswer> answers;
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    Result<std::string> text = read_file(path, 64u << 20);
    if (!text) return text.error();
    Result<std::vector<AbAnswer>> read = parse_ab_csv(*text, path);
    if (!read) return read.error();
    answers = std::move(*read);
  }
  // A study continued keeps its own seed (pair k was shown with seed study seed + k − 1).
  if (!answers.empty()) {
    const AbPair& first = answers.front().pair;
    study_seed = first.seed - static_cast<uint64_t>(first.pair - 1);
  }
  int32_t last = 0;
  for (const AbAnswer& a : answers) last = std::max(last, a.pair.pair);
  path_ = path;
  seed_ = study_seed;
  answers_ = std::move(answers);
  pair_ = ab_pair(seed_, last + 1);
  return Ok{};
}

CompareRequest AbStudyController::request(CompareRequest base) const {
  CompareSideSpec lma, mg;
  lma.method = GraphMethod::lmamg;
  mg.method = GraphMethod::mg;
  lma.seed = mg.seed = pair_.seed;
  base.sides = pair_.lma_left ? std::array{lma, mg} : std::array{mg, lma};
  base.seconds = kAbDanceSeconds;
  return base;
}

Status AbStudyController::answer(AbChoice choice, double seconds) {
  if (!is_open()) return Error{"no A/B study is open"};
  AbAnswer a;
  a.pair = pair_;
  a.choice = choice;
  a.seconds = std::max(0.0, seconds);
  if (Status s = append_ab_answer(path_, a); !s) return s;
  answers_.push_back(a);
  pair_ = ab_pair(seed_, pair_.pair + 1);
  return Ok{};
}

}  // namespace ks::desktop
