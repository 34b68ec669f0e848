#pragma once
// The blind A/B study in the desktop program, without any drawing: the results file and the
// answers already in it, the pair shown now (core/eval/ab_study.h: its seed and which side the
// LMA MG dance is on) and the two dances it is made of, asked of a CompareSession: 25 s each,
// from one start, MG and LMA MG in the pair's order.

#include <string>
#include <vector>

#include "app/desktop/compare_session.h"
#include "core/base/result.h"
#include "core/eval/ab_study.h"

namespace ks::desktop {

/// Seconds of each dance of a pair (the study shows pairs of 20–30 s).
inline constexpr double kAbDanceSeconds = 25.0;

/// A blind A/B study: where its answers go and which pair is shown.
class AbStudyController {
 public:
  /// Starts or continues the study whose answers are in `path` (created with the first answer):
  /// the answers in it are read, and the next pair is the one after the last answered, with the
  /// file's study seed (its first row's) rather than `study_seed`. On error
  /// (a file that is not a results file, named with its line) nothing changes.
  Status open(const std::string& path, uint64_t study_seed);
  /// True once open succeeded.
  bool is_open() const { return !path_.empty(); }
  /// The results file.
  const std::string& path() const { return path_; }
  /// The pair shown now.
  const AbPair& pair() const { return pair_; }
  /// `base` (the panel's policy, blend and weights) with the pair's two sides: MG and LMA MG in
  /// the pair's order, both with the pair's seed, kAbDanceSeconds long, without plans.
  CompareRequest request(CompareRequest base) const;
  /// Writes the answer to the pair shown (taking `seconds`) to the results file and moves on to
  /// the next pair. On a write error the answer is not counted and the pair stays.
  Status answer(AbChoice choice, double seconds);
  /// The answers so far (the file's and this session's).
  const std::vector<AbAnswer>& answers() const { return answers_; }

 private:
  std::string path_;
  uint64_t seed_ = 1;
  AbPair pair_;
  std::vector<AbAnswer> answers_;
};

}  // namespace ks::desktop
