#include "core/eval/label_regex.h"

#include <algorithm>
#include <cctype>
#include <iterator>

namespace ks {

namespace {

// Thrown by a StepIterator past its budget; caught in search_label, never beyond.
struct StepBudgetSpent {};

// A string iterator that counts every read and move on a shared counter and throws once the
// budget is spent: std::regex's backtracking cannot be interrupted otherwise.
class StepIterator {
 public:
  using iterator_category = std::bidirectional_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  StepIterator() = default;
  StepIterator(const char* at, uint64_t* steps) : at_(at), steps_(steps) {}

  reference operator*() const {
    step();
    return *at_;
  }
  StepIterator& operator++() {
    step();
    ++at_;
    return *this;
  }
  StepIterator operator++(int) {
    StepIterator before = *this;
    ++*this;
    return before;
  }
  StepIterator& operator--() {
    step();
    --at_;
    return *this;
  }
  StepIterator operator--(int) {
    StepIterator before = *this;
    --*this;
    return before;
  }
  bool operator==(const StepIterator& other) const { return at_ == other.at_; }

 private:
  void step() const {
    if (++*steps_ > kMaxLabelSearchSteps) throw StepBudgetSpent{};
  }

  const char* at_ = nullptr;
  uint64_t* steps_ = nullptr;
};

// The pattern's length times the product of its {n}, {n,} and {n,m} counts (the largest of each,
// n + 1 for {n,}), saturated above the bound: an upper bound, up to a constant, of the states
// std::regex builds for it. Braces inside brackets count too, which only overestimates.
uint64_t expanded_size(const std::string& pattern) {
  uint64_t size = pattern.size();
  for (size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '{' || (i > 0 && pattern[i - 1] == '\\')) continue;
    uint64_t largest = 0, number = 0;
    size_t j = i + 1;
    bool open_ended = false;
    for (; j < pattern.size() &&
           (std::isdigit(static_cast<unsigned char>(pattern[j])) || pattern[j] == ',');
         ++j) {
      if (pattern[j] == ',') {
        largest = std::max(largest, number);
        number = 0;
        open_ended = true;
      } else {
        number = std::min<uint64_t>(number * 10 + (pattern[j] - '0'), kMaxLabelPatternStates + 1);
        open_ended = false;
      }
    }
    if (j == pattern.size() || pattern[j] != '}') continue;
    largest = std::max(largest, number) + (open_ended ? 1 : 0);
    size = std::min(size * std::max<uint64_t>(largest, 1), kMaxLabelPatternStates + 1);
  }
  return size;
}

}  // namespace

Result<std::regex> compile_label_regex(const std::string& pattern) {
  const std::string quoted = "labels: regular expression '" + pattern + "'";
  if (pattern.empty()) return Error{"labels: empty regular expression"};
  if (pattern.size() > kMaxLabelPatternBytes) {
    return Error{"labels: regular expression of " + std::to_string(pattern.size()) +
                 " bytes, longer than the " + std::to_string(kMaxLabelPatternBytes) + " accepted"};
  }
  if (expanded_size(pattern) > kMaxLabelPatternStates) {
    return Error{quoted + " repeats too much: its length times its {n,m} counts is over " +
                 std::to_string(kMaxLabelPatternStates)};
  }
  try {
    std::regex re(pattern);
    if (re.mark_count() < 1) {
      return Error{quoted + " has no capture group (the first group is the label)"};
    }
    return re;
  } catch (const std::regex_error& e) {
    return Error{"labels: bad regular expression '" + pattern + "': " + e.what()};
  }
}

Result<std::optional<std::string>> search_label(const std::regex& re, const std::string& pattern,
                                                const std::string& file_name) {
  if (file_name.size() > kMaxLabelSubjectBytes) {
    return Error{"labels: file name '" + file_name.substr(0, 40) + "...' is " +
                 std::to_string(file_name.size()) + " bytes long, longer than the " +
                 std::to_string(kMaxLabelSubjectBytes) + " a label rule is searched in"};
  }
  uint64_t steps = 0;
  const StepIterator begin(file_name.data(), &steps);
  const StepIterator end(file_name.data() + file_name.size(), &steps);
  std::match_results<StepIterator> m;
  try {
    if (!std::regex_search(begin, end, m, re) || m.size() < 2 || !m[1].matched ||
        m[1].length() == 0) {
      return std::optional<std::string>();
    }
    steps = 0;  // reading the group back is not part of the search's budget
    return std::optional<std::string>(m[1].str());
  } catch (const std::regex_error& e) {
    return Error{"labels: regular expression '" + pattern + "' failed on the file name '" +
                 file_name + "': " + e.what()};
  } catch (const StepBudgetSpent&) {
    return Error{"labels: regular expression '" + pattern + "' takes more than " +
                 std::to_string(kMaxLabelSearchSteps) + " steps on the file name '" + file_name +
                 "' (it backtracks too much: make its repeats unambiguous)"};
  }
}

}  // namespace ks
