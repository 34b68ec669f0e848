#include "core/motion/mirror_frames.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

namespace ks {

namespace {

// Shape mismatches weigh more than rotation likeness: the shape decides, likeness breaks ties.
constexpr double kShapeWeight = 10.0;
constexpr double kChainWeight = 4.0;
constexpr double kMaxShapeDegrees = 20.0;
constexpr double kTiny = 1e-9;

// The world's reflection first (ties go to it), then the signed axis permutations of det -1.
std::vector<Mat3> frame_candidates(const Mat3& world) {
  std::vector<Mat3> out = {world};
  constexpr int kPermutations[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                       {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : kPermutations) {
    for (int signs = 0; signs < 8; ++signs) {
      Mat3 k = Mat3::Zero();
      for (int r = 0; r < 3; ++r) k(r, p[r]) = (signs >> r & 1) ? -1.0 : 1.0;
      if (k.determinant() > 0 || (k - world).cwiseAbs().maxCoeff() < 1e-12) continue;
      out.push_back(k);
    }
  }
  return out;
}

// What the choice reads of one joint's motion.
struct JointStats {
  Quat mean = Quat::Identity();  // mean local rotation
  double steadiness = 0.0;       // |sum of unit quaternions| / frames: 1 for a fixed rotation
  std::optional<Vec3> rest;      // the local translation, when it never changes
};

std::vector<JointStats> joint_stats(const Clip& clip) {
  const int joints = clip.joint_count();
  std::vector<JointStats> out(joints);
  for (int j = 0; j < joints; ++j) {
    JointStats& s = out[j];
    if (clip.frame_count == 0) {
      s.rest = clip.skeleton.joints[j].offset;
      continue;
    }
    const Vec3 t0 = clip.translation(0, j);
    const Eigen::Vector4d q0 = clip.rotation(0, j).coeffs();
    Eigen::Vector4d sum = Eigen::Vector4d::Zero();
    double moved = 0.0;
    for (int f = 0; f < clip.frame_count; ++f) {
      const Eigen::Vector4d q = clip.rotation(f, j).normalized().coeffs();
      sum += q.dot(q0) < 0 ? Eigen::Vector4d(-q) : q;
      moved = std::max(moved, (clip.translation(f, j) - t0).norm());
    }
    s.steadiness = sum.norm() / clip.frame_count;
    if (sum.norm() > kTiny) s.mean = Quat(sum.normalized());
    if (moved <= 1e-4 * t0.norm() + kTiny) s.rest = t0;
  }
  return out;
}

// |a - b| relative to the longer, and the angle between them (degrees); zero for two tiny ones.
std::pair<double, double> mismatch(const Vec3& a, const Vec3& b) {
  const double longer = std::max(a.norm(), b.norm());
  if (longer <= kTiny) return {0.0, 0.0};
  const double shorter = std::min(a.norm(), b.norm());
  const double cosine = shorter <= kTiny ? -1.0 : a.dot(b) / (a.norm() * b.norm());
  return {(a - b).norm() / longer, std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / EIGEN_PI};
}

// Chooses K for every pair of joints (represented by its smaller index), parents first.
class FrameChoice {
 public:
  FrameChoice(const Clip& clip, const std::vector<int>& partner, const Mat3& world)
      : s_(clip.skeleton),
        partner_(partner),
        world_(world),
        stats_(joint_stats(clip)),
        cand_(frame_candidates(world)) {
    const int n = static_cast<int>(cand_.size());
    transpose_.resize(n);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        if ((cand_[a].transpose() - cand_[b]).cwiseAbs().maxCoeff() < 1e-12) transpose_[a] = b;
  }

  Result<std::vector<Mat3>> run() {
    const int joints = static_cast<int>(s_.joints.size()), n = static_cast<int>(cand_.size());
    std::vector<std::vector<int>> child_nodes(joints);
    for (int c = 1; c < joints; ++c)
      if (is_node(c)) child_nodes[node_of(s_.joints[c].parent)].push_back(c);
    // sub[c][p]: least cost of c's subtree with c's parent frame map p; pick[c][p] its K.
    std::vector<std::vector<double>> sub(joints, std::vector<double>(n, 0.0));
    std::vector<std::vector<int>> pick(joints, std::vector<int>(n, 0));
    for (int c = joints - 1; c >= 0; --c) {
      if (!is_node(c)) continue;
      // What does not depend on the parent's frame map: the shape and the subtrees.
      std::vector<double> fixed(n, 0.0);
      for (int k = 0; k < n; ++k) {
        fixed[k] = kShapeWeight * shape_cost(c, k).first;
        for (int d : child_nodes[c]) fixed[k] += sub[d][oriented(d, c, k)];
      }
      for (int p = 0; p < (c == 0 ? 1 : n); ++p) {
        double best = std::numeric_limits<double>::infinity();
        for (int k = 0; k < n; ++k) {
          if (partner_[c] == c && transpose_[k] != k) continue;  // midline joints: K = Kᵀ
          const double cost = fixed[k] + likeness_cost(c, p, k) + chain_cost(c, p, k);
          if (cost < best - 1e-12) {
            best = cost;
            pick[c][p] = k;
          }
        }
        sub[c][p] = best;
      }
    }
    std::vector<int> chosen(joints, 0);
    std::vector<Mat3> frame(joints);
    for (int c = 0; c < joints; ++c) {
      if (!is_node(c)) continue;
      const int up = c == 0 ? 0 : node_of(s_.joints[c].parent);
      const int p = c == 0 ? 0 : oriented(c, up, chosen[up]);
      chosen[c] = pick[c][p];
      if (Status ok = check_shape(c, chosen[c]); !ok) return ok.error();
      frame[c] = cand_[chosen[c]];
      frame[partner_[c]] = cand_[transpose_[chosen[c]]];
    }
    return frame;
  }

 private:
  bool is_node(int j) const { return partner_[j] >= j; }
  int node_of(int j) const { return std::min(j, partner_[j]); }
  // The frame map of node d's parent, seen from d, when the node `parent` takes candidate k.
  int oriented(int d, int parent, int k) const {
    return s_.joints[d].parent == parent ? k : transpose_[k];
  }

  // Summed relative mismatch of the children (and End Site) under K, and the worst angle.
  std::pair<double, double> shape_cost(int j, int k) const {
    const Mat3& K = cand_[k];
    const int q = partner_[j];
    double sum = 0.0, worst = 0.0;
    auto add = [&](const Vec3& a, const Vec3& b) {
      const auto [relative, degrees] = mismatch(K * a, b);
      sum += relative;
      worst = std::max(worst, degrees);
    };
    for (size_t c = 1; c < s_.joints.size(); ++c) {
      if (s_.joints[c].parent != j) continue;
      const JointStats &a = stats_[c], &b = stats_[partner_[c]];
      if (a.rest && b.rest) add(*a.rest, *b.rest);
    }
    const Joint &a = s_.joints[j], &b = s_.joints[q];
    if (a.end_site && b.end_site) add(*a.end_site, *b.end_site);
    return {sum, worst};
  }

  // A limb keeps its parent's convention: a paired joint under a paired joint pays for a change.
  double chain_cost(int j, int p, int k) const {
    const int parent = s_.joints[j].parent;
    if (parent < 0 || partner_[j] == j || partner_[parent] == parent || p == k) return 0.0;
    return kChainWeight;
  }

  // How far the mean mirrored rotation of j lies from its own mean (radians), by steadiness.
  double likeness_cost(int j, int p, int k) const {
    const JointStats &own = stats_[j], &other = stats_[partner_[j]];
    const double weight = std::min(own.steadiness, other.steadiness);
    if (weight <= 0.0) return 0.0;
    const Mat3 left = j == 0 ? world_ : Mat3(cand_[p].transpose());
    const Mat3 mirrored = left * other.mean.toRotationMatrix() * cand_[k];
    return weight * Quat(mirrored).normalized().angularDistance(own.mean);
  }

  Status check_shape(int j, int k) const {
    const double worst = shape_cost(j, k).second;
    if (worst <= kMaxShapeDegrees) return Ok{};
    const std::string a = s_.joints[j].name, b = s_.joints[partner_[j]].name;
    char degrees[32];
    std::snprintf(degrees, sizeof degrees, "%.0f", worst);
    return Error{"the joint frames of '" + a + "' and '" + b +
                 "' are not mirror images: no mirror maps the children of '" + a +
                 "' onto those of '" + b + "' (the closest is " + degrees + " degrees off)"};
  }

  const Skeleton& s_;
  const std::vector<int>& partner_;
  Mat3 world_;
  std::vector<JointStats> stats_;
  std::vector<Mat3> cand_;
  std::vector<int> transpose_;
};

}  // namespace

Result<std::vector<Mat3>> mirror_frames(const Clip& clip, const std::vector<int>& partner,
                                        const Mat3& world) {
  if (partner.size() != clip.skeleton.joints.size() || partner.empty())
    return Error{"the partners do not match the skeleton"};
  return FrameChoice(clip, partner, world).run();
}

}  // namespace ks
