// kinesphere-cli candidates: the candidate transition table of a .ksa file as CSV.

#include <cmath>
#include <cstdio>
#include <string>

#include "app/cli/args.h"
#include "core/io/analysis_cache.h"
#include "core/io/atomic_file.h"

namespace ks::cli {

namespace {

void append_float(std::string& out, float v) {
  if (std::isnan(v)) return;  // not computed: an empty cell
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  out += buf;
}

}  // namespace

int candidates_command(const Args& args) {
  auto parsed = parse_args("candidates", args, {}, {"-o"});
  if (!parsed) return 2;
  const auto out_path = parsed->get("-o");
  if (parsed->positional.size() != 1 || !out_path) {
    std::fprintf(stderr, "kinesphere-cli candidates: usage: candidates LIB.ksa -o OUT.csv\n");
    return 2;
  }
  Result<CachedAnalysis> a = load_fresh_analysis(parsed->positional[0]);
  if (!a) {
    std::fprintf(stderr, "%s\n", a.error().message.c_str());
    return 1;
  }
  const CandidateTable& t = a->candidates;
  std::string csv = "src_clip,src_frame,dst_clip,dst_frame,posture,s_body,s_effort,s_shape,s_space\n";
  csv.reserve(csv.size() + t.size() * 120);
  for (size_t k = 0; k < t.size(); ++k) {
    csv += a->clips[t.src_clip[k]].path + ',' + std::to_string(t.src_frame[k]) + ',' +
           a->clips[t.dst_clip[k]].path + ',' + std::to_string(t.dst_frame[k]) + ',';
    append_float(csv, t.posture[k]);
    for (const auto* col : {&t.s_body, &t.s_effort, &t.s_shape, &t.s_space}) {
      csv += ',';
      append_float(csv, (*col)[k]);
    }
    csv += '\n';
  }
  Status saved = write_file_atomically(*out_path, csv);
  if (!saved) {
    std::fprintf(stderr, "%s\n", saved.error().message.c_str());
    return 1;
  }
  return 0;
}

}  // namespace ks::cli
