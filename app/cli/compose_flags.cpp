#include "app/cli/compose_flags.h"

#include <cmath>
#include <utility>

namespace ks::cli {
namespace {

Status read_weight(const ParsedArgs& parsed, const std::string& option, double& out) {
  const auto text = parsed.get(option);
  if (!text) return Ok{};
  Result<double> v = read_number(option, *text);
  if (!v) return v.error();
  if (!(*v >= 0.0) || *v > 1000.0) return Error{option + " must be a number from 0 to 1000"};
  out = *v;
  return Ok{};
}

}  // namespace

void add_compose_names(std::set<std::string>& flags, std::set<std::string>& valued) {
  flags.insert("--style-aware");
  valued.insert({"--novelty", "--style-weight", "--cut-weight", "--match-weight",
                 "--velocity-weight", "--length-weight", "--horizon", "--style-target"});
}

Status read_compose_flags(const ParsedArgs& parsed, ComposeOptions& o) {
  double novelty = 1.0;
  if (Status s = read_weight(parsed, "--novelty", novelty); !s) return s;
  const ComposeWeights defaults;
  o.weights.replay = novelty * defaults.replay;
  o.weights.reuse = novelty * defaults.reuse;
  for (const auto& [option, weight] : {std::pair{"--style-weight", &o.weights.style},
                                       {"--cut-weight", &o.weights.cut},
                                       {"--match-weight", &o.weights.match},
                                       {"--velocity-weight", &o.weights.velocity},
                                       {"--length-weight", &o.weights.length}}) {
    if (Status s = read_weight(parsed, option, *weight); !s) return s;
  }
  int64_t horizon = o.horizon;
  if (Status s = read_whole_number(parsed, "--horizon", 1, 8, horizon); !s) return s;
  o.horizon = static_cast<int>(horizon);
  o.style_aware = parsed.has("--style-aware");
  if (auto space = parsed.get("--style-target")) {
    if (*space == "mean") {
      o.style_target = StyleTargetSpace::mean;
    } else if (*space == "residual") {
      o.style_target = StyleTargetSpace::residual;
    } else {
      return Error{"--style-target must be mean or residual, got '" + *space + "'"};
    }
  }
  return Ok{};
}

}  // namespace ks::cli
