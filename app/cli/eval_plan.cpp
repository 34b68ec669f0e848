#include "app/cli/eval_plan.h"

#include <cstdio>

#include "app/cli/synth_plan.h"
#include "core/eval/plan_adherence.h"
#include "core/io/json_fields.h"

namespace ks::cli {
namespace {

// The largest seed eval reads (--seed's range: seeds + r stay exact as doubles).
constexpr uint64_t kMaxEvalSeed = 9007199254740992ull;

// Why no frame of `plan`'s targets could be scored, target by target.
std::string unscored_targets(const ComposePlan& plan, const ClipLabels& labels) {
  if (plan.schedule.empty()) return "the start's own style: the runs' start clips have no label";
  std::string out;
  for (size_t k = 0; k < plan.schedule.size(); ++k) {
    const StyleTarget& t = plan.schedule[k];
    std::string why;
    if (t.own) {
      why = "own style: the runs' start clips have no label";
    } else if (t.clip < 0) {
      why = "an example outside the library";
    } else if (labels.clip_label[static_cast<size_t>(t.clip)] < 0) {
      why = t.name + " has no label";
    } else {
      continue;
    }
    out += (out.empty() ? "" : "; ") + json_child("/schedule", k) + ": " + why;
  }
  return out.empty() ? "no labelled target falls within the dances" : out;
}

const char* figure_text(const std::optional<double>& v, char* buffer, size_t size) {
  if (!v) return "-";
  std::snprintf(buffer, size, "%.3f", *v);
  return buffer;
}

}  // namespace

Status read_eval_plan(const std::string& path, const ParsedArgs& parsed, EvalOptions& o) {
  DanceDurationOptions dance;
  dance.policy = o.policy;
  dance.policy.seed = static_cast<uint64_t>(o.seed);
  dance.transitions = static_cast<int>(o.transitions);
  BlendOptions blend;
  blend.window = static_cast<int>(o.blend);
  Result<PlanSpec> spec = read_plan_settings(path, parsed, dance, blend);
  if (!spec) return spec.error();
  if (dance.policy.seed > kMaxEvalSeed) {
    return Error{plan_name(*spec) + ": /seed: eval takes seeds up to " +
                 std::to_string(kMaxEvalSeed) + ", got " + std::to_string(dance.policy.seed)};
  }
  o.policy.kind = dance.policy.kind;
  o.seed = static_cast<int64_t>(dance.policy.seed);
  o.transitions = dance.transitions;
  o.seconds = dance.seconds;
  o.blend = blend.window;  // the smoothness figure's; per-cut blends do not change the dances
  o.plan = std::move(*spec);
  return Ok{};
}

void describe_plan(const ComposePlan& plan, const ClipLabels& labels, EvalReport& r) {
  int64_t from = 0;
  for (const StyleTarget& t : plan.schedule) {
    EvalPlanTarget out{t.name, from, t.frames, "", t.own};
    const int32_t label = t.clip >= 0 ? labels.clip_label[static_cast<size_t>(t.clip)] : -1;
    if (label >= 0) out.label = labels.names[static_cast<size_t>(label)];
    r.plan_targets.push_back(std::move(out));
    from += t.frames;
  }
  const Evaluation& ev = r.evaluation;
  bool unscored = false;
  for (int m = 0; m < ev.method_count; ++m) {
    r.plan_adherence[m] = mean_plan_adherence(ev.methods[m].adherence);
    r.targets_on_time[m] = targets_on_time(ev.methods[m].stats);
    unscored = unscored || !r.plan_adherence[m];
  }
  if (unscored) {
    r.plan_note =
        "plan adherence is null: no dance frame was scored, since no target carries a "
        "label (" +
        unscored_targets(plan, labels) + ")";
  }
}

void print_plan_lines(const EvalOptions& o, const EvalReport& r) {
  if (!o.plan) return;
  const Evaluation& ev = r.evaluation;
  std::printf("plan %s, %zu targets: plan adherence", plan_name(*o.plan).c_str(),
              r.plan_targets.size());
  char text[32];
  for (int m = 0; m < ev.method_count; ++m) {
    std::printf("%s %s %s", m == 0 ? "" : ",", graph_method_name(kEvaluationMethods[m]),
                figure_text(r.plan_adherence[m], text, sizeof text));
  }
  std::printf("; targets on time");
  for (int m = 0; m < ev.method_count; ++m) {
    std::printf("%s %s %s", m == 0 ? "" : ",", graph_method_name(kEvaluationMethods[m]),
                figure_text(r.targets_on_time[m], text, sizeof text));
  }
  std::printf("\n");
  if (!r.plan_note.empty()) std::printf("%s\n", r.plan_note.c_str());
}

}  // namespace ks::cli
