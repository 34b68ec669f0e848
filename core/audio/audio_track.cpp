#include "core/audio/audio_track.h"

#include <sndfile.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "core/base/text.h"

namespace ks {
namespace {

// Frames decoded per call.
constexpr sf_count_t kBlockFrames = 16384;
// Longer tracks are refused: an hour of 48 kHz audio, 700 MB of samples (fewer seconds at
// higher rates).
constexpr size_t kMaxSamples = size_t{3600} * 48000;
// Higher sample rates are refused: beats need far less.
constexpr int kMaxSampleRate = 96000;
// Decoded frames reserved per byte of the file at most. A header's frame count is only a claim:
// a 46-byte file may declare twenty minutes. Real compressed audio decodes to fewer than ~4 mono
// frames per byte; beyond this the samples grow as they are decoded.
constexpr std::uintmax_t kMaxReservedFramesPerByte = 16;
// A decoded length under this share of the header's is a file cut short. (MP3 lengths from a
// header without a frame count are estimates: a few per cent of slack keeps them readable.)
constexpr double kMinDeclaredShare = 0.98;

struct SndFileCloser {
  void operator()(SNDFILE* f) const { sf_close(f); }
};
using SndFile = std::unique_ptr<SNDFILE, SndFileCloser>;

// A libsndfile message on one line, without its final full stop.
std::string one_line(const char* text) {
  std::string s = text ? text : "unknown error";
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '.')) s.pop_back();
  return s;
}

std::string seconds_text(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f s", seconds);
  return buffer;
}

// The libsndfile format written for a file name, 0 for an extension it is not written as.
int format_for(const std::string& path) {
  const std::string ext = lower_case(std::filesystem::path(path).extension().string());
  if (ext == ".wav") return SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  if (ext == ".flac") return SF_FORMAT_FLAC | SF_FORMAT_PCM_16;
  if (ext == ".ogg") return SF_FORMAT_OGG | SF_FORMAT_VORBIS;
  if (ext == ".mp3") return SF_FORMAT_MPEG | SF_FORMAT_MPEG_LAYER_III;
  return 0;
}

// Whether a file named .mp3 starts as MPEG audio does: an ID3 tag or a frame sync. libsndfile
// hands any .mp3 it does not recognise to mpg123, which prints notes on stderr while it searches
// a text file for frames; such a file is refused before that.
bool starts_like_mpeg(const std::string& path) {
  unsigned char head[3] = {0, 0, 0};
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  const size_t n = std::fread(head, 1, sizeof head, f);
  std::fclose(f);
  if (n == 3 && head[0] == 'I' && head[1] == 'D' && head[2] == '3') return true;
  return n >= 2 && head[0] == 0xFF && (head[1] & 0xE0) == 0xE0;
}

// Room for `more` samples in `samples`, growing by doubling up to kMaxSamples (so that no
// allocation exceeds the longest track's); false when the track would be longer than that.
bool make_room(std::vector<float>& samples, size_t more) {
  const size_t needed = samples.size() + more;
  if (needed > kMaxSamples) return false;
  if (needed > samples.capacity()) {
    samples.reserve(std::min(std::max(needed, 2 * samples.capacity()), kMaxSamples));
  }
  return true;
}

