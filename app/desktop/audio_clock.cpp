#include "app/desktop/audio_clock.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <span>

#include <alsa/asoundlib.h>
#include <jack/jack.h>
#include <portaudio.h>

namespace ks::desktop {

SilentClock::SilentClock(const std::string& why)
    : description_("no audio device (" + why + "): the music plays on a silent clock") {}

double SilentClock::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

namespace {

// PortAudio probes ALSA and JACK, whose libraries print every failed probe (a dozen lines on a
// machine without sound); the program says in one line what it found instead.
void quiet_alsa(const char*, int, const char*, int, const char*, ...) {}
void quiet_jack(const char*) {}

// PortAudio's default output, mono float samples rendered from the playback in its callback.
// The clock is the index of the sample at the speaker: the first sample of the last buffer,
// plus the device time since that buffer's DAC time (both on the stream's own clock).
class DeviceClock : public AudioClock {
 public:
  DeviceClock(const MusicPlayback& playback, int rate) : playback_(playback), rate_(rate) {}
  ~DeviceClock() override {
    if (stream_ != nullptr) {
      Pa_StopStream(stream_);
      Pa_CloseStream(stream_);
    }
    if (initialised_) Pa_Terminate();
  }
  DeviceClock(const DeviceClock&) = delete;
  DeviceClock& operator=(const DeviceClock&) = delete;

  // Opens and starts the stream; an error names what failed.
  std::string open() {
    snd_lib_error_set_handler(quiet_alsa);
    jack_set_error_function(quiet_jack);
    jack_set_info_function(quiet_jack);
    if (PaError e = Pa_Initialize(); e != paNoError) return Pa_GetErrorText(e);
    initialised_ = true;
    const PaDeviceIndex device = Pa_GetDefaultOutputDevice();
    if (device == paNoDevice) return "no output device";
    PaError e = Pa_OpenDefaultStream(&stream_, 0, 1, paFloat32, rate_, paFramesPerBufferUnspecified,
                                     &DeviceClock::callback, this);
    if (e == paNoError) e = Pa_StartStream(stream_);
    if (e != paNoError) return Pa_GetErrorText(e);
    const PaDeviceInfo* info = Pa_GetDeviceInfo(device);
    const PaHostApiInfo* host = info != nullptr ? Pa_GetHostApiInfo(info->hostApi) : nullptr;
    description_ = std::string("audio device: ") + (info != nullptr ? info->name : "default") +
                   " (" + (host != nullptr ? host->name : "PortAudio") + ")";
    return {};
  }

  double seconds() const override {
    std::lock_guard lock(mutex_);
    if (!started_) return 0.0;
    // The sample at the speaker now: the buffer's first one is heard at its DAC time (later
    // than now by the output latency). Never back, and not past the samples written, so a
    // stalled callback stops the clock rather than let it run ahead.
    const double now = Pa_GetStreamTime(stream_);
    const double heard = static_cast<double>(buffer_first_) + (now - buffer_dac_time_) * rate_;
    const double written = static_cast<double>(buffer_first_ + buffer_frames_);
    last_ = std::clamp(heard, last_, std::max(last_, written));
    return last_ / rate_;
  }
  bool on_device() const override { return true; }
  const std::string& description() const override { return description_; }

 private:
  static int callback(const void*, void* output, unsigned long frames,
                      const PaStreamCallbackTimeInfo* time, PaStreamCallbackFlags, void* self) {
    auto* clock = static_cast<DeviceClock*>(self);
    const int64_t first = clock->written_;
    clock->playback_.render(std::span(static_cast<float*>(output), frames), clock->rate_,
                            static_cast<double>(first) / clock->rate_);
    clock->written_ += static_cast<int64_t>(frames);
    std::lock_guard lock(clock->mutex_);
    clock->buffer_first_ = first;
    clock->buffer_frames_ = static_cast<int64_t>(frames);
    clock->buffer_dac_time_ = time->outputBufferDacTime;
    clock->started_ = true;
    return paContinue;
  }

  const MusicPlayback& playback_;
  int rate_;
  PaStream* stream_ = nullptr;
  bool initialised_ = false;
  std::string description_;
  int64_t written_ = 0;  // callback thread only
  mutable std::mutex mutex_;
  int64_t buffer_first_ = 0, buffer_frames_ = 0;
  double buffer_dac_time_ = 0.0;
  bool started_ = false;
  mutable double last_ = 0.0;  // samples, the clock last read
};

}  // namespace

std::unique_ptr<AudioClock> open_audio_clock(const MusicPlayback& playback) {
  const AudioTrack* track = playback.track();
  if (track == nullptr || track->sample_rate <= 0) {
    return std::make_unique<SilentClock>("no track");
  }
  auto device = std::make_unique<DeviceClock>(playback, track->sample_rate);
  if (std::string problem = device->open(); !problem.empty()) {
    device.reset();
    return std::make_unique<SilentClock>(problem);
  }
  return device;
}

}  // namespace ks::desktop
