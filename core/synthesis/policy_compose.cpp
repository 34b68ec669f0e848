// The composer (policy `compose`, policy.h): a receding-horizon beam search over the segment
// graph. Before each cut it searches `horizon` cuts ahead, `beam_width` partial paths per level,
// each step choosing where the current segment ends and which transition leaves it; it keeps the
// first cut of the cheapest path and searches again from there. The cost of a step is the
// weighted sum of compose_options.h's terms, read from compose_costs.h's tables and memory; a
// path's own earlier steps count in its replay and reuse terms as if committed.

#include <algorithm>
#include <cmath>
#include <numeric>
#include <span>
#include <string>
#include <unordered_set>
#include <vector>

#include "core/analysis/kinematic_beats.h"
#include "core/synthesis/compose_costs.h"
#include "core/synthesis/compose_must.h"
#include "core/synthesis/policy_walker.h"

namespace ks::policy_detail {
namespace {

// One cut of a searched path: the segment it ends and the transition it takes.
struct PathStep {
  // Index of the step before it in the previous level, or −1 for the committed dance.
  int parent = -1;
  // Library entry taken at the cut.
  int32_t entry = -1;
  // Nodes where the segment starts and ends (the cut's source).
  int32_t first = 0, cut = 0;
  // Node where the next segment starts.
  int32_t next = 0;
  // Dance frame at which the segment starts.
  int64_t start = 0;
  // Cost of the path up to and including this cut.
  double cost = 0.0;
  // This cut's terms (total: its weighted cost).
  ComposeCutTerms terms;
  // Musts of the plan the path has played, this step's segment included.
  int musts = 0;
  // Warped dance time at which the segment starts and ends, seconds (on music).
  double time = 0.0, end = 0.0;
  int32_t length() const { return cut - first + 1; }
};

// A long replay costs this much on top of its terms: more than any mix of the weighted terms, so
// the composer replays a long span only when every path it sees does.
constexpr double kLongReplayCost = 10.0;
// Each cut still needed to reach the must being pursued costs this much: a hard constraint.
constexpr double kMustCost = 20.0;
// On music, a cut that reaches no beat costs this much: more than a long replay, less than a must.
constexpr double kOffBeatCost = 15.0;

double weighted(const ComposeWeights& w, const ComposeCutTerms& t, double rhythm) {
  return rhythm * t.rhythm + w.style * t.style + w.replay * t.replay + w.reuse * t.reuse +
         w.cut * t.cut + w.match * t.match + w.velocity * t.velocity + w.length * t.length +
         (t.long_replay ? kLongReplayCost : 0.0) + kMustCost * t.must + kOffBeatCost * t.beat;
}

// How much of a stretch of frames replays what the dance played: the recency-weighted sum, and
// the longest run of frames each played within the long-replay window.
struct ReplayScan {
  double weighted = 0.0;
  int32_t run = 0, longest = 0;
};

// How far a segment's length lies outside [lo, hi], as a share of the bound.
double length_term(int32_t length, int lo, int hi) {
  if (length < lo) return static_cast<double>(lo - length) / lo;
  if (length > hi) return static_cast<double>(length - hi) / hi;
  return 0.0;
}

class Composer {
 public:
  Composer(Walker& walker, ComposeCosts& costs, std::vector<MustTarget> musts, int transitions)
      : w_(walker),
        g_(walker.graph()),
        o_(walker.options()),
        costs_(costs),
        memory_(walker.graph().library->frame_counts),
        musts_(std::move(musts)),
        transitions_(transitions) {}

  // Searches ahead and commits the first cut of the cheapest path.
  Status step(int remaining) {
    remaining_ = remaining;
    levels_.assign(1, {});
    expand_root();
    if (levels_[0].empty()) return no_way_out();
    const int horizon = std::min(o_.compose.horizon, remaining);
    for (int h = 1; h < horizon; ++h) {
      std::vector<PathStep> next;
      for (int i = 0; i < static_cast<int>(levels_.back().size()); ++i) {
        add_children(levels_.back()[i], i, next);
      }
      if (next.empty()) break;
      levels_.push_back(select(std::move(next)));
    }
    const std::vector<PathStep>& last = levels_.back();
    int best = 0;
    for (int i = 1; i < static_cast<int>(last.size()); ++i) {
      if (last[i].cost < last[best].cost) best = i;
    }
    for (int h = static_cast<int>(levels_.size()) - 1; h > 0; --h) best = levels_[h][best].parent;
    commit(levels_[0][best]);
    return Ok{};
  }

