#pragma once
// Reading and writing audio files with libsndfile: WAV, FLAC, OGG/Vorbis and MP3 (and whatever
// else libsndfile reads). A track is kept as the mono mix of its channels, which is all that
// tempo and beat tracking read.

#include <span>
#include <string>
#include <vector>

#include "core/base/result.h"

namespace ks {

/// A decoded audio file, its channels mixed down to one.
struct AudioTrack {
  /// The file it was read from ("" for a track made in memory).
  std::string path;
  /// Samples per second.
  int sample_rate = 0;
  /// Channels of the file (the samples below are their mean).
  int channels = 0;
  /// The mono samples, nominally in [−1, 1].
  std::vector<float> samples;

  /// Length in seconds (0 without samples or rate).
  double seconds() const {
    return sample_rate > 0 ? static_cast<double>(samples.size()) / sample_rate : 0.0;
  }
};

/// Decodes a whole file. A file that cannot be opened, is not audio, holds no samples, stops
/// with a decoding error or ends well before the length its header declares fails with one
/// line naming it ("song.ogg: not a readable audio file (Format not recognised)"). (A damaged
/// MP3 also makes mpg123 print notes on stderr while it resynchronises: libsndfile does not
/// quiet it.)
Result<AudioTrack> read_audio_file(const std::string& path);

/// Writes mono samples at `sample_rate`; the format follows the extension: .wav (16-bit PCM),
/// .flac (16-bit), .ogg (Vorbis) or .mp3 (MPEG layer III); the 16-bit formats clip samples to
/// [−1, 1]. Fails naming the file for any other extension, a rate outside [8000, 48000] (what
/// every one of the four encoders takes) or a write error.
Status write_audio_file(const std::string& path, std::span<const float> samples, int sample_rate);

}  // namespace ks
