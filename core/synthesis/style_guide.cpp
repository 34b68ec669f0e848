#include "core/synthesis/style_guide.h"

#include <algorithm>
#include <string>

#include "core/analysis/posture_distance.h"

namespace ks {

int StyleGuide::example_frame(int64_t dance_frame) const {
  int lo = 0, hi = -1;
  if (example && example->rows() > 0) {
    lo = example->anchors.front();
    hi = example->anchors.back();
  } else if (example_motion.frame_count >= kWindowLength) {
    lo = first_anchor();
    hi = first_anchor() + anchor_count(example_motion.frame_count) - 1;
  } else {
    return -1;
  }
  // Dance frame 0 is the example's first window: frame t is t frames later in the example.
  return static_cast<int>(std::clamp<int64_t>(dance_frame + lo, lo, hi));
}

Result<StyleGuide> make_style_guide(std::span<const CanonicalMotion> clips,
                                    const ZScoreStats& stats, double distance_min,
                                    double distance_max, const CanonicalMotion* example,
                                    const StyleLibraryOptions& o) {
  if (!(distance_max > distance_min)) {
    return Error{"style guide: the library's posture distance range is empty"};
  }
  Result<std::vector<StyleVectors>> library = library_style_vectors(clips, stats, o);
  if (!library) return library.error();
  StyleGuide g;
  g.library = std::move(*library);
  g.library_motions = clips;
  g.distance_min = distance_min;
  g.distance_max = distance_max;
  g.style = o.style;
  if (example) {
    if (Status s = validate_posture_motion(*example, "example"); !s) {
      return Error{"style guide: " + s.error().message};
    }
    Result<LmaFeatures> f = compute_lma_features(*example, o.lma);
    if (!f) return Error{"style guide: example: " + f.error().message};
    Result<StyleVectors> v = style_vectors(*f, stats, o.style);
    if (!v) return Error{"style guide: example: " + v.error().message};
    g.example = std::move(*v);
    g.example_motion = *example;
  }
  return g;
}

StyleWeights guide_weights(const GraphParams& p) {
  const StyleWeights used = used_style_weights(p);
  const double sum = used.w[0] + used.w[1] + used.w[2] + used.w[3];
  if (sum > 0.0) return used;
  GraphParams equal = p;
  equal.weights = StyleWeights{};
  return used_style_weights(equal);
}

Result<double> guide_style_similarity(const StyleGuide& guide, const StyleWeights& weights,
                                      const StyleVectors& a, int frame_a, const StyleVectors& b,
                                      int frame_b) {
  Result<std::array<double, kStyleComponentCount>> s =
      window_similarity(a, frame_a, b, frame_b, guide.style);
  if (!s) return s.error();
  return combined_similarity(*s, weights);
}

Result<double> example_similarity(const StyleGuide& guide, const GraphParams& params,
                                  int example_frame, int32_t clip, int32_t frame) {
  if (params.method != GraphMethod::mg) {
    if (!guide.example) return Error{"style guide: no example style vectors"};
    if (clip < 0 || static_cast<size_t>(clip) >= guide.library.size()) {
      return Error{"style guide: no style vectors for clip " + std::to_string(clip)};
    }
    return guide_style_similarity(guide, guide_weights(params), *guide.example, example_frame,
                                  guide.library[clip], frame);
  }
  if (guide.example_motion.frame_count < kWindowLength) {
    return Error{"style guide: no example motion"};
  }
  if (clip < 0 || static_cast<size_t>(clip) >= guide.library_motions.size()) {
    return Error{"style guide: no motion for clip " + std::to_string(clip)};
  }
  const CanonicalMotion& m = guide.library_motions[clip];
  const int last_ex = first_anchor() + anchor_count(guide.example_motion.frame_count) - 1;
  const int last = first_anchor() + anchor_count(m.frame_count) - 1;
  if (example_frame < first_anchor() || example_frame > last_ex || frame < first_anchor() ||
      frame > last) {
    return Error{"style guide: a frame without a posture window"};
  }
  // Same D as the analysis (window clouds, one rigid alignment); the clips were validated when
  // they were analysed, so only the two windows are read here.
  Result<WindowAlignment> a = align_point_clouds(window_points(guide.example_motion, example_frame),
                                                 window_points(m, frame));
  if (!a) return a.error();
  return 1.0 - (a->distance - guide.distance_min) / (guide.distance_max - guide.distance_min);
}

}  // namespace ks
