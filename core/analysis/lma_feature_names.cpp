// Names and descriptions of the 114 LMA measurements, from the phi table of LMA_SPEC §5.

#include <string>

#include "core/analysis/lma_features.h"

namespace ks {
namespace {

// One row of the phi table in §5 order: the statistics letters are x = max, n = min, s = std,
// m = mean (always in that order); c = count, t = total, l = the three hand-level fractions.
struct FeatureGroup {
  const char* feature;
  const char* description;
  const char* side;
  const char* stats;
};

constexpr FeatureGroup kGroups[] = {
    {"f1", "foot-hip distance", "L", "xnsm"},
    {"f1", "foot-hip distance", "R", "xnsm"},
    {"f2", "hand-shoulder distance", "L", "xnsm"},
    {"f2", "hand-shoulder distance", "R", "xnsm"},
    {"f3", "hands distance", "", "xnsm"},
    {"f4", "hand-head distance", "L", "xnsm"},
    {"f4", "hand-head distance", "R", "xnsm"},
    {"f5", "pelvis-ground distance", "", "xnsm"},
    {"f6", "hip-ground minus foot-hip", "", "xnsm"},
    {"f7", "centroid-ground distance", "", "xnsm"},
    {"f8", "centroid-pelvis distance", "", "xnsm"},
    {"f9", "gait size", "", "xnsm"},
    {"f10", "head orientation angle", "", "xnsm"},
    {"f11", "deceleration peaks", "", "c"},
    {"f12", "pelvis speed", "", "xsm"},
    {"f13", "hand speed", "L", "xsm"},
    {"f13", "hand speed", "R", "xsm"},
    {"f14", "foot speed", "L", "xsm"},
    {"f14", "foot speed", "R", "xsm"},
    {"f15", "pelvis acceleration", "", "xs"},
    {"f16", "hand acceleration", "L", "xs"},
    {"f16", "hand acceleration", "R", "xs"},
    {"f17", "foot acceleration", "L", "xs"},
    {"f17", "foot acceleration", "R", "xs"},
    {"f18", "pelvis jerk", "", "xs"},
    {"f19", "volume 5 end joints", "", "xnsm"},
    {"f20", "volume upper body", "", "xnsm"},
    {"f21", "volume lower body", "", "xnsm"},
    {"f22", "volume left side", "", "xnsm"},
    {"f23", "volume right side", "", "xnsm"},
    {"f24", "torso height", "", "xnsm"},
    {"f25", "hands level", "", "l"},
    {"f26", "total distance", "", "t"},
    {"f27", "total area", "", "t"},
    {"f28", "total volume", "", "t"},
    {"f29", "cumulative distribution", "", "xnsm"},
};

const char* stat_name(char c) {
  switch (c) {
    case 'x':
      return "max";
    case 'n':
      return "min";
    case 's':
      return "std";
    case 'm':
      return "mean";
    case 'c':
      return "count";
    default:
      return "total";
  }
}

}  // namespace

std::string lma_feature_name(int k) {
  return "phi" + std::to_string(k + 1);
}

std::string lma_feature_description(int k) {
  int column = 0;
  for (const FeatureGroup& g : kGroups) {
    if (g.stats[0] == 'l') {
      if (k < column + 3) {
        static const char* kLevels[] = {"upper fraction", "middle fraction", "low fraction"};
        return std::string(g.feature) + " " + g.description + " " + kLevels[k - column];
      }
      column += 3;
      continue;
    }
    for (const char* c = g.stats; *c; ++c, ++column) {
      if (column == k) {
        std::string text = std::string(g.feature) + " " + g.description;
        if (*g.side) text += std::string(" ") + g.side;
        return text + " " + stat_name(*c);
      }
    }
  }
  return "unknown";
}

}  // namespace ks
