// write_seeds SEEDS_DIR: the seed files that no kinesphere-cli command writes, made with the
// product's own writers: plans (encode_plan, as the desktop program's Plan panel saves them) and
// short tones in every audio format the product reads (write_audio_file). scripts/
// make_fuzz_seeds.sh runs it beside the CLI commands that make the other seeds.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/audio/audio_track.h"
#include "core/base/atomic_file.h"
#include "core/io/plan_file.h"

namespace {

// Fails the program with the error's message.
void check(const ks::Status& status) {
  if (status) return;
  std::fprintf(stderr, "write_seeds: %s\n", status.error().message.c_str());
  std::exit(1);
}

// A plan using every key of the format.
ks::PlanSpec full_plan() {
  ks::PlanSpec plan;
  plan.seconds = 40.0;
  plan.seed = 3;
  plan.policy = ks::PolicyKind::highest;
  plan.start = ks::PlanStartSpec{"01_01", 12};
  plan.schedule = {{ks::PlanTargetKind::clip, "Boxing_Toes", 20.0},
                   {ks::PlanTargetKind::example, "takes/01_03.bvh", 10.0},
                   {ks::PlanTargetKind::own, "", 10.0}};
  plan.include = {"0*", "Box*"};
  plan.exclude = {"*_03"};
  plan.must = {{"01_01", std::nullopt}, {"Boxing_Toes", ks::PlanFrames{30, 90}}};
  plan.blend = 12;
  plan.cut_blends = {{1, 20}, {4, 5}};
  return plan;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: write_seeds SEEDS_DIR\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir / "plan");
  std::filesystem::create_directories(dir / "audio");
  ks::PlanSpec plan = full_plan();
  ks::Result<std::string> text = ks::encode_plan(plan);
  if (!text) check(text.error());
  check(ks::write_file_atomically((dir / "plan/full.json").string(), *text));
  ks::PlanSpec short_plan;
  short_plan.transitions = 8;
  short_plan.policy = ks::PolicyKind::random;
  short_plan.schedule = {{ks::PlanTargetKind::own, "", 5.0}};
  text = ks::encode_plan(short_plan);
  if (!text) check(text.error());
  check(ks::write_file_atomically((dir / "plan/transitions.json").string(), *text));

  // 0.1 s of a 440 Hz tone with a click on each 0.025 s, at the lowest rate every encoder takes.
  const int rate = 8000;
  std::vector<float> tone(rate / 10);
  for (size_t i = 0; i < tone.size(); ++i) {
    tone[i] = 0.4f * static_cast<float>(std::sin(2.0 * M_PI * 440.0 * i / rate)) +
              (i % 200 == 0 ? 0.5f : 0.0f);
  }
  for (const char* name : {"tone.wav", "tone.flac", "tone.ogg", "tone.mp3"}) {
    check(ks::write_audio_file((dir / "audio" / name).string(), tone, rate));
  }
  return 0;
}