  // Ends the last segment after max(min_segment, min_interval) frames, or its kept run: the
  // length the last cut's landing was costed with (longer when it plays a must through). Fails
  // when a must was not played.
  Status finish() {
    CompositionSegment& seg = w_.last_segment();
    const int32_t v = g_.node(seg.clip, seg.first);
    seg.last = g_.node_frame(
        std::max(std::min(costs_.run_end(v), v + final_length() - 1), through(done_, v)));
    note_must(seg, w_.dance_start());
    if (done_ == static_cast<int>(musts_.size())) return Ok{};
    const MustTarget& m = musts_[static_cast<size_t>(done_)];
    return Error{"policy compose: " + m.must.name +
                 " was not reached before the dance ended (a longer dance, or fewer musts, gives "
                 "it room)"};
  }

  // Remembers what the dance being extended played and took before its last segment, so that
  // an extension does not replay it either.
  void remember_dance() {
    const Composition& d = w_.dance();
    time_ = static_cast<double>(w_.dance_start()) / 30.0;
    done_ = musts_played(musts_, std::span(d.segments).first(d.segments.size() - 1));
    int64_t start = 0;
    for (size_t k = 0; k + 1 < d.segments.size(); ++k) {
      memory_.play(d.segments[k], start);
      start += d.segments[k].length();
      const CompositionTransition& t = d.transitions[k];
      memory_.take({t.src_clip, t.src_frame, t.dst_clip, t.dst_frame}, start);
    }
  }

  // Fills in the reach of the first target when the start window is already close to it.
  void note_start() {
    if (!costs_.weighs_style()) return;
    note_reach(g_.node(w_.dance().segments.back().clip, w_.dance().segments.back().first), 0);
  }

 private:
  void expand_root() {
    const CompositionSegment& seg = w_.dance().segments.back();
    PathStep root;
    root.next = g_.node(seg.clip, seg.first);
    root.start = w_.dance_start();
    root.end = time_;
    std::vector<PathStep> children;
    add_children(root, -1, children);
    levels_[0] = select(std::move(children));
  }

  // The path's steps from the first searched cut to step `index` of level `level`, oldest first.
  std::vector<const PathStep*> path_to(int level, int index) const {
    std::vector<const PathStep*> path;
    for (int h = level; h >= 0 && index >= 0; --h) {
      path.push_back(&levels_[h][index]);
      index = levels_[h][index].parent;
    }
    std::reverse(path.begin(), path.end());
    return path;
  }

  // Every allowed transition out of the segment that starts at `from.next`, with its cost; `from`
  // is step `index` of the last level, or the committed dance's end when `index` is −1.
  void add_children(const PathStep& from, int index, std::vector<PathStep>& out) {
    const int level = static_cast<int>(levels_.size()) - 1;
    const bool last_cut = (index < 0 ? 1 : level + 2) == remaining_;  // the dance's last cut
    const std::vector<const PathStep*> path =
        index < 0 ? std::vector<const PathStep*>{} : path_to(level, index);
    const int32_t first = from.next, clip = g_.node_clip(first), end = costs_.run_end(first);
    const int64_t start = index < 0 ? from.start : from.start + from.length();
    const int cut = index < 0 ? cut_ : cut_ + level + 1;  // of this run, for the children
    const int musts = index < 0 ? done_ : from.musts;
    // A segment from an entry of the must being pursued plays it through before it may leave.
    const int32_t must_end = pursuing(musts, cut, first) ? through(musts, first) : -1;
    const int32_t lo = std::max(w_.rule().earliest_exit(first), must_end);
    const int32_t hi = std::max(std::min(end, first + o_.compose.max_segment - 1), must_end);
    std::vector<PathStep> mine;
    ReplayScan segment;
    for (int32_t v = first; v <= hi; ++v) {
      scan(segment, path, clip, g_.node_frame(v), start + (v - first));
      if (v < lo) continue;
      PathStep s;
      s.parent = index;
      s.first = first;
      s.cut = v;
      s.start = start;
      s.time = from.end;
      s.terms.length = length_term(s.length(), o_.min_interval, o_.max_interval);
      s.musts = musts + (plays(musts, clip, g_.node_frame(first), g_.node_frame(v)) ? 1 : 0);
      if (o_.music != nullptr) land(s, clip);
      g_.for_each_transition(v, [&](int32_t k) {
        // Only into allowed clips, on a frame a segment may start at (segment_rule.h).
        if (!w_.admissible(k)) return;
        s.entry = k;
        s.next = g_.library->next_node[k];
        cost_child(s, segment, path, last_cut, cut, index < 0 ? 0.0 : from.cost);
        mine.push_back(s);
      });
    }
    // Only the cheapest few children of each state can survive the level's selection.
    keep_cheapest(mine, static_cast<size_t>(o_.beam_width));
    out.insert(out.end(), mine.begin(), mine.end());
  }

