#pragma once
// How the posture correlation P is normalised before T_MG is applied (issue 14, point 8).
//
// The paper's P = 1 − (D − D_min)/(D_max − D_min) (LMA_SPEC §9.3) divides by the largest window
// distance of the whole library, often one outlier, so P of the candidates (local minima of D)
// sits at 0.97–1.00 and T_MG barely changes the graph. The robust option divides by a high
// percentile of D over the candidates instead:
//
//   P_robust = 1 − (D − D_min)/(D_q − D_min), clamped to [0, 1], D_q the q-quantile of D over
//   the candidates (q = kRobustDistanceQuantile).
//
// P is affine and decreasing in D, so D_q is the paper P of the (1 − q)-quantile of P over the
// candidates (the reference P_ref), P_robust = 1 − (1 − P)/(1 − P_ref), and a robust threshold t
// is the paper threshold 1 − (1 − t)(1 − P_ref): the graph is still built from the paper's P,
// the order of transitions is the same, only where T_MG cuts moves. The paper's normalisation
// stays the default (the evaluation uses it).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/base/result.h"

namespace ks {

/// Which normalisation the posture threshold T_MG is stated in.
enum class PostureNormalisation {
  /// The paper's: by D_max over every window pair of the library (LMA_SPEC §9.3), the default.
  paper,
  /// By the kRobustDistanceQuantile-quantile of D over the candidate transitions.
  robust,
};

/// The quantile of D over the candidates that the robust normalisation divides by.
inline constexpr double kRobustDistanceQuantile = 0.95;

/// The normalisation's name as used on the command line and in project files ("paper",
/// "robust").
const char* posture_normalisation_name(PostureNormalisation normalisation);
/// Parses a normalisation name; an Error lists the accepted names.
Result<PostureNormalisation> parse_posture_normalisation(const std::string& name);

/// P_ref, the paper P at the robust normalisation's reference distance D_q: the
/// (1 − kRobustDistanceQuantile)-quantile of the candidates' paper P (1 when there is none).
double robust_posture_reference(std::span<const float> paper_posture);

/// A candidate's P under `normalisation`, from its paper P; `reference` is P_ref (unused for
/// paper).
double normalised_posture(double paper_posture, PostureNormalisation normalisation,
                          double reference);

/// The paper-P threshold that keeps the candidates whose normalised P is ≥ `threshold`.
double paper_posture_threshold(double threshold, PostureNormalisation normalisation,
                               double reference);

/// Counts of the candidates' normalised P in `bins` equal bins over [lo, 1]; values below lo
/// are left out, 1 falls into the last bin. Empty when bins < 1 or lo is not below 1.
std::vector<int64_t> posture_histogram(std::span<const float> paper_posture,
                                       PostureNormalisation normalisation, double reference,
                                       double lo, int bins);

}  // namespace ks
