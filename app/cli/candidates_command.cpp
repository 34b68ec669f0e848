// kinesphere-cli candidates: the candidate transition table of a .ksa file as CSV.

#include <cstdio>
#include <string>

#include "app/cli/args.h"
#include "app/cli/command_steps.h"
#include "app/cli/csv.h"
#include "app/cli/reporting.h"
#include "core/io/analysis_cache.h"

namespace ks::cli {

int candidates_command(const Args& args) {
  auto parsed = parse_args("candidates", args, {}, {"-o"});
  if (!parsed) return 2;
  const auto out_path = parsed->get("-o");
  if (parsed->positional.size() != 1 || !out_path) {
    return report_failure(usage_line_failure("candidates"));
  }
  Result<CachedAnalysis> a = load_fresh_analysis(parsed->positional[0]);
  if (!a) {
    std::fprintf(stderr, "%s\n", a.error().message.c_str());
    return 1;
  }
  const CandidateTable& t = a->candidates;
  std::string csv =
      "src_clip,src_frame,dst_clip,dst_frame,posture,s_body,s_effort,s_shape,s_space\n";
  csv.reserve(csv.size() + t.size() * 120);
  // A clip is named by its file; a mirrored copy, which shares its file, says so.
  auto clip_text = [&](int32_t c) {
    const LibraryClip& clip = a->clips[c];
    return clip.mirror ? clip.path + " (mirror)" : clip.path;
  };
  for (size_t k = 0; k < t.size(); ++k) {
    append_text(csv, clip_text(t.src_clip[k]));
    csv += ',' + std::to_string(t.src_frame[k]) + ',';
    append_text(csv, clip_text(t.dst_clip[k]));
    csv += ',' + std::to_string(t.dst_frame[k]);
    for (const auto* col : {&t.posture, &t.s_body, &t.s_effort, &t.s_shape, &t.s_space}) {
      csv += ',';
      append_number(csv, (*col)[k]);
    }
    csv += '\n';
  }
  return save_reporting(*out_path, csv);
}

}  // namespace ks::cli