  // Adds one frame played at dance frame `now` to a replay scan.
  void scan(ReplayScan& r, const std::vector<const PathStep*>& path, int32_t clip, int32_t frame,
            int64_t now) const {
    const int64_t age = now - last_played(path, clip, frame);
    r.weighted += replay_weight(age, o_.compose.memory_seconds * 30.0);
    r.run = age <= o_.compose.long_replay_window_seconds * 30.0 ? r.run + 1 : 0;
    r.longest = std::max(r.longest, r.run);
  }

  // Fills in the terms and cost of step `s` (its segment scanned in `segment`), `before` being
  // the cost of the path before it.
  void cost_child(PathStep& s, const ReplayScan& segment, const std::vector<const PathStep*>& path,
                  bool last_cut, int cut, double before) {
    const int64_t arrival = s.start + s.length();
    // The first frames it lands on are played whatever the next cut: min_segment of them, or
    // the whole last segment after the dance's last cut.
    const int32_t land =
        std::min(last_cut ? final_length() : o_.min_segment, costs_.run_end(s.next) - s.next + 1);
    ReplayScan landing;
    const int32_t dst = g_.node_clip(s.next);
    for (int32_t u = s.next; u < s.next + land; ++u) {
      scan(landing, path, dst, g_.node_frame(u), arrival + (u - s.next));
    }
    s.terms.replay = (segment.weighted + landing.weighted) / (s.length() + land);
    const double long_run = o_.compose.long_replay_seconds * 30.0;
    s.terms.long_replay = segment.longest > long_run || landing.longest > long_run;
    if (costs_.weighs_style()) {
      s.terms.style = costs_.targets()[costs_.target_at(arrival)].rank[s.next];
    }
    s.terms.reuse =
        reuse(path, key(s.entry, s.cut), arrival, o_.compose.reuse_memory_seconds * 30.0);
    costs_.cut_terms(s.entry, s.cut, s.terms);
    s.terms.must = must_term(s.musts, cut + 1, s.next);
    if (o_.music == nullptr) s.end = s.time + s.length() / 30.0;
    s.terms.total =
        weighted(o_.compose.weights, s.terms, o_.music != nullptr ? o_.music->rhythm : 0.0);
    s.cost = before + s.terms.total;
  }

  // Where the segment of step `s` (of `clip`) ends on the music, and how its own kinematic beats
  // fall on the music's beats when played there.
  void land(PathStep& s, int32_t clip) const {
    const MusicCutLanding on = land_on_music(*o_.music, s.time, s.length());
    s.end = on.time;
    s.terms.beat = on.index < 0 ? 1.0 : 0.0;
    if (o_.music->rhythm <= 0.0 || rhythm_beats_.empty()) return;
    const std::vector<int32_t>& beats = rhythm_beats_[static_cast<size_t>(clip)];
    const int32_t f0 = g_.node_frame(s.first), f1 = g_.node_frame(s.cut);
    const auto from = std::lower_bound(beats.begin(), beats.end(), f0);
    const auto to = std::upper_bound(from, beats.end(), f1);
    s.terms.rhythm = 1.0 - segment_rhythm(*o_.music, std::span<const int32_t>(from, to), f0,
                                          s.length(), s.time, s.end);
  }

