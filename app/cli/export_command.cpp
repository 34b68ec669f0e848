// kinesphere-cli export: a named composition of a project file, baked with the project's blend
// window on the library's motions and written as glTF 2.0 binary or BVH. The clip indices of a
// composition are those of the project's analysis, so the command needs the .ksa: --library
// LIB.ksa when given, else the project's "analysis" path. The cache must be fresh and its clips
// readable (the motion is read again from the BVH files).

#include "app/cli/export_command.h"

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/bvh_units_option.h"
#include "app/cli/graph_options.h"
#include "app/cli/reporting.h"
#include "core/base/atomic_file.h"
#include "core/io/project_file.h"

namespace ks::cli {

namespace {

constexpr const char* kExportName = "export";

// The output's format and the options only one format takes.
Status read_format(const ParsedArgs& parsed, ExportOptions& o) {
  const OutputFormat format = output_format(o.output);
  if (format != OutputFormat::glb && format != OutputFormat::bvh) {
    return Error{o.output + ": the output must end in .glb or .bvh"};
  }
  if (format == OutputFormat::bvh && parsed.has("--no-mesh")) {
    return Error{"--no-mesh is for .glb"};
  }
  o.bake.mesh = !parsed.has("--no-mesh");
  if (auto text = parsed.get("--fps")) {
    Result<double> number = read_number("--fps", *text);
    if (!number) return number.error();
    if (!(*number > 0)) return Error{"--fps must be positive"};
    o.bake.fps = *number;
  }
  return read_bvh_units(parsed, format == OutputFormat::bvh, o.bake.units_per_metre);
}

// The composition asked for, or the only one; the failure lists the project's compositions.
Outcome<const ProjectComposition*> find_composition(const ExportOptions& o,
                                                    const Project& project) {
  const ProjectComposition* entry = nullptr;
  if (o.composition) {
    entry = project.find(*o.composition);
  } else if (project.compositions.size() == 1) {
    entry = &project.compositions[0];
  }
  if (entry) return entry;
  std::string names;
  for (const ProjectComposition& c : project.compositions)
    names += (names.empty() ? "" : ", ") + c.name;
  const std::string why = o.composition ? "no composition named \"" + *o.composition + "\""
                                        : std::string("give --composition NAME");
  return file_failure(o.project + ": " + why +
                      " (compositions: " + (names.empty() ? "none" : names) + ")");
}

// Warns when the analysis was made from other inputs, or with another mirror option, than the
// project's library: a composition indexes the clips of the analysis it was made with.
void warn_on_other_inputs(const ExportOptions& o, const std::string& analysis,
                          const Project& project, const AnalysedLibrary& library) {
  if (project.library.empty()) return;
  std::vector<std::string> inputs;
  for (const std::string& i : library.analysis.recipe.inputs)
    inputs.push_back(std::filesystem::absolute(i).lexically_normal().string());
  if (inputs != project.library)
    std::fprintf(stderr,
                 "warning: %s was analysed from other inputs than %s's library; clip indices "
                 "may not match\n",
                 analysis.c_str(), o.project.c_str());
  else if (library.analysis.recipe.mirror != project.mirror)
    std::fprintf(stderr,
                 "warning: %s was analysed %s mirrored copies, %s's library %s; clip indices may "
                 "not match\n",
                 analysis.c_str(), project.mirror ? "without" : "with", o.project.c_str(),
                 project.mirror ? "with them" : "without");
}

}  // namespace

Outcome<ExportOptions> parse_export_options(const Args& args) {
  Result<ParsedArgs> parsed =
      read_args(args, {"--no-mesh"},
                {"-o", "--composition", "--library", "--fps", "--units", "--units-per-metre"});
  if (!parsed) return usage_failure(kExportName, parsed.error().message);
  const auto output = parsed->get("-o");
  if (parsed->positional.size() != 1 || !output) return usage_line_failure(kExportName);
  ExportOptions o;
  o.project = parsed->positional[0];
  o.output = *output;
  o.composition = parsed->get("--composition");
  o.library = parsed->get("--library");
  if (Status s = read_format(*parsed, o); !s) return usage_failure(kExportName, s.error().message);
  return o;
}

Outcome<ExportReport> run_export(const ExportOptions& o) {
  if (Status s = check_can_save(o.output); !s) return file_failure(s.error().message);
  Result<Project> project = load_project_reporting(o.project);
  if (!project) return file_failure(project.error().message);
  Outcome<const ProjectComposition*> found = find_composition(o, *project);
  if (const Failure* f = std::get_if<Failure>(&found)) return *f;
  const ProjectComposition& entry = *std::get<const ProjectComposition*>(found);
  const std::string analysis = o.library.value_or(project->analysis);
  if (analysis.empty()) {
    return file_failure(o.project +
                        ": the project names no analysis: give --library LIB.ksa (kinesphere-cli "
                        "analyze makes one)");
  }
  Outcome<AnalysedLibrary> opened = open_library_step(analysis);
  if (const Failure* f = std::get_if<Failure>(&opened)) return *f;
  const AnalysedLibrary& library = std::get<AnalysedLibrary>(opened);
  warn_on_other_inputs(o, analysis, *project, library);
  const std::string quoted = "composition \"" + entry.name + "\"";
  if (Status valid = validate_composition(entry.composition, library.frame_counts); !valid) {
    return file_failure(o.project + ": " + quoted + " does not fit " + analysis + ": " +
                        valid.error().message);
  }
  if (entry.composition.empty()) return file_failure(o.project + ": " + quoted + " is empty");
  BakeOutputOptions bake = o.bake;
  bake.blend = project->blend;
  bake.name = entry.name;
  if (Status s = bake_and_save(library, entry.composition, o.output, bake); !s) {
    return file_failure(s.error().message);
  }
  return ExportReport{entry.name, entry.composition.segments.size(),
                      entry.composition.frame_count()};
}

void print_export(const ExportOptions& o, const ExportReport& r) {
  std::printf("%s: composition \"%s\", %zu segments, %lld frames at 30 fps\n", o.output.c_str(),
              r.name.c_str(), r.segments, static_cast<long long>(r.frames));
}

int export_command(const Args& args) {
  return run_steps(args, parse_export_options, run_export, print_export);
}

}  // namespace ks::cli
