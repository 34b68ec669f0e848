#include "core/io/transition_json.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace ks {

nlohmann::ordered_json transition_json(const CompositionTransition& t) {
  nlohmann::ordered_json x = {{"candidate_row", t.candidate_row},
                              {"src_clip", t.src_clip},
                              {"src_frame", t.src_frame},
                              {"dst_clip", t.dst_clip},
                              {"dst_frame", t.dst_frame},
                              {"theta", t.theta},
                              {"x0", t.x0},
                              {"z0", t.z0},
                              {"score", nullptr}};
  if (std::isfinite(t.score)) x["score"] = t.score;
  return x;
}

nlohmann::ordered_json transitions_json(const Composition& composition) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const CompositionTransition& t : composition.transitions) out.push_back(transition_json(t));
  return out;
}

}  // namespace ks
