#include "app/cli/command_table.h"

namespace ks::cli {
namespace {

const Command kCommands[] = {
    {"info", "info INPUT... [--json] [--scale X] [--joint-map MAP.json]",
     "per file: joints, frames, fps, channels, metres per file unit, canonical joint map",
     info_command},
    {"analyze",
     "analyze INPUT... -o LIB.ksa [--threads N] [--min-posture X] [--candidates-per-frame K] "
     "[--no-style] [--mirror] "
     "[--scale X] [--up y|z] [--joint-map MAP.json] [--json]",
     "the whole analysis (posture candidates and LMA style similarities) into a cache file, with "
     "stage timings; --mirror adds a left/right mirrored copy of every clip",
     analyze_command},
    {"candidates", "candidates LIB.ksa -o OUT.csv", "the candidate transition table",
     candidates_command},
    {"distance", "distance A.bvh B.bvh -o OUT.csv",
     "Kovar window distance and alignment of every window pair of two clips", distance_command},
    {"features", "features FILE.bvh -o OUT.csv",
     "raw LMA measurements phi1..phi114 of every valid 35-frame window", features_command},
    {"convert",
     "convert IN.bvh -o OUT.glb|OUT.bvh [--no-mesh] [--frames FIRST:LAST] [--fps X] "
     "[--units-per-metre U] [--scale X]",
     "one clip as glTF 2.0 binary or BVH", convert_command},
    {"eval",
     "eval LIB.ksa --labels regex:PATTERN|LABELS.csv [--distances CSV] [--runs R] "
     "[--transitions N] [--seed S] [--policy compose|highest|random|global|example] [--tmg X] "
     "[--posture-norm paper|robust] [--tlma X] [--weights b,e,s,p] [--blend K] [--beam N] "
     "[--min-segment SECONDS] "
     "[--protocol product|paper] [--threads N] "
     "[--novelty W] [--style-weight W] [--cut-weight W] [--match-weight W] [--velocity-weight W] "
     "[--length-weight W] [--style-aware] [--style-target mean|residual] [--horizon N] "
     "[--novelty-memory SECONDS] "
     "[--example FILE.bvh [--example-labels SPEC|label@frame,...]] [--plan PLAN.json] "
     "[--music TRACK [--music-section A:B] [--cut-on beats|bars] [--warp W] [--rhythm-weight W] "
     "[--bpm X] [--meter N] [--offset S]] [--json]",
     "the paper's evaluation, MG vs LMA MG vs LMA MG*; --plan runs a plan file (the command line "
     "wins) and scores its plan_adherence; --music scores dances composed on a track (BAS)",
     eval_command},
    {"graph",
     "graph LIB.ksa [--tmg X] [--posture-norm paper|robust] [--tlma X] [--weights b,e,s,p] "
     "[--json]",
     "MG, LMA MG and LMA MG* edges (transitions kept after pruning to the largest strongly "
     "connected component), SCC frames, open and rebuild times",
     graph_command},
    {"synth",
     "synth LIB.ksa [--method mg|lmamg|lmamg27] [--policy compose|highest|random|example|global] "
     "[--example FILE.bvh] [--lookahead N] [--beam N] [--min-segment SECONDS] "
     "[--transitions N | --seconds S] [--seed S] "
     "[--novelty W] [--style-weight W] [--cut-weight W] [--match-weight W] [--velocity-weight W] "
     "[--length-weight W] [--style-aware] [--style-target mean|residual] [--horizon N] "
     "[--novelty-memory SECONDS] "
     "[--tmg X] [--posture-norm paper|robust] [--tlma X] [--weights b,e,s,p] [--blend K] "
     "[-o OUT.json|OUT.bvh|OUT.glb] "
     "[--no-mesh] [--units source|metres | --units-per-metre U] [--project PROJECT.json] [--name "
     "NAME] [--plan PLAN.json] "
     "[--music TRACK [--music-section A:B] [--cut-on beats|bars] [--warp W] [--rhythm-weight W] "
     "[--bpm X] [--meter N] [--offset S]]",
     "compose a dance (at least one of -o and --project); a plan's seed, length, policy and blend "
     "apply where the command line gives none (the command line wins); with --music the dance "
     "lasts the track (or its section), cuts on its beats or bars, warped within ±W (0.15)",
     synth_command},
    {"export",
     "export PROJECT.json [--composition NAME] -o OUT.glb|OUT.bvh [--library LIB.ksa] "
     "[--no-mesh] [--fps X] [--units source|metres | --units-per-metre U]",
     "bake a project's composition (the analysis is --library, else the project's; --composition "
     "may be left out when the project has one)",
     export_command},
    {"beats", "beats TRACK [--json] [--bpm X] [--meter N] [--offset S]",
     "tempo, beats and bars of a WAV, FLAC, OGG or MP3 track: the tracked beats, or a fixed "
     "grid at --bpm; bars of --meter beats (4) from the beat nearest --offset seconds",
     beats_command},
    {"clicks", "clicks -o OUT.wav|OUT.flac|OUT.ogg|OUT.mp3 --bpm X [--seconds S] [--offset S]",
     "a click track at a steady tempo (60 s by default, the first click at --offset seconds)",
     clicks_command},
};

}  // namespace

std::span<const Command> commands() {
  return kCommands;
}

const char* command_usage(const std::string& name) {
  for (const Command& c : kCommands) {
    if (name == c.name) return c.usage;
  }
  return "";
}

void print_usage(std::FILE* out) {
  std::fprintf(out, "usage: kinesphere-cli <command> [options]\n\ncommands:\n");
  for (const Command& c : kCommands) std::fprintf(out, "  %s   %s\n", c.usage, c.summary);
}

}  // namespace ks::cli