  CutKey key(int32_t entry, int32_t node) const {
    const int32_t row = g_.library->row[entry];
    const CandidateTable& t = w_.table();
    return {g_.node_clip(node), g_.node_frame(node), t.dst_clip[row], t.dst_frame[row]};
  }

  int64_t last_played(const std::vector<const PathStep*>& path, int32_t clip, int32_t frame) const {
    int64_t last = memory_.last_played(clip, frame);
    for (const PathStep* p : path) {
      const int32_t f0 = g_.node_frame(p->first);
      if (g_.node_clip(p->first) == clip && frame >= f0 && frame <= g_.node_frame(p->cut)) {
        last = std::max(last, p->start + (frame - f0));
      }
    }
    return last;
  }

  double reuse(const std::vector<const PathStep*>& path, const CutKey& cut, int64_t time,
               double tau) const {
    double sum = memory_.reuse(cut, time, o_.compose.reuse_frames, tau);
    for (const PathStep* p : path) {
      if (cut.near(key(p->entry, p->cut), o_.compose.reuse_frames)) {
        sum += std::exp(-static_cast<double>(time - (p->start + p->length())) / tau);
      }
    }
    return sum;
  }

  // The cheapest `n` steps, in cost order (ties: generation order).
  static void keep_cheapest(std::vector<PathStep>& steps, size_t n) {
    std::vector<size_t> order(steps.size());
    std::iota(order.begin(), order.end(), 0);
    const auto cheaper = [&](size_t a, size_t b) {
      return steps[a].cost < steps[b].cost || (steps[a].cost == steps[b].cost && a < b);
    };
    if (order.size() > n) {
      std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n), order.end(),
                       cheaper);
      order.resize(n);
    }
    std::sort(order.begin(), order.end(), cheaper);
    std::vector<PathStep> kept;
    for (size_t i : order) kept.push_back(steps[i]);
    steps = std::move(kept);
  }

  // The level's beam: the cheapest paths, one per node the next segment starts at.
  std::vector<PathStep> select(std::vector<PathStep> steps) const {
    keep_cheapest(steps, steps.size());
    std::vector<PathStep> out;
    std::unordered_set<int32_t> seen;
    for (const PathStep& s : steps) {
      if (out.size() == static_cast<size_t>(o_.beam_width)) break;
      if (seen.insert(s.next).second) out.push_back(s);
    }
    return out;
  }

  void note_reach(int32_t node, int64_t time) {
    std::vector<ScheduledTarget>& targets = costs_.targets();
    ScheduledTarget& t = targets[static_cast<size_t>(costs_.target_at(time))];
    if (t.reach.reached < 0 && t.rank[node] <= o_.compose.reach_share) t.reach.reached = time;
  }

  void commit(const PathStep& s) {
    const int32_t clip = g_.node_clip(s.first);
    const CompositionSegment played{clip, g_.node_frame(s.first), g_.node_frame(s.cut)};
    note_must(played, s.start);
    ++cut_;
    memory_.play(played, s.start);
    memory_.take(key(s.entry, s.cut), s.start + s.length());
    w_.commit_choice({s.entry, s.cut, g_.score(s.entry)});
    w_.stats.cut_terms.push_back(s.terms);
    if (s.terms.long_replay) ++w_.stats.long_replays;
    time_ = s.end;
    if (o_.music != nullptr) {
      w_.stats.cut_music_times.push_back(s.end);
      if (s.terms.beat > 0.0) ++w_.stats.cuts_off_music;
    }
    if (costs_.weighs_style()) note_reach(s.next, s.start + s.length());
  }

  Error no_way_out() const {
    const CompositionSegment& seg = w_.dance().segments.back();
    const int32_t v = g_.node(seg.clip, seg.first);
    return Error{"policy compose: no transition leaves clip " + std::to_string(seg.clip) +
                 " between frames " + std::to_string(seg.first + o_.min_segment - 1) + " and " +
                 std::to_string(g_.node_frame(costs_.run_end(v))) +
                 " into an allowed clip with at least " + std::to_string(o_.min_segment) +
                 " frames to play"};
  }