// Decodes every frame of an open file of `file_bytes` bytes into the mono mix of `track`.
Status decode_frames(SNDFILE* file, const SF_INFO& info, std::uintmax_t file_bytes,
                     AudioTrack& track) {
  const int channels = info.channels;
  const bool length_known = info.frames > 0 && info.frames != SF_COUNT_MAX;
  if (length_known) {
    track.samples.reserve(static_cast<size_t>(
        std::min({static_cast<std::uintmax_t>(info.frames), kMaxSamples,
                  std::min(file_bytes, kMaxSamples) * kMaxReservedFramesPerByte})));
  }
  std::vector<float> block(static_cast<size_t>(kBlockFrames) * channels);
  for (sf_count_t n; (n = sf_readf_float(file, block.data(), kBlockFrames)) > 0;) {
    if (!make_room(track.samples, static_cast<size_t>(n))) {
      return Error{track.path + ": longer than the longest track read (an hour at 48 kHz, " +
                   seconds_text(static_cast<double>(kMaxSamples) / info.samplerate) +
                   " at this file's rate)"};
    }
    for (sf_count_t f = 0; f < n; ++f) {
      float sum = 0.0f;
      for (int c = 0; c < channels; ++c) sum += block[f * channels + c];
      track.samples.push_back(sum / static_cast<float>(channels));
    }
  }
  if (sf_error(file) != SF_ERR_NO_ERROR) {
    return Error{track.path + ": damaged audio after " + seconds_text(track.seconds()) + " (" +
                 one_line(sf_strerror(file)) + ")"};
  }
  if (track.samples.empty()) {
    return Error{track.path + ": no audio samples (the file is empty, cut short or damaged)"};
  }
  if (length_known && static_cast<double>(track.samples.size()) <
                          kMinDeclaredShare * static_cast<double>(info.frames)) {
    return Error{track.path + ": the audio ends at " + seconds_text(track.seconds()) + " of the " +
                 seconds_text(static_cast<double>(info.frames) / info.samplerate) +
                 " its header declares (the file is cut short)"};
  }
  return Ok{};
}

}  // namespace

Result<AudioTrack> read_audio_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return Error{path + ": no such file"};
  if (!std::filesystem::is_regular_file(path, ec)) return Error{path + ": not a file"};
  const bool named_mp3 = lower_case(std::filesystem::path(path).extension().string()) == ".mp3";
  if (named_mp3 && !starts_like_mpeg(path)) {
    return Error{path + ": not a readable audio file (no MPEG audio header)"};
  }
  SF_INFO info{};
  SndFile file(sf_open(path.c_str(), SFM_READ, &info));
  if (!file) {
    return Error{path + ": not a readable audio file (" + one_line(sf_strerror(nullptr)) + ")"};
  }
  if (info.channels <= 0 || info.samplerate <= 0) {
    return Error{path + ": no audio channels or no sample rate"};
  }
  if (info.samplerate > kMaxSampleRate) {
    return Error{path + ": sample rate " + std::to_string(info.samplerate) + " Hz is above " +
                 std::to_string(kMaxSampleRate) + " Hz, the highest read"};
  }
  AudioTrack track;
  track.path = path;
  track.sample_rate = info.samplerate;
  track.channels = info.channels;
  const std::uintmax_t file_bytes = std::filesystem::file_size(path, ec);
  if (Status s = decode_frames(file.get(), info, ec ? 0 : file_bytes, track); !s) {
    return s.error();
  }
  return track;
}

Status write_audio_file(const std::string& path, std::span<const float> samples, int sample_rate) {
  const int format = format_for(path);
  if (format == 0) return Error{path + ": audio is written as .wav, .flac, .ogg or .mp3 only"};
  if (sample_rate < 8000 || sample_rate > 48000) {
    return Error{path + ": sample rate " + std::to_string(sample_rate) +
                 " is outside [8000, 48000]"};
  }
  SF_INFO info{};
  info.samplerate = sample_rate;
  info.channels = 1;
  info.format = format;
  SndFile file(sf_open(path.c_str(), SFM_WRITE, &info));
  if (!file) return Error{path + ": cannot write audio (" + one_line(sf_strerror(nullptr)) + ")"};
  sf_command(file.get(), SFC_SET_CLIPPING, nullptr, SF_TRUE);
  const auto count = static_cast<sf_count_t>(samples.size());
  if (sf_writef_float(file.get(), samples.data(), count) != count) {
    return Error{path + ": cannot write audio (" + one_line(sf_strerror(file.get())) + ")"};
  }
  if (sf_close(file.release()) != 0) return Error{path + ": cannot finish the audio file"};
  return Ok{};
}

}  // namespace ks
