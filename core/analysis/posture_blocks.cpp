#include "core/analysis/posture_blocks.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/analysis/posture_distance.h"

namespace ks::posture_detail {

namespace {

// Clip-centred coordinates in double, joint-major per frame: [frame * 16 + role].
struct CentredFrames {
  std::vector<double> x, y, z;
  std::vector<double> clip_mean_x, clip_mean_z;
};

CentredFrames centre_frames(std::span<const CanonicalMotion> clips, int64_t frame_count) {
  CentredFrames c;
  const size_t n = static_cast<size_t>(frame_count) * kRoleCount;
  c.x.resize(n);
  c.y.resize(n);
  c.z.resize(n);
  double y_sum = 0.0;
  for (const CanonicalMotion& m : clips)
    for (const Vec3& p : m.positions) y_sum += p.y();
  const double y_ref = y_sum / static_cast<double>(n);
  size_t k = 0;
  for (const CanonicalMotion& m : clips) {
    double mx = 0.0, mz = 0.0;
    for (const Vec3& p : m.positions) {
      mx += p.x();
      mz += p.z();
    }
    mx /= static_cast<double>(m.positions.size());
    mz /= static_cast<double>(m.positions.size());
    c.clip_mean_x.push_back(mx);
    c.clip_mean_z.push_back(mz);
    for (const Vec3& p : m.positions) {
      c.x[k] = p.x() - mx;
      c.y[k] = p.y() - y_ref;
      c.z[k] = p.z() - mz;
      ++k;
    }
  }
  return c;
}

bool anchor_is_valid(const PostureLibrary& lib, int64_t g) {
  const int32_t clip = lib.clip_of_frame[g];
  const int64_t local = g - lib.clip_begin[clip];
  const int64_t n = lib.clip_begin[clip + 1] - lib.clip_begin[clip];
  return local >= kWindowHalfWidth && local < n - kWindowHalfWidth;
}

// Per-frame sums over the 16 joints, and their 35-frame window sums at the valid anchors.
struct FrameSums {
  std::vector<double> x, z;                // Σ_joints x and z of each frame
  std::vector<double> window_x, window_z;  // window sums of x and z (0 at invalid anchors)
};

// The frame and window sums, and the library's per-anchor spread.
FrameSums sum_frames(const CentredFrames& cf, PostureLibrary& lib) {
  const int64_t frames = lib.frame_count;
  FrameSums sums;
  sums.x.assign(frames, 0.0);
  sums.z.assign(frames, 0.0);
  std::vector<double> squares(frames, 0.0);
  for (int64_t g = 0; g < frames; ++g) {
    for (int r = 0; r < kRoleCount; ++r) {
      const size_t k = static_cast<size_t>(g) * kRoleCount + r;
      sums.x[g] += cf.x[k];
      sums.z[g] += cf.z[k];
      squares[g] += cf.x[k] * cf.x[k] + cf.y[k] * cf.y[k] + cf.z[k] * cf.z[k];
    }
  }
  sums.window_x.assign(frames, 0.0);
  sums.window_z.assign(frames, 0.0);
  lib.spread.assign(frames, std::numeric_limits<double>::infinity());
  for (int64_t g = 0; g < frames; ++g) {
    if (!anchor_is_valid(lib, g)) continue;
    double sx = 0.0, sz = 0.0, sq = 0.0;
    for (int64_t f = g - kWindowHalfWidth; f <= g + kWindowHalfWidth; ++f) {
      sx += sums.x[f];
      sz += sums.z[f];
      sq += squares[f];
    }
    sums.window_x[g] = sx;
    sums.window_z[g] = sz;
    lib.spread[g] = sq - (sx * sx + sz * sz) / kWindowPoints;
  }
  return sums;
}

// Packs the frames of one block, with one origin per clip segment inside the block: the
// segment's mean horizontal position.
void pack_block(const PostureLibrary& lib, const CentredFrames& cf, const FrameSums& sums,
                PostureBlock& blk) {
  const int64_t nf = blk.frame_end - blk.frame_begin;
  blk.coords.resize(static_cast<size_t>(nf) * 3 * kRoleCount);
  blk.partners.resize(static_cast<size_t>(2 * nf) * 2 * kRoleCount);
  Eigen::Map<Eigen::MatrixXf> coords(blk.coords.data(), nf, 3 * kRoleCount);
  Eigen::Map<Eigen::MatrixXf> partners(blk.partners.data(), 2 * nf, 2 * kRoleCount);
  blk.sum_x.assign(nf, 0.0);
  blk.sum_z.assign(nf, 0.0);
  blk.origin_x.assign(nf, 0.0);
  blk.origin_z.assign(nf, 0.0);
  int64_t seg = blk.frame_begin;
  while (seg < blk.frame_end) {
    const int32_t clip = lib.clip_of_frame[seg];
    const int64_t seg_end = std::min(blk.frame_end, lib.clip_begin[clip + 1]);
    double ox = 0.0, oz = 0.0;
    for (int64_t g = seg; g < seg_end; ++g) {
      ox += sums.x[g];
      oz += sums.z[g];
    }
    const double count = static_cast<double>(seg_end - seg) * kRoleCount;
    ox /= count;
    oz /= count;
    for (int64_t g = seg; g < seg_end; ++g) {
      const int64_t row = g - blk.frame_begin;
      for (int r = 0; r < kRoleCount; ++r) {
        const size_t k = static_cast<size_t>(g) * kRoleCount + r;
        const float x = static_cast<float>(cf.x[k] - ox);
        const float z = static_cast<float>(cf.z[k] - oz);
        coords(row, r) = x;
        coords(row, kRoleCount + r) = z;
        coords(row, 2 * kRoleCount + r) = static_cast<float>(cf.y[k]);
        partners(row, r) = x;
        partners(row, kRoleCount + r) = z;
        partners(nf + row, r) = z;
        partners(nf + row, kRoleCount + r) = -x;
      }
      if (std::isfinite(lib.spread[g])) {
        blk.sum_x[row] = sums.window_x[g] - kWindowPoints * ox;
        blk.sum_z[row] = sums.window_z[g] - kWindowPoints * oz;
      }
      blk.origin_x[row] = cf.clip_mean_x[clip] + ox;
      blk.origin_z[row] = cf.clip_mean_z[clip] + oz;
    }
    seg = seg_end;
  }
}

}  // namespace

PostureLibrary prepare_posture_library(std::span<const CanonicalMotion> clips, int block_anchors) {
  PostureLibrary lib;
  lib.block_anchors = block_anchors;
  lib.clip_begin.push_back(0);
  for (size_t c = 0; c < clips.size(); ++c) {
    lib.clip_of_frame.insert(lib.clip_of_frame.end(), clips[c].frame_count,
                             static_cast<int32_t>(c));
    lib.clip_begin.push_back(lib.clip_begin.back() + clips[c].frame_count);
  }
  const int64_t frames = lib.clip_begin.back();
  lib.frame_count = frames;
  const CentredFrames cf = centre_frames(clips, frames);
  const FrameSums sums = sum_frames(cf, lib);

  const int64_t block_count = (frames + block_anchors - 1) / block_anchors;
  lib.blocks.resize(static_cast<size_t>(block_count));
  const int64_t reach = kWindowHalfWidth + 1;  // window half width plus the one-anchor halo
  for (int64_t b = 0; b < block_count; ++b) {
    PostureBlock& blk = lib.blocks[b];
    blk.anchor_begin = b * block_anchors;
    blk.anchor_end = std::min(frames, blk.anchor_begin + block_anchors);
    blk.frame_begin = std::max<int64_t>(0, blk.anchor_begin - reach);
    blk.frame_end = std::min(frames, blk.anchor_end + reach);
    pack_block(lib, cf, sums, blk);
  }
  return lib;
}

}  // namespace ks::posture_detail