  // Whether must `k` (if any is left) is pursued at cut `cut` of the run from a segment starting
  // at `node`: from its due cut, or earlier when the cuts left would not reach it otherwise.
  bool pursuing(int k, int cut, int32_t node) const {
    if (k >= static_cast<int>(musts_.size())) return false;
    const MustTarget& m = musts_[static_cast<size_t>(k)];
    const int64_t later = 2 * (static_cast<int64_t>(musts_.size()) - k - 1);  // for the others
    return cut >= m.due || transitions_ - cut <= int64_t{m.hops[node]} + later + 1;
  }

  // The node a segment starting at entry `node` of must `k` plays through, or −1.
  int32_t through(int k, int32_t node) const {
    if (k >= static_cast<int>(musts_.size())) return -1;
    const MustTarget& m = musts_[static_cast<size_t>(k)];
    return m.entry(node) ? std::max(m.through, node) : -1;
  }

  // Whether must `k` (if any is left) is played by a segment of `clip`, frames first … last.
  bool plays(int k, int32_t clip, int32_t first, int32_t last) const {
    return k < static_cast<int>(musts_.size()) &&
           plays_must(musts_[static_cast<size_t>(k)], clip, first, last);
  }

  // The cuts from a segment starting at `node` to must `k` while it is pursued, 0 otherwise.
  double must_term(int k, int cut, int32_t node) const {
    if (!pursuing(k, cut, node)) return 0.0;
    const int32_t hops = musts_[static_cast<size_t>(k)].hops[node];
    return hops == kUnreachable ? 1e3 : hops;
  }

  // Records a committed segment that plays the next must.
  void note_must(const CompositionSegment& seg, int64_t start) {
    if (!plays(done_, seg.clip, seg.first, seg.last)) return;
    const MustTarget& m = musts_[static_cast<size_t>(done_)];
    w_.stats.must_starts.push_back(start + (m.must.passage() ? m.first_played - seg.first : 0));
    ++done_;
  }

  // Length of the segment after the dance's last cut (see finish()).
  int32_t final_length() const { return std::max(o_.min_segment, o_.min_interval); }

  Walker& w_;
  const MotionGraph& g_;
  const PolicyOptions& o_;
  ComposeCosts& costs_;
  ComposeMemory memory_;
  std::vector<std::vector<PathStep>> levels_;
  int remaining_ = 0;
  std::vector<MustTarget> musts_;
  int transitions_ = 0;  // cuts of this run
  int cut_ = 0;          // cuts committed in this run
  int done_ = 0;         // musts played, in order
  double time_ = 0.0;    // warped dance time of the last segment's start, seconds

 public:
  // On music: the kinematic beats (frames) of every library clip, for the rhythm term.
  std::vector<std::vector<int32_t>> rhythm_beats_;
};

}  // namespace

Status run_compose(Walker& walker, int transitions) {
  Result<ComposeCosts> costs = ComposeCosts::make(walker.graph(), walker.table(), walker.options(),
                                                  walker.dance().segments.back().clip);
  if (!costs) return costs.error();
  Result<std::vector<MustTarget>> musts =
      make_must_targets(walker.graph(), walker.rule(), walker.options().plan,
                        walker.options().compose.max_segment, transitions);
  if (!musts) return musts.error();
  Composer composer(walker, *costs, std::move(*musts), transitions);
  const PolicyOptions& o = walker.options();
  if (o.music != nullptr && o.music->rhythm > 0.0 && o.guide != nullptr) {
    for (const CanonicalMotion& m : o.guide->library_motions) {
      Result<KinematicBeats> beats = kinematic_beats(m);
      composer.rhythm_beats_.push_back(beats ? beats->frames : std::vector<int32_t>{});
    }
  }
  composer.remember_dance();
  composer.note_start();
  for (int n = 0; n < transitions; ++n) {
    if (Status s = composer.step(transitions - n); !s) return s;
  }
  if (Status s = composer.finish(); !s) return s;
  const int64_t end = walker.dance_start() + walker.options().max_interval;
  for (const ScheduledTarget& t : costs->targets()) {
    if (t.reach.begin < end) walker.stats.targets.push_back(t.reach);
  }
  return Ok{};
}

}  // namespace ks::policy_detail
