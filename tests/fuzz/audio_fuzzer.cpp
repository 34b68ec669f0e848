// Fuzzes the audio reader (libsndfile through read_audio_file, which opens files by name): each
// input is written to a file of this process's own and read as a track. Any bytes give a track
// or an Error, never a crash, a hang or an exception.

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/audio/audio_track.h"
#include "tests/fuzz/fuzz_target.h"

namespace audio_fuzz {

// The file each input is written to: in the temporary folder (tmpfs where there is one).
std::string input_path() {
  const char* tmp = std::getenv("TMPDIR");
  const std::string folder = tmp && *tmp ? tmp : "/tmp";
  return folder + "/ks_audio_fuzzer_" + std::to_string(getpid()) + ".wav";
}

}  // namespace audio_fuzz

void ks::fuzz::audio(const std::uint8_t* data, std::size_t size) {
  static const std::string path = audio_fuzz::input_path();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (std::fwrite(data, 1, size, f) != size || std::fclose(f) != 0) std::abort();
  (void)ks::read_audio_file(path);
  std::remove(path.c_str());
}

KS_FUZZ_ENTRY(audio)
