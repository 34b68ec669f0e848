#include "core/workflow/evaluation_setup.h"

#include <utility>

#include "core/workflow/example_motion.h"

namespace ks {
namespace {

// The labels, table and costs of the library's clips.
Status label_library(const LabelSources& sources, const LibraryView& library,
                     EvaluationSetup& setup) {
  std::vector<std::string> paths;
  for (const LibraryClip& c : library.analysis->clips) {
    paths.push_back(c.path);
    setup.frame_counts.push_back(c.frames);
  }
  Result<ClipLabels> labels = label_clips(sources.rule, paths);
  if (!labels) return labels.error();
  if (labels->names.empty()) {
    return Error{"labels: '" + sources.spec + "' gives no clip of " + library.name + " a label"};
  }
  setup.labels = std::move(*labels);
  setup.distances =
      sources.distances ? *sources.distances : unit_label_distances(setup.labels.names);
  Result<LabelCosts> costs = make_label_costs(setup.labels, setup.distances, paths.size());
  if (!costs) return costs.error();
  setup.costs = std::move(*costs);
  return Ok{};
}

// The example's expected labels: a written schedule, or one label for the whole example from a
// rule (the given spec, else the library's) applied to its file name.
Result<LabelSchedule> example_schedule(const LabelSources& sources,
                                       const EvaluationSetupOptions& options,
                                       const std::vector<std::string>& label_names,
                                       EvaluationSetupStep& step) {
  const std::string& path = *options.example_path;
  const std::optional<std::string>& given = options.example_labels;
  if (given && given->find('@') != std::string::npos) {
    step = EvaluationSetupStep::schedule;
    return parse_label_schedule(*given, label_names);
  }
  Result<LabelRule> rule = given ? parse_label_spec(*given) : Result<LabelRule>(sources.rule);
  if (!rule) return rule.error();
  Result<ClipLabels> labels = label_clips(*rule, {path});
  if (!labels) return labels.error();
  if (labels->names.empty()) {
    return Error{path +
                 ": the label rule gives the example no label (use --example-labels "
                 "label@frame,...)"};
  }
  Result<LabelSchedule> schedule = parse_label_schedule(labels->names[0], label_names);
  if (!schedule) return Error{path + ": " + schedule.error().message};
  return schedule;
}

// The example and its schedule, when one is followed.
Status read_example(const LabelSources& sources, const LibraryView& library,
                    const EvaluationSetupOptions& options, EvaluationSetup& setup,
                    EvaluationSetupStep& step) {
  step = EvaluationSetupStep::example;
  if (!options.example_path) return Ok{};
  Result<CanonicalMotion> example =
      load_example(library.analysis->recipe, ExampleOptions{*options.example_path});
  if (!example) return example.error();
  setup.example = std::move(*example);
  setup.example_name = *options.example_path;
  Result<LabelSchedule> schedule = example_schedule(sources, options, setup.labels.names, step);
  if (!schedule) return schedule.error();
  setup.schedule = std::move(*schedule);
  return Ok{};
}

}  // namespace

Result<LabelSources> read_label_sources(const LabelSourceOptions& options) {
  LabelSources out;
  out.spec = options.label_spec;
  Result<LabelRule> rule = parse_label_spec(options.label_spec);
  if (!rule) return rule.error();
  out.rule = std::move(*rule);
  if (!options.distances_path.empty()) {
    Result<LabelDistances> table = read_label_distances(options.distances_path);
    if (!table) return table.error();
    out.distances = std::move(*table);
  }
  return out;
}

Result<EvaluationSetup> make_evaluation_setup(const LabelSources& sources,
                                              const LibraryView& library,
                                              const EvaluationSetupOptions& options,
                                              EvaluationSetupStep* failed) {
  EvaluationSetupStep step = EvaluationSetupStep::labels;
  auto fail = [&](const Error& e) -> Result<EvaluationSetup> {
    if (failed != nullptr) *failed = step;
    return e;
  };
  if (library.analysis == nullptr) return fail(Error{"there is no analysed library to evaluate"});
  EvaluationSetup setup;
  if (Status s = label_library(sources, library, setup); !s) return fail(s.error());
  if (Status s = read_example(sources, library, options, setup, step); !s) return fail(s.error());
  // Every policy gets the guide: the guided ones follow it, and every dance's style drift is
  // measured with it.
  step = EvaluationSetupStep::guide;
  Result<StyleGuide> guide =
      make_library_guide(library, setup.example ? &*setup.example : nullptr, setup.example_name);
  if (!guide) return fail(guide.error());
  setup.guide = std::move(*guide);
  if (failed != nullptr) *failed = EvaluationSetupStep::none;
  return setup;
}

EvaluationInput EvaluationSetup::input(const LibraryView& library) const {
  EvaluationInput in;
  in.candidates = library.analysis != nullptr ? &library.analysis->candidates : nullptr;
  in.frame_counts = frame_counts;
  in.canonical = library.canonical;
  in.guide = &guide;
  in.costs = &costs;
  in.example = example ? &*example : nullptr;
  in.schedule = schedule ? &*schedule : nullptr;
  in.library_name = library.name;
  in.example_name = example_name;
  return in;
}

}  // namespace ks
