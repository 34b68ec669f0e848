// kinesphere-cli: every non-interactive capability of Kinesphere, for scripts and tests.

#include <cstdio>
#include <cstring>
#include <string>

#include "app/cli/commands.h"

namespace {

struct Command {
  const char* name;
  const char* usage;
  int (*run)(const ks::cli::Args&);
};

const Command kCommands[] = {
    {"info",
     "info INPUT... [--json] [--scale X] [--joint-map MAP.json]   skeleton, frames, units, joint "
     "map",
     ks::cli::info_command},
    {"analyze",
     "analyze INPUT... -o LIB.ksa [--threads N] [--min-posture X] [--no-style] [--scale X] "
     "[--up y|z] [--joint-map MAP.json] [--json]   whole analysis into a cache",
     ks::cli::analyze_command},
    {"candidates", "candidates LIB.ksa -o OUT.csv   the candidate transition table",
     ks::cli::candidates_command},
    {"distance",
     "distance A.bvh B.bvh -o OUT.csv   Kovar window distance and alignment of every window pair",
     ks::cli::distance_command},
    {"features",
     "features FILE.bvh -o OUT.csv   raw LMA measurements phi1..phi114 of every valid window",
     ks::cli::features_command},
    {"convert",
     "convert IN.bvh -o OUT.glb|OUT.bvh [--no-mesh] [--frames FIRST:LAST] [--fps X] "
     "[--units-per-metre U] [--scale X]   one clip as glTF 2.0 binary or BVH",
     ks::cli::convert_command},
    {"eval",
     "eval LIB.ksa --labels regex:PATTERN|LABELS.csv [--distances CSV] [--runs R] "
     "[--transitions N] [--seed S] [--policy highest|random|global|example] [--example FILE] "
     "[--tmg X] [--tlma X] [--weights b,e,s,p] [--json]   the paper's evaluation, MG vs LMA MG "
     "vs LMA MG*",
     ks::cli::eval_command},
    {"graph",
     "graph LIB.ksa [--tmg X] [--tlma X] [--weights b,e,s,p] [--json]   MG, LMA MG and LMA MG* "
     "edges (transitions kept after SCC pruning), SCC frames, open and rebuild times",
     ks::cli::graph_command},
    {"synth",
     "synth LIB.ksa [--method mg|lmamg|lmamg27] [--policy NAME] [--example FILE] "
     "[--transitions N | --seconds S] [--seed S] [--tmg X] [--tlma X] [--weights b,e,s,p] "
     "[--blend K] -o OUT.json|OUT.bvh|OUT.glb [--project PROJECT.json [--name NAME]]   compose a "
     "dance",
     ks::cli::synth_command},
    {"export",
     "export PROJECT.json [--composition NAME] -o OUT.glb|OUT.bvh [--library LIB.ksa] "
     "[--no-mesh] [--fps X]   bake a project's composition (analysis: --library, else the "
     "project's)",
     ks::cli::export_command},
};

void print_usage(std::FILE* out) {
  std::fprintf(out, "usage: kinesphere-cli <command> [options]\n\ncommands:\n");
  for (const Command& c : kCommands) std::fprintf(out, "  %s\n", c.usage);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(stderr);
    return 2;
  }
  std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(stdout);
    return 0;
  }
  for (const Command& c : kCommands) {
    if (name == c.name) return c.run(ks::cli::Args(argv + 2, argv + argc));
  }
  std::fprintf(stderr, "kinesphere-cli: unknown command '%s'\n", name.c_str());
  print_usage(stderr);
  return 2;
}
