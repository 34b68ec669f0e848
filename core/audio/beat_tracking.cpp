#include "core/audio/beat_tracking.h"

#include <aubio/aubio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <mutex>
#include <string>

namespace ks {
namespace {

// A hop of about this long, rounded down to a power of two of samples.
constexpr double kHopSeconds = 0.0035;
// The analysis window is this many hops.
constexpr unsigned kWindowHops = 4;
// Lags of the periodicity check: 240 to 40 BPM.
constexpr double kMinLagSeconds = 0.25;
constexpr double kMaxLagSeconds = 1.5;
// aubio drops a beat that falls in a digitally silent block, which click tracks and breaks in
// music have: the tracker reads the samples plus this constant, so that no block is silent
// (silence is judged for the whole track instead).
constexpr float kDcOffset = 1e-6f;
// Fewer beats than this are no tempo.
constexpr size_t kMinBeats = 4;
// Intervals that set the period of the filled-in first beats.
constexpr size_t kLeadingIntervals = 8;

// aubio plans FFTs with FFTW, whose planner is not thread-safe: objects are made and freed
// under one lock.
std::mutex& aubio_lock() {
  static std::mutex m;
  return m;
}

template <class T, void (*Free)(T*)>
struct AubioFree {
  void operator()(T* p) const {
    std::lock_guard<std::mutex> lock(aubio_lock());
    Free(p);
  }
};
using Tempo = std::unique_ptr<aubio_tempo_t, AubioFree<aubio_tempo_t, del_aubio_tempo>>;
using Pvoc = std::unique_ptr<aubio_pvoc_t, AubioFree<aubio_pvoc_t, del_aubio_pvoc>>;
using SpecDesc = std::unique_ptr<aubio_specdesc_t, AubioFree<aubio_specdesc_t, del_aubio_specdesc>>;
using Fvec = std::unique_ptr<fvec_t, AubioFree<fvec_t, del_fvec>>;
using Cvec = std::unique_ptr<cvec_t, AubioFree<cvec_t, del_cvec>>;

unsigned hop_for(int sample_rate) {
  unsigned hop = 16;
  while (2.0 * hop <= kHopSeconds * sample_rate) hop *= 2;
  return hop;
}

std::string name_of(const AudioTrack& track) {
  return track.path.empty() ? std::string("the track") : track.path;
}

std::string fixed(double value, int decimals) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

Error no_beats(const AudioTrack& track, const std::string& why) {
  return Error{name_of(track) + ": " + why + "; a fixed BPM grid still works"};
}

double peak_level_db(std::span<const float> samples) {
  float peak = 0.0f;
  for (const float s : samples) peak = std::max(peak, std::abs(s));
  return peak > 0.0f ? 20.0 * std::log10(static_cast<double>(peak))
                     : -std::numeric_limits<double>::infinity();
}

// The tracker's beats and the spectral-flux onset strength, one value a hop.
struct TrackerOutput {
  std::vector<double> beats;
  std::vector<double> onsets;
  double frame_rate = 0.0;
};

Result<TrackerOutput> run_tracker(const AudioTrack& track) {
  const unsigned hop = hop_for(track.sample_rate), window = kWindowHops * hop;
  const auto rate = static_cast<unsigned>(track.sample_rate);
  Tempo tempo;
  Pvoc pvoc;
  SpecDesc flux;
  Fvec in, beat, onset;
  Cvec spectrum;
  {
    std::lock_guard<std::mutex> lock(aubio_lock());
    tempo.reset(new_aubio_tempo("default", window, hop, rate));
    pvoc.reset(new_aubio_pvoc(window, hop));
    flux.reset(new_aubio_specdesc("specflux", window));
    in.reset(new_fvec(hop));
    beat.reset(new_fvec(1));
    onset.reset(new_fvec(1));
    spectrum.reset(new_cvec(window));
  }
  if (!tempo || !pvoc || !flux || !in || !beat || !onset || !spectrum) {
    return Error{name_of(track) + ": the beat tracker cannot run at " +
                 std::to_string(track.sample_rate) + " Hz"};
  }
  TrackerOutput out;
  out.frame_rate = static_cast<double>(rate) / hop;
  const std::span<const float> s = track.samples;
  uint_t last = 0;
  for (size_t first = 0; first < s.size(); first += hop) {
    for (unsigned i = 0; i < hop; ++i) {
      in->data[i] = (first + i < s.size() ? s[first + i] : 0.0f) + kDcOffset;
    }
    aubio_tempo_do(tempo.get(), in.get(), beat.get());
    // A beat moves the tracker's last beat (its flag alone misses a beat on a hop boundary).
    if (const uint_t now = aubio_tempo_get_last(tempo.get()); now != last) {
      out.beats.push_back(static_cast<double>(now) / rate);
      last = now;
    }
    aubio_pvoc_do(pvoc.get(), in.get(), spectrum.get());
    aubio_specdesc_do(flux.get(), spectrum.get(), onset.get());
    out.onsets.push_back(onset->data[0]);
  }
  return out;
}

// Beats before the first one found, at the period of the first intervals, down to time 0.
int fill_in_start(std::vector<double>& beats) {
  std::vector<double> intervals;
  for (size_t i = 1; i < beats.size() && intervals.size() < kLeadingIntervals; ++i) {
    intervals.push_back(beats[i] - beats[i - 1]);
  }
  const double period = steady_period(intervals);
  if (!(period > 0.0)) return 0;
  std::vector<double> before;
  for (double t = beats.front() - period; t >= 0.0; t -= period) before.push_back(t);
  beats.insert(beats.begin(), before.rbegin(), before.rend());
  return static_cast<int>(before.size());
}

}  // namespace

double steady_period(std::span<const double> intervals) {
  if (intervals.empty()) return 0.0;
  std::vector<double> sorted(intervals.begin(), intervals.end());
  std::sort(sorted.begin(), sorted.end());
  const size_t n = sorted.size();
  const double median = n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  double sum = 0.0;
  int count = 0;
  for (const double d : sorted) {
    if (std::abs(d - median) <= 0.1 * std::abs(median)) {
      sum += d;
      ++count;
    }
  }
  return count > 0 ? sum / count : median;
}

double periodicity(std::span<const double> onsets, double frame_rate, double min_lag,
                   double max_lag) {
  const auto n = static_cast<int64_t>(onsets.size());
  if (n < 2 || !(frame_rate > 0.0)) return 0.0;
  double mean = 0.0;
  for (const double v : onsets) mean += v;
  mean /= static_cast<double>(n);
  std::vector<double> x(onsets.begin(), onsets.end());
  double energy = 0.0;
  for (double& v : x) {
    v -= mean;
    energy += v * v;
  }
  if (!(energy > 0.0)) return 0.0;
  const int64_t lo = std::max<int64_t>(1, std::llround(min_lag * frame_rate));
  const int64_t hi = std::min<int64_t>(n - 1, std::llround(max_lag * frame_rate));
  double best = 0.0;
  for (int64_t lag = lo; lag <= hi; ++lag) {
    double sum = 0.0;
    for (int64_t i = lag; i < n; ++i) sum += x[i] * x[i - lag];
    best = std::max(best, sum / energy);
  }
  return best;
}

Result<BeatTrack> track_beats(const AudioTrack& track, const BeatTrackingOptions& options) {
  if (track.samples.empty() || track.sample_rate <= 0) {
    return Error{name_of(track) + ": no audio samples"};
  }
  BeatTrack out;
  out.seconds = track.seconds();
  out.peak_db = peak_level_db(track.samples);
  if (!(out.peak_db >= options.min_peak_db)) {
    const std::string level = std::isfinite(out.peak_db)
                                  ? "peak " + fixed(out.peak_db, 1) + " dBFS, below " +
                                        fixed(options.min_peak_db, 1) + " dBFS"
                                  : "every sample is zero";
    return no_beats(track, "too quiet to find beats (" + level + ")");
  }
  Result<TrackerOutput> run = run_tracker(track);
  if (!run) return run.error();
  out.periodicity = periodicity(run->onsets, run->frame_rate, kMinLagSeconds, kMaxLagSeconds);
  if (!(out.periodicity >= options.min_periodicity)) {
    return no_beats(track, "too irregular to find beats (periodicity " + fixed(out.periodicity, 3) +
                               ", below " + fixed(options.min_periodicity, 3) + ")");
  }
  out.beats = std::move(run->beats);
  if (out.beats.size() < kMinBeats) {
    return no_beats(track, "too few beats found (" + std::to_string(out.beats.size()) + ")");
  }
  std::vector<double> intervals;
  for (size_t i = 1; i < out.beats.size(); ++i)
    intervals.push_back(out.beats[i] - out.beats[i - 1]);
  out.bpm = 60.0 / steady_period(intervals);
  if (options.extend_to_start) out.filled_in = fill_in_start(out.beats);
  return out;
}

}  // namespace ks
