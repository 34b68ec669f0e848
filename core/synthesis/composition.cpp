#include "core/synthesis/composition.h"

#include <algorithm>
#include <string>

namespace ks {

CompositionTransition transition_from_candidate(const CandidateTable& t, int64_t row,
                                                double score) {
  CompositionTransition tr;
  tr.candidate_row = row;
  tr.src_clip = t.src_clip[row];
  tr.src_frame = t.src_frame[row];
  tr.dst_clip = t.dst_clip[row];
  tr.dst_frame = t.dst_frame[row];
  tr.theta = t.theta[row];
  tr.x0 = t.x0[row];
  tr.z0 = t.z0[row];
  tr.score = score;
  return tr;
}

int64_t Composition::frame_count() const {
  int64_t n = 0;
  for (const CompositionSegment& s : segments) n += s.length();
  return n;
}

Status validate_composition(const Composition& c, std::span<const int32_t> frame_counts) {
  const int32_t clips = static_cast<int32_t>(frame_counts.size());
  if (c.segments.empty()) {
    if (!c.transitions.empty()) return Error{"composition: transitions without segments"};
    return Ok{};
  }
  if (c.transitions.size() + 1 != c.segments.size()) {
    return Error{"composition: " + std::to_string(c.segments.size()) + " segments need " +
                 std::to_string(c.segments.size() - 1) + " transitions, found " +
                 std::to_string(c.transitions.size())};
  }
  for (size_t k = 0; k < c.segments.size(); ++k) {
    const CompositionSegment& s = c.segments[k];
    const std::string where = "composition: segment " + std::to_string(k);
    if (s.clip < 0 || s.clip >= clips) {
      return Error{where + " names clip " + std::to_string(s.clip) + ", but there are " +
                   std::to_string(clips) + " clips"};
    }
    if (s.first < 0 || s.last < s.first || s.last >= frame_counts[s.clip]) {
      return Error{where + " has frames " + std::to_string(s.first) + " to " +
                   std::to_string(s.last) + ", outside clip " + std::to_string(s.clip) + "'s " +
                   std::to_string(frame_counts[s.clip]) + " frames or ending before it starts"};
    }
  }
  for (size_t k = 0; k < c.transitions.size(); ++k) {
    const CompositionTransition& t = c.transitions[k];
    const CompositionSegment& a = c.segments[k];
    const CompositionSegment& b = c.segments[k + 1];
    if (t.src_clip != a.clip || t.src_frame != a.last || t.dst_clip != b.clip ||
        t.dst_frame + 1 != b.first) {
      return Error{"composition: transition " + std::to_string(k) +
                   " does not join the segments around it"};
    }
  }
  return Ok{};
}

std::vector<int64_t> segment_start_frames(const Composition& c) {
  std::vector<int64_t> starts(c.segments.size() + 1, 0);
  for (size_t k = 0; k < c.segments.size(); ++k) starts[k + 1] = starts[k] + c.segments[k].length();
  return starts;
}

CompositionLocation locate_frame(const Composition& c, std::span<const int64_t> starts,
                                 int64_t frame) {
  if (c.segments.empty() || starts.size() != c.segments.size() + 1 || frame < 0 ||
      frame >= starts.back()) {
    return {};
  }
  const auto it = std::upper_bound(starts.begin(), starts.end(), frame);
  const int32_t k = static_cast<int32_t>(it - starts.begin()) - 1;
  const CompositionSegment& s = c.segments[k];
  return {k, s.clip, static_cast<int32_t>(s.first + (frame - starts[k]))};
}

CompositionEditor::CompositionEditor(std::vector<int32_t> frame_counts, int history_limit)
    : frame_counts_(std::move(frame_counts)),
      history_limit_(static_cast<size_t>(std::max(1, history_limit))) {}

Status CompositionEditor::commit(Composition next) {
  if (Status s = validate_composition(next, frame_counts_); !s) return s;
  undo_.push_back(std::move(current_));
  if (undo_.size() > history_limit_) undo_.erase(undo_.begin());
  redo_.clear();
  current_ = std::move(next);
  return Ok{};
}

Status CompositionEditor::set(Composition composition) {
  return commit(std::move(composition));
}

Status CompositionEditor::start(const CompositionSegment& segment) {
  Composition next;
  next.segments.push_back(segment);
  return commit(std::move(next));
}

namespace {

// Appends in place; the caller validates the result.
Status append_to(Composition& c, const CompositionTransition& t, int32_t last_frame) {
  if (c.segments.empty()) return Error{"composition: nothing to append to"};
  CompositionSegment& tail = c.segments.back();
  if (t.src_clip != tail.clip || t.src_frame < tail.first) {
    return Error{"composition: the transition does not leave the last segment"};
  }
  tail.last = t.src_frame;
  c.transitions.push_back(t);
  c.segments.push_back({t.dst_clip, t.dst_frame + 1, last_frame});
  return Ok{};
}

}  // namespace

Status CompositionEditor::append(const CompositionTransition& transition, int32_t last_frame) {
  Composition next = current_;
  if (Status s = append_to(next, transition, last_frame); !s) return s;
  return commit(std::move(next));
}

Status CompositionEditor::truncate(int32_t segment_count) {
  if (segment_count < 1 || static_cast<size_t>(segment_count) > current_.segments.size()) {
    return Error{"composition: cannot keep " + std::to_string(segment_count) + " of " +
                 std::to_string(current_.segments.size()) + " segments"};
  }
  Composition next = current_;
  next.segments.resize(segment_count);
  next.transitions.resize(segment_count - 1);
  return commit(std::move(next));
}

Status CompositionEditor::replace_transition(int32_t cut, const CompositionTransition& transition,
                                             int32_t last_frame) {
  if (cut < 0 || static_cast<size_t>(cut) >= current_.transitions.size()) {
    return Error{"composition: no cut " + std::to_string(cut)};
  }
  Composition next = current_;
  next.segments.resize(cut + 1);
  next.transitions.resize(cut);
  if (Status s = append_to(next, transition, last_frame); !s) return s;
  return commit(std::move(next));
}

Status CompositionEditor::edit(const std::function<Status(Composition&)>& change) {
  Composition next = current_;
  if (Status s = change(next); !s) return s;
  return commit(std::move(next));
}

bool CompositionEditor::undo() {
  if (undo_.empty()) return false;
  redo_.push_back(std::move(current_));
  current_ = std::move(undo_.back());
  undo_.pop_back();
  return true;
}

bool CompositionEditor::redo() {
  if (redo_.empty()) return false;
  undo_.push_back(std::move(current_));
  current_ = std::move(redo_.back());
  redo_.pop_back();
  return true;
}

Status CompositionEditor::restore(Composition current, std::vector<Composition> undo,
                                  std::vector<Composition> redo) {
  if (Status s = validate_composition(current, frame_counts_); !s) return s;
  for (size_t k = 0; k < undo.size(); ++k) {
    if (Status s = validate_composition(undo[k], frame_counts_); !s) {
      return Error{"undo step " + std::to_string(k + 1) + ": " + s.error().message};
    }
  }
  for (size_t k = 0; k < redo.size(); ++k) {
    if (Status s = validate_composition(redo[k], frame_counts_); !s) {
      return Error{"redo step " + std::to_string(k + 1) + ": " + s.error().message};
    }
  }
  if (undo.size() > history_limit_) {
    undo.erase(undo.begin(), undo.end() - static_cast<std::ptrdiff_t>(history_limit_));
  }
  current_ = std::move(current);
  undo_ = std::move(undo);
  redo_ = std::move(redo);
  return Ok{};
}

}  // namespace ks
